// Block `aero_forces`: total coefficients, body forces and moments, accelerations,
// ACCEL and hinge moments (aero_forces.hpp; listing 005424-005672, 005071,
// 005275-005302). Every GC* gain, the c.g. offsets and TABLE(1..5) geometry and
// weight are run parameters named as in the listing; defaults from the vehicle file.
#include <array>
#include <optional>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
#include "models/physics/aero_block_util.hpp"
#include "models/physics/aero_forces.hpp"
#include "models/physics/aero_vehicle.hpp"

namespace arfds {

namespace {

// Coefficients the equations read: all but CHQ (no listing equation uses it).
constexpr std::size_t kUsedCoefs = kAeroCoefCount - 1;
static_assert(static_cast<std::size_t>(AeroCoef::CHQ) == kUsedCoefs, "CHQ must be last");

constexpr const char* kOutputs[] = {"Fx", "Fy", "Fz", "L", "M", "N", "ax", "ay", "az",
                                    "CL1", "CD1", "CLT", "CDT", "CY", "Cl", "Cm", "Cn",
                                    "ACCEL", "HMER", "HMEL", "HMR", "CHSB_g", "CHBF_g"};
constexpr const char* kOutputUnits[] = {"lbf", "lbf", "lbf", "ft-lbf", "ft-lbf", "ft-lbf",
                                        "ft/s^2", "ft/s^2", "ft/s^2", "-", "-", "-", "-", "-",
                                        "-", "-", "-", "g", "in-lbf", "in-lbf", "in-lbf", "-", "-"};
constexpr std::size_t kNumOutputs = sizeof(kOutputs) / sizeof(kOutputs[0]);
constexpr const char* kFlightInputs[] = {"qbar_psf", "V_fps", "alpha_rad", "beta_rad", "p_radps",
                                         "q_radps", "r_radps", "delta_a_deg", "delta_r_deg"};
constexpr const char* kOptionalInputs[] = {"CLV", "CDV", "CMV", "EMX", "EMY", "EMZ"};

std::vector<std::string> input_names() {
  std::vector<std::string> v;
  for (std::size_t c = 0; c < kUsedCoefs; ++c) v.emplace_back(kAeroCoefNames[c]);
  for (auto n : kFlightInputs) v.emplace_back(n);
  for (auto n : kOptionalInputs) v.emplace_back(std::string(n) + " (optional, 0)");
  v.emplace_back(kSinAlphaInputDoc);
  v.emplace_back(kCosAlphaInputDoc);
  return v;
}
std::vector<std::string> output_names() {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < kNumOutputs; ++i) v.emplace_back(std::string(kOutputs[i]) + " [" + kOutputUnits[i] + "]");
  return v;
}
std::vector<ParamDoc> param_docs() {
  std::vector<ParamDoc> v{pd::path("vehicle", "vehicle YAML file (relative to the diagram)"),
                          pd::run_from("WEIGHT", "lb", "vehicle weight (TABLE 5)", "vehicle file"),
                          pd::run_from("S", "ft^2", "reference area (TABLE 3)", "vehicle file"),
                          pd::run_from("CHORD", "ft", "mean aerodynamic chord (TABLE 1)", "vehicle file"),
                          pd::run_from("SPAN", "ft", "wing span (TABLE 2)", "vehicle file"),
                          pd::run_from("XOFF", "ft", "c.g. offset forward of the moment reference (TABLE 12)", "vehicle file"),
                          pd::run_from("YOFF", "ft", "c.g. offset right of the moment reference (TABLE 13)", "vehicle file"),
                          pd::run_from("ZOFF", "ft", "c.g. offset below the moment reference (TABLE 14)", "vehicle file")};
  for (auto g : kAeroGainNames) v.push_back(pd::run(std::string(g), "-", "gain on a stability/control parameter", 1.0));
  return v;
}

}  // namespace

class AeroForcesBlock final : public Block {
 public:
  explicit AeroForcesBlock(BlockSetup& s) {
    const std::string file = aero_vehicle_path(s);
    const AeroVehicle v = aero_load_for_block(
        s, [&] { return *s.shared<AeroVehicle>(file, [&] { return AeroVehicle::from_node(s.yaml_file(file), file); }); });
    g0_ = v.g0_ftps2;
    elevon_ref_ = v.elevon_hinge_ref_ft2in;
    rudder_ref_ = v.rudder_hinge_ref_ft2in;
    for (std::size_t c = 0; c < kUsedCoefs; ++c) coef_in_[c] = s.input(std::string(kAeroCoefNames[c]));
    for (std::size_t i = 0; i < 9; ++i) flight_in_[i] = s.input(kFlightInputs[i]);
    for (std::size_t i = 0; i < 6; ++i) opt_in_[i] = s.optional_input(kOptionalInputs[i]);
    sincos_in_ = optional_sin_cos_alpha(s);
    weight_ = s.param("WEIGHT", v.weight_lb);
    s_ = s.param("S", v.s_ft2);
    chord_ = s.param("CHORD", v.chord_ft);
    span_ = s.param("SPAN", v.span_ft);
    xoff_ = s.param("XOFF", v.xoff_ft);
    yoff_ = s.param("YOFF", v.yoff_ft);
    zoff_ = s.param("ZOFF", v.zoff_ft);
    for (std::size_t i = 0; i < kAeroGainCount; ++i)
      gain_[i] = s.param(std::string(kAeroGainNames[i]));
    for (std::size_t i = 0; i < kNumOutputs; ++i) out_[i] = s.output(kOutputs[i], SigType::Real, kOutputUnits[i]);
    s.work<Work>();
  }

