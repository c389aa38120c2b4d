#include "models/physics/viscous_interaction.hpp"

#include <algorithm>
#include <cmath>

#include "models/physics/aero_yaml.hpp"
#include "models/physics/heating_stagnation.hpp"

namespace arfds {

namespace {
constexpr double kC1 = 1272.992266;   // 001762: (1/(eps*sigma))^0.25, eps = 0.8, English units
constexpr double kCp = 0.24;          // Btu/lbm-R
constexpr double kSutherlandR = 198.72;  // 002012: 110.4 K in degR
}  // namespace

ViscousConstants ViscousConstants::from_node(const YamlNode& root, const std::string& file) {
  using aero_yaml::quantity;
  const YamlNode v = aero_yaml::section(root, "viscous", file);
  ViscousConstants k;
  k.mach_min = quantity(v, "mach_min", "-", file);
  k.vbar_c = quantity(v, "vbar_c", "-", file);
  k.ea = quantity(v, "EA", "-", file);
  k.cm_arm = quantity(v, "cm_arm", "-", file);
  k.tw_start_degR = quantity(v, "TW_start", "degR", file);
  k.tw_tol_degR = quantity(v, "TW_tolerance", "degR", file);
  if (!(k.vbar_c > 0.0) || !(k.tw_start_degR > 0.0) || !(k.tw_tol_degR > 0.0))
    aero_yaml::fail(v, file, "vbar_c, TW_start and TW_tolerance must be positive");
  return k;
}

namespace {
// x^0.25 as two square roots: a tenth of pow's cost, within an ulp or two of it (x >= 0).
double fourth_root(double x) { return std::sqrt(std::sqrt(x)); }
}  // namespace

double viscous_wall_residual_degR(double tw, double shr, double ho) {
  return -tw + kC1 * fourth_root(shr * (1.0 - kCp * tw / ho));
}

ViscousResult viscous_interaction(const ViscousConstants& k, const ViscousInputs& in,
                                  bool bypass) {
  ViscousResult r;
  r.ho_btu_lbm = total_enthalpy_btu_lbm(in.t_amb_degR, in.v_fps);
  r.shr_btu_ft2s = stagnation_heating_btu_ft2s(in.rho_slugft3, in.v_fps);
  // 001733-001735: LOGIC(1) or Mach < 4 bypass (to 706: CLV=CDV=CMV=0).
  if (bypass || in.mach < k.mach_min || !(in.reynolds > 0.0) || !(r.shr_btu_ft2s > 0.0))
    return r;

  // 001755-002010 Newton iteration on TW. FP is dF/dTW; the scan prints its
  // constant as 6.37953596, but 0.25*0.24*1272.992266 = 76.37953596 (a dropped
  // leading 7), which is what the derivative of F requires.
  // 002002 reads "IF(ABS(TW1-TW)-1.1704,704,702": "1.)704" with the parenthesis
  // garbled -- the 1 degR (= 0.56 K) tolerance of appendix C.
  // The iteration starts from in.tw_guess_degR: the previous pass's TW, as the
  // listing's common variable TW is (000612 sets it once, 002010 keeps each result).
  // Starting there, one Newton step usually lands within the tolerance; from
  // TW_start it takes two or three.
  const double shr = r.shr_btu_ft2s, ho = r.ho_btu_lbm;
  const double tw_max = 0.999 * ho / kCp;  // keeps 1 - c_p TW/H_O > 0 (Newton overshoot guard)
  const double tw0 = in.tw_guess_degR > 0.0 ? in.tw_guess_degR : k.tw_start_degR;
  double tw = std::min(tw0, tw_max);
  double tw1 = tw;
  for (int i = 0; i < k.max_iterations; ++i) {
    const double shrtwho = shr * (1.0 - kCp * tw / ho);  // 001755; > 0 (shr > 0, tw <= tw_max)
    const double q = fourth_root(shrtwho);               // SHRTWHO**.25
    const double f = -tw + kC1 * q;                      // 001762
    // 001767 with SHRTWHO**.75 = SHRTWHO/SHRTWHO**.25: no second pow. (q = 0 only if the
    // product underflows; 0**.75 = 0 then, as pow gave.)
    const double p75 = q > 0.0 ? shrtwho / q : 0.0;
    const double fp = -1.0 - 0.25 * kCp * kC1 * shr / (ho * p75);
    tw1 = std::clamp(tw - f / fp, 1.0, tw_max);
    r.iterations = i + 1;
    if (std::abs(tw1 - tw) <= k.tw_tol_degR) break;
    tw = tw1;
  }
  r.tw_degR = tw1;

  // 002012-002024: C' by Sutherland's law, vbar = M sqrt(C'/Re).
  const double cpr = std::sqrt(tw1 / in.t_amb_degR) * (in.t_amb_degR + kSutherlandR) /
                     (tw1 + kSutherlandR);
  r.vbar = in.mach * std::sqrt(cpr / in.reynolds);
  // 002031: IF(VBAR-.007)706,707,707 -- increments only for vbar >= vbar_c.
  if (r.vbar < k.vbar_c) return r;

  // 002037-002057 (scan "CDD" at 002041 is CCD: the cross-reference lists CCD there).
  const double sinalp = in.sin_alpha, cosalp = in.cos_alpha;
  const double caf = in.ccd * cosalp - in.ccl * sinalp;
  const double dcaf = (std::pow(r.vbar / k.vbar_c, k.ea) - 1.0) * caf;
  r.clv = -dcaf * sinalp;
  r.cdv = dcaf * cosalp;
  r.cmv = dcaf * k.cm_arm;
  r.active = true;
  return r;
}

}  // namespace arfds
