// RCS moments with aerodynamic interference (appendix B "Aerodynamic Interference
// Equations", table BI; listing 003650-003725 interference functions,
// 004706-004731 EMX/EMY/EMZ, 004742-004762 propellant use).
//
// Loaded from the vehicle file's `rcs:` section. Evaluation does not allocate.
#pragma once

#include <string>
#include <vector>

#include "engine/kernel/yaml_tree.hpp"

namespace arfds {

// A piecewise-linear function, clamped at its ends (the listing's FUNC1 tables).
struct RcsCurve {
  std::vector<double> x, y;
  double eval(double u) const;
};

// Table BI factors at one flight condition (the listing's TAB1..TAB8).
struct RcsFactors {
  double kl = 0.0;   // TAB1 K_L   rolling-moment amplification, roll jets
  double cln = 0.0;  // TAB2 C_LN  rolling moment due to yaw jets
  double kmu = 0.0;  // TAB3 K_MU  pitching-moment amplification, up-firing (positive) jets
  double kmd = 0.0;  // TAB4 K_MD  pitching-moment amplification, down-firing (negative) jets
  double cmn = 0.0;  // TAB5 C_MN  pitching moment due to yaw jets
  double cml = 0.0;  // TAB6 C_ML  pitching moment due to roll jets
  double kn = 0.0;   // TAB7 K_N   yawing-moment amplification, yaw jets
  double cnl = 0.0;  // TAB8 C_NL  yawing moment due to roll jets
};

// Numbers of jets firing (the listing's ROLP, ROLN, PITP, PITN, YAWP, YAWN).
struct RcsJetCounts {
  double rolp = 0.0, roln = 0.0, pitp = 0.0, pitn = 0.0, yawp = 0.0, yawn = 0.0;
  double total() const { return rolp + roln + pitp + pitn + yawp + yawn; }
};

struct RcsMoments {
  double emx_ftlbf = 0.0, emy_ftlbf = 0.0, emz_ftlbf = 0.0;
};

class RcsInterference {
 public:
  static RcsInterference load(const std::string& vehicle_yaml);
  static RcsInterference from_node(const YamlNode& root, const std::string& file);

  // 003650-003725: every factor vs qbar clamped to 0..20 psf; above 20 psf C_LN
  // and C_MN vs Mach clamped to 2..30 instead.
  RcsFactors factors(double qbar_psf, double mach) const;
  // 004706-004731.
  RcsMoments moments(const RcsJetCounts& n, const RcsFactors& f) const;

  double fuel_per_jet_second_lbps() const { return tisph_; }  // 000550 TISPH

 private:
  double l_rj_ = 0.0, m_pj_ = 0.0, n_yj_ = 0.0, tisph_ = 0.0;
  double qbar_max_psf_ = 20.0;
  RcsCurve kl_, cln_, kmu_, kmd_, cmn_, cml_, kn_, cnl_, cln_mach_, cmn_mach_;
};

}  // namespace arfds