  void init(Context& ctx, double) const override {
    if (!(param(ctx, weight_) > 0.0) || !(param(ctx, s_) > 0.0) || !(param(ctx, chord_) > 0.0) ||
        !(param(ctx, span_) > 0.0))
      throw RunError(path() + ": WEIGHT, S, CHORD and SPAN must be positive");
    // Gains and geometry are parameters, fixed for the run (Simulation::set_param refuses
    // a started run): gathered here once, not on every pass.
    Work& w = work<Work>(ctx);
    for (std::size_t i = 0; i < kAeroGainCount; ++i) w.gains.g[i] = param(ctx, gain_[i]);
    AeroForceConstants& k = w.k;
    k.s_ft2 = param(ctx, s_);
    k.chord_ft = param(ctx, chord_);
    k.span_ft = param(ctx, span_);
    k.g0_ftps2 = g0_;
    k.mass_slug = param(ctx, weight_) / g0_;  // 000667 OMASS=WEIGHT*PTS
    k.xoff_ft = param(ctx, xoff_);
    k.yoff_ft = param(ctx, yoff_);
    k.zoff_ft = param(ctx, zoff_);
    k.elevon_hinge_ref_ft2in = elevon_ref_;
    k.rudder_hinge_ref_ft2in = rudder_ref_;
  }

  void output(Context& ctx) const override {
    AeroCoefficients c;
    for (std::size_t k = 0; k < kUsedCoefs; ++k) c.v[k] = in(ctx, coef_in_[k]);
    const Work& w = work<Work>(ctx);
    const AeroGains& g = w.gains;
    const AeroForceConstants& k = w.k;
    AeroForceInputs fi;
    fi.qbar_psf = in(ctx, flight_in_[0]);
    fi.v_fps = in(ctx, flight_in_[1]);
    sin_cos_alpha(ctx, sincos_in_, flight_in_[2], fi.sin_alpha, fi.cos_alpha);
    fi.beta_rad = in(ctx, flight_in_[3]);
    fi.p_radps = in(ctx, flight_in_[4]);
    fi.q_radps = in(ctx, flight_in_[5]);
    fi.r_radps = in(ctx, flight_in_[6]);
    fi.delta_a_deg = in(ctx, flight_in_[7]);
    fi.delta_r_deg = in(ctx, flight_in_[8]);
    fi.clv = opt(ctx, 0);
    fi.cdv = opt(ctx, 1);
    fi.cmv = opt(ctx, 2);
    fi.emx_ftlbf = opt(ctx, 3);
    fi.emy_ftlbf = opt(ctx, 4);
    fi.emz_ftlbf = opt(ctx, 5);
    AeroForceOutputs o;
    aero_forces_moments(c, g, k, fi, o);
    const double vals[kNumOutputs] = {o.fx_lbf, o.fy_lbf, o.fz_lbf, o.l_ftlbf, o.m_ftlbf, o.n_ftlbf,
                                      o.ax_ftps2, o.ay_ftps2, o.az_ftps2, o.cl1, o.cd1, o.clt, o.cdt,
                                      o.cy, o.cl_roll, o.cm, o.cn, o.accel_g, o.hmer_inlbf,
                                      o.hmel_inlbf, o.hmr_inlbf, o.chsb_scaled, o.chbf_scaled};
    for (std::size_t i = 0; i < kNumOutputs; ++i) out(ctx, out_[i], vals[i]);
  }

 private:
  double opt(const Context& ctx, std::size_t i) const { return opt_in_[i] ? in(ctx, *opt_in_[i]) : 0.0; }

  struct Work {  // per-run, from the parameters (init)
    AeroGains gains;
    AeroForceConstants k;
  };

  double g0_ = 32.174, elevon_ref_ = 0.0, rudder_ref_ = 0.0;
  std::array<std::uint32_t, kUsedCoefs> coef_in_{};
  std::array<std::uint32_t, 9> flight_in_{};
  std::array<std::optional<std::uint32_t>, 6> opt_in_{};
  std::optional<SinCosAlphaInputs> sincos_in_;  // wired SINALP/COSALP, else from alpha_rad
  std::uint32_t weight_ = 0, s_ = 0, chord_ = 0, span_ = 0, xoff_ = 0, yoff_ = 0, zoff_ = 0;
  std::array<std::uint32_t, kAeroGainCount> gain_{};
  std::array<std::uint32_t, kNumOutputs> out_{};
};

ARFDS_REGISTER_BLOCK(AeroForcesBlock, "aero_forces",
    "orbiter total coefficients, body forces Fx,Fy,Fz [lbf], moments L,M,N about the c.g. "
    "[ft-lbf] incl. RCS, accelerations [ft/s^2], ACCEL [g], hinge moments [in-lbf]; "
    "appendix C / listing 005424-005672 with a gain on every stability and control parameter",
    param_docs(), input_names(), output_names())

}  // namespace arfds
