// Blocks `atmosphere_1962` (U.S. Standard Atmosphere 1962 in the listing's English units)
// and `air_data` (dynamic pressure, Mach and Reynolds numbers, 001671-001711).
#include <string>
#include <vector>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
#include "models/physics/atmosphere.hpp"
#include "models/physics/eom.hpp"

namespace arfds {
namespace {

class Atmosphere1962 final : public Block {
 public:
  explicit Atmosphere1962(BlockSetup& s)
      : h_(s.input("altitude_ft")),
        t_(s.output("T_R", SigType::Real, "degR")),
        p_(s.output("p_lbf_ft2", SigType::Real, "lbf/ft^2")),
        rho_(s.output("rho_slug_ft3", SigType::Real, "slug/ft^3")),
        a_(s.output("a_ft_s", SigType::Real, "ft/s")),
        mu_(s.output("mu_slug_ft_s", SigType::Real, "slug/(ft s)")),
        g_(s.output("g_ft_s2", SigType::Real, "ft/s^2")),
        wm_(s.output("molecular_weight", SigType::Real, "kg/kmol")),
        scale_(s.param("density_scale")),
        dt_(s.param("temperature_offset_K")) {
    const std::string model = s.text("model");
    // The same choice per run (the orbiter's ATMOS3 switch, the listing profile); `model`
    // gives its default.
    polynomial_ = s.param("polynomial", model == "atmos3" ? 1.0 : 0.0);
  }
  void output(Context& c) const override {
    const double z_m = in(c, h_) * 0.3048;
    const physics::AtmosphereSI si =
        param(c, polynomial_) > 0.5 ? physics::us1962_atmos3(z_m) : physics::us1962(z_m);
    const physics::AtmosphereEnglish e =
        physics::to_english(physics::apply_dispersion(si, {param(c, scale_), param(c, dt_)}));
    out(c, t_, e.temperature_R);
    out(c, p_, e.pressure_lbf_ft2);
    out(c, rho_, e.density_slug_ft3);
    out(c, a_, e.speed_of_sound_ft_s);
    out(c, mu_, e.viscosity_slug_ft_s);
    out(c, g_, e.gravity_ft_s2);
    out(c, wm_, e.molecular_weight);
  }

 private:
  std::uint32_t h_, t_, p_, rho_, a_, mu_, g_, wm_, scale_, dt_, polynomial_ = 0;
};

class AirData final : public Block {
 public:
  explicit AirData(BlockSetup& s)
      : v_(s.input("V_ft_s")),
        rho_(s.input("rho_slug_ft3")),
        a_(s.input("a_ft_s")),
        mu_(s.input("mu_slug_ft_s")),
        qbar_(s.output("qbar_lbf_ft2", SigType::Real, "lbf/ft^2")),
        mach_(s.output("mach", SigType::Real, "-")),
        re_(s.output("reynolds", SigType::Real, "-")),
        lref_(s.param("RNREF")) {}
  void output(Context& c) const override {
    const physics::AirData d =
        physics::air_data(in(c, v_), in(c, rho_), in(c, a_), in(c, mu_), param(c, lref_));
    out(c, qbar_, d.qbar_lbf_ft2);
    out(c, mach_, d.mach);
    out(c, re_, d.reynolds);
  }

 private:
  std::uint32_t v_, rho_, a_, mu_, qbar_, mach_, re_, lref_;
};

}  // namespace

ARFDS_REGISTER_BLOCK(Atmosphere1962, "atmosphere_1962",
    "U.S. Standard Atmosphere 1962 (-5 to 700 km; listing ATMOS3) at the altitude in ft; "
    "outputs in the listing's English units. Above 90 km a and mu hold their 90 km values; "
    "outside the range there is no air (p = rho = 0).",
    (std::vector<ParamDoc>{pd::run("density_scale", "-", "density multiplier (dispersion)", 1.0),
                           pd::run("temperature_offset_K", "K", "added to temperature (dispersion; moves T, a, mu; not p, rho)", 0.0),
                           pd::text("model", "us1962 (defining equations) or atmos3 (listing polynomials): the default of polynomial", "us1962").one_of({"us1962", "atmos3"}),
                           pd::run_from("polynomial", "bool", "per run: 1 = ATMOS3's polynomials (listing), 0 = the defining equations", "model")}),
    (std::vector<std::string>{"altitude_ft"}),
    (std::vector<std::string>{"T_R", "p_lbf_ft2", "rho_slug_ft3", "a_ft_s", "mu_slug_ft_s", "g_ft_s2", "molecular_weight"}))

ARFDS_REGISTER_BLOCK(AirData, "air_data",
    "qbar = rho V^2/2, Mach = V/a, Reynolds = rho V RNREF/mu (listing 001671-001711)",
    (std::vector<ParamDoc>{pd::run("RNREF", "ft", "Reynolds-number reference length")}),
    (std::vector<std::string>{"V_ft_s", "rho_slug_ft3", "a_ft_s", "mu_slug_ft_s"}),
    (std::vector<std::string>{"qbar_lbf_ft2", "mach", "reynolds"}))

}  // namespace arfds
