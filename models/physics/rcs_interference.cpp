#include "models/physics/rcs_interference.hpp"

#include <algorithm>

#include "models/physics/aero_yaml.hpp"

namespace arfds {

double RcsCurve::eval(double u) const {
  const std::size_t n = x.size();
  if (u <= x.front()) return y.front();
  if (u >= x[n - 1]) return y[n - 1];
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), u) - x.begin()) - 1;
  const double f = (u - x[i]) / (x[i + 1] - x[i]);
  return y[i] + f * (y[i + 1] - y[i]);
}

namespace {

RcsCurve read_curve(const YamlNode& parent, const std::string& key, const std::string& x_name,
                    const std::string& file) {
  const YamlNode n = parent[key];
  if (!n || !n.IsMap()) aero_yaml::fail(parent, file, "missing RCS interference table '" + key + "'");
  if (!n["x_name"] || n["x_name"].as<std::string>() != x_name)
    aero_yaml::fail(n, file, "RCS table '" + key + "' must be a function of " + x_name);
  RcsCurve c{aero_yaml::numbers(n, "x", file), aero_yaml::numbers(n, "y", file)};
  if (c.x.size() < 2 || c.x.size() != c.y.size())
    aero_yaml::fail(n, file, "RCS table '" + key + "': x and y need the same length, >= 2");
  for (std::size_t i = 1; i < c.x.size(); ++i)
    if (!(c.x[i] > c.x[i - 1]))
      aero_yaml::fail(n, file, "RCS table '" + key + "': x must be strictly increasing");
  return c;
}

}  // namespace

RcsInterference RcsInterference::load(const std::string& vehicle_yaml) {
  return from_node(aero_yaml::load_file(vehicle_yaml), vehicle_yaml);
}

RcsInterference RcsInterference::from_node(const YamlNode& root, const std::string& file) {
  using aero_yaml::quantity;
  const YamlNode rcs = aero_yaml::section(root, "rcs", file);
  RcsInterference r;
  r.l_rj_ = quantity(rcs, "roll_jet_moment", "ft-lbf", file);
  r.m_pj_ = quantity(rcs, "pitch_jet_moment", "ft-lbf", file);
  r.n_yj_ = quantity(rcs, "yaw_jet_moment", "ft-lbf", file);
  r.tisph_ = quantity(rcs, "fuel_per_jet_second", "lb/s", file);
  const YamlNode t = aero_yaml::section(rcs, "interference", file);
  r.qbar_max_psf_ = quantity(t, "qbar_table_max", "psf", file);
  r.kl_ = read_curve(t, "KL", "qbar_psf", file);
  r.cln_ = read_curve(t, "CLN", "qbar_psf", file);
  r.kmu_ = read_curve(t, "KMU", "qbar_psf", file);
  r.kmd_ = read_curve(t, "KMD", "qbar_psf", file);
  r.cmn_ = read_curve(t, "CMN", "qbar_psf", file);
  r.cml_ = read_curve(t, "CML", "qbar_psf", file);
  r.kn_ = read_curve(t, "KN", "qbar_psf", file);
  r.cnl_ = read_curve(t, "CNL", "qbar_psf", file);
  r.cln_mach_ = read_curve(t, "CLN_high_q", "mach", file);
  r.cmn_mach_ = read_curve(t, "CMN_high_q", "mach", file);
  return r;
}

RcsFactors RcsInterference::factors(double qbar_psf, double mach) const {
  // 003653 FLIMIT(QBL,0.,20.) and 003656 FLIMIT(MACHL,2.,30.): the curves clamp
  // at their own ends, which are these limits.
  RcsFactors f;
  f.kl = kl_.eval(qbar_psf);
  f.kmu = kmu_.eval(qbar_psf);
  f.kmd = kmd_.eval(qbar_psf);
  f.cml = cml_.eval(qbar_psf);
  f.kn = kn_.eval(qbar_psf);
  f.cnl = cnl_.eval(qbar_psf);
  // 003661 IF(QB-20.)511,511,512: at and below 20 psf the qbar tables.
  if (qbar_psf <= qbar_max_psf_) {
    f.cln = cln_.eval(qbar_psf);
    f.cmn = cmn_.eval(qbar_psf);
  } else {
    f.cln = cln_mach_.eval(mach);
    f.cmn = cmn_mach_.eval(mach);
  }
  return f;
}

RcsMoments RcsInterference::moments(const RcsJetCounts& n, const RcsFactors& f) const {
  RcsMoments m;
  // 004706 scan "(ROLN-ROLN)*TAB1" is (ROLP-ROLN): appendix B's L_RCS =
  // L_RJ[(RJP-RJN)K_L + (YJP-YJN)C_LN]; ROLN-ROLN would be identically 0.
  m.emx_ftlbf = l_rj_ * ((n.rolp - n.roln) * f.kl + (n.yawp - n.yawn) * f.cln);
  // 004715: M_RCS = M_PJ[PJP K_MU - PJN K_MD + (YJP+YJN) C_MN + (RJP+RJN) C_ML].
  m.emy_ftlbf = m_pj_ * (n.pitp * f.kmu - n.pitn * f.kmd + (n.yawp + n.yawn) * f.cmn +
                         (n.rolp + n.roln) * f.cml);
  // 004731: N_RCS = N_YJ[(YJP-YJN) K_N + (RJP-RJN) C_NL].
  m.emz_ftlbf = n_yj_ * ((n.yawp - n.yawn) * f.kn + (n.rolp - n.roln) * f.cnl);
  return m;
}

}  // namespace arfds
