// Hypersonic viscous interaction (appendix C "Viscous Equations"; listing
// 001733-002063): a radiative-equilibrium stagnation wall temperature TW by
// Newton iteration, the viscous parameter vbar = M sqrt(C'/Re), and an axial-
// force increment that becomes CLV, CDV, CMV. Pure function; no allocation.
#pragma once

#include "engine/kernel/yaml_tree.hpp"

#include <string>

namespace arfds {

struct ViscousConstants {
  double mach_min = 4.0;        // 001735 below this the model is bypassed
  double vbar_c = 0.007;        // 002031 no increment when vbar < vbar_c
  double ea = 0.636;            // 002045 viscous axial exponent
  double cm_arm = 0.11583825;   // 002057 CMV = DCAF * cm_arm
  double tw_start_degR = 1000.0;  // 000612 TW=1000.
  double tw_tol_degR = 1.0;       // 002002
  int max_iterations = 50;        // guard; the listing loops without bound

  // Reads the vehicle file's `viscous:` section. Throws LoadError.
  static ViscousConstants from_node(const YamlNode& root, const std::string& file);
};

struct ViscousInputs {
  double mach = 0.0;
  double v_fps = 0.0;
  double rho_slugft3 = 0.0;
  double t_amb_degR = 0.0;
  double reynolds = 0.0;   // RN = RHO*V*RNREF/RMU (001705)
  double sin_alpha = 0.0, cos_alpha = 1.0;  // SINALP, COSALP (001572-001574)
  double ccl = 0.0;        // GCL*CL (001727)
  double ccd = 0.0;        // GCD*CD (001731)
  // Where the Newton iteration on TW starts. The listing's TW is a common variable set
  // to 1000 once (000612) and left at each pass's converged value (002010), so every
  // pass starts from the last one's TW; the block passes that here. <= 0: TW_start.
  double tw_guess_degR = 0.0;
};

struct ViscousResult {
  double shr_btu_ft2s = 0.0;  // stagnation heating rate (001743)
  double ho_btu_lbm = 0.0;    // total enthalpy (001737)
  double tw_degR = 0.0;       // converged wall temperature (0 when bypassed)
  double vbar = 0.0;          // viscous parameter (0 when bypassed)
  double clv = 0.0, cdv = 0.0, cmv = 0.0;
  int iterations = 0;
  bool active = false;        // increments applied (vbar >= vbar_c)
};

// F(TW) of appendix C: -TW + C1 {Qdot [1 - c_p TW/H_O]}^0.25, degR (C1 = 1272.99).
double viscous_wall_residual_degR(double tw_degR, double shr_btu_ft2s, double ho_btu_lbm);

// `bypass` is the listing's LOGIC(1). SHR and H_O are always computed.
ViscousResult viscous_interaction(const ViscousConstants& k, const ViscousInputs& in, bool bypass);

}  // namespace arfds
