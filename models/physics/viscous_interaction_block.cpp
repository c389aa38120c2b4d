// Block `viscous_interaction`: hypersonic viscous increments CLV, CDV, CMV and the
// stagnation heating rate SHR (viscous_interaction.hpp; listing 001705, 001733-002063).
// GCL and GCD scale CL and CD before the axial-force increment is formed (001727-001731);
// wire them to the same run parameters as aero_forces' GCL/GCD.
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
#include "models/physics/aero_block_util.hpp"
#include "models/physics/aero_vehicle.hpp"
#include "models/physics/viscous_interaction.hpp"

namespace arfds {

class ViscousInteractionBlock final : public Block {
 public:
  explicit ViscousInteractionBlock(BlockSetup& s) {
    const std::string file = aero_vehicle_path(s);
    aero_load_for_block(s, [&] {
      const YamlNode& root = s.yaml_file(file);
      k_ = *s.shared<ViscousConstants>(file, [&] { return ViscousConstants::from_node(root, file); });
      rnref_ft_ = s.shared<AeroVehicle>(file, [&] { return AeroVehicle::from_node(root, file); })->rnref_ft;
      return 0;
    });
    mach_ = s.input("mach");
    v_ = s.input("V_fps");
    rho_ = s.input("rho_slugft3");
    tamb_ = s.input("T_amb_R");
    mu_ = s.input("mu_slugfts");
    alpha_ = s.input("alpha_rad");
    sincos_in_ = optional_sin_cos_alpha(s);
    cl_ = s.input("CL");
    cd_ = s.input("CD");
    gcl_ = s.param("GCL");
    gcd_ = s.param("GCD");
    bypass_ = s.param("LOGIC1");
    clv_ = s.output("CLV", SigType::Real, "-");
    cdv_ = s.output("CDV", SigType::Real, "-");
    cmv_ = s.output("CMV", SigType::Real, "-");
    shr_ = s.output("SHR", SigType::Real, "Btu/ft^2-s");
    tw_ = s.output("TW", SigType::Real, "degR");
    vbar_ = s.output("VBAR", SigType::Real, "-");
    rn_ = s.output("RN", SigType::Real, "-");
    s.work<Work>();
  }

  // 000612 TW=1000.: the wall temperature the first iteration of the run starts from.
  void init(Context& ctx, double) const override { work<Work>(ctx).tw_degR = k_.tw_start_degR; }

  void output(Context& ctx) const override {
    ViscousInputs vi;
    vi.mach = in(ctx, mach_);
    vi.v_fps = in(ctx, v_);
    vi.rho_slugft3 = in(ctx, rho_);
    vi.t_amb_degR = in(ctx, tamb_);
    const double mu = in(ctx, mu_);
    // 001705 RN=RHO*V*RNREF/RMU
    vi.reynolds = mu > 0.0 ? vi.rho_slugft3 * vi.v_fps * rnref_ft_ / mu : 0.0;
    sin_cos_alpha(ctx, sincos_in_, alpha_, vi.sin_alpha, vi.cos_alpha);
    vi.ccl = param(ctx, gcl_) * in(ctx, cl_);
    vi.ccd = param(ctx, gcd_) * in(ctx, cd_);
    Work& w = work<Work>(ctx);
    vi.tw_guess_degR = w.tw_degR;
    const ViscousResult r = viscous_interaction(k_, vi, param(ctx, bypass_) != 0.0);
    // Like the listing's TW, kept while the model is bypassed (001733/001735 jump past it).
    if (r.iterations > 0) w.tw_degR = r.tw_degR;
    out(ctx, clv_, r.clv);
    out(ctx, cdv_, r.cdv);
    out(ctx, cmv_, r.cmv);
    out(ctx, shr_, r.shr_btu_ft2s);
    out(ctx, tw_, r.tw_degR);
    out(ctx, vbar_, r.vbar);
    out(ctx, rn_, vi.reynolds);
  }

 private:
  struct Work {
    double tw_degR = 0.0;  // the listing's TW: the last converged wall temperature
  };
  ViscousConstants k_;
  double rnref_ft_ = 0.0;
  std::uint32_t mach_ = 0, v_ = 0, rho_ = 0, tamb_ = 0, mu_ = 0, alpha_ = 0, cl_ = 0, cd_ = 0;
  std::optional<SinCosAlphaInputs> sincos_in_;
  std::uint32_t gcl_ = 0, gcd_ = 0, bypass_ = 0;
  std::uint32_t clv_ = 0, cdv_ = 0, cmv_ = 0, shr_ = 0, tw_ = 0, vbar_ = 0, rn_ = 0;
};

ARFDS_REGISTER_BLOCK(ViscousInteractionBlock, "viscous_interaction",
    "hypersonic viscous interaction (appendix C): CLV, CDV, CMV from vbar = M sqrt(C'/Re), "
    "radiative-equilibrium wall temperature TW [degR], stagnation heating SHR [Btu/ft^2-s]; "
    "bypassed below Mach 4 or with LOGIC1",
    (std::vector<ParamDoc>{pd::path("vehicle", "vehicle YAML file (viscous:, RNREF), relative to the diagram"),
                           pd::run("GCL", "-", "gain on CL", 1.0),
                           pd::run("GCD", "-", "gain on CD", 1.0),
                           pd::run("LOGIC1", "bool", "true (1) bypasses the viscous interaction (LOGIC(1))", 0.0)}),
    (std::vector<std::string>{"mach", "V_fps", "rho_slugft3", "T_amb_R", "mu_slugfts", "alpha_rad", "CL", "CD",
                              kSinAlphaInputDoc, kCosAlphaInputDoc}),
    (std::vector<std::string>{"CLV", "CDV", "CMV", "SHR [Btu/ft^2-s]", "TW [degR]", "VBAR", "RN"}))

}  // namespace arfds
