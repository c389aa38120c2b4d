// Engine block `entry_guidance`: the appendix A guidance (entry_guidance.hpp) on
// diagram signals. The diagram sets its rate: `continuous` is the listing with
// function switch 1 off (guidance on every pass, 002065 -> 309), `{sampled: GUIDDT}`
// with the switch on (002067-002072). Like the listing, a guidance pass changes
// the guidance state as it runs, so the state advances in output(); the block has
// no update().
#include <cmath>
#include <string>
#include <vector>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/registry.hpp"
#include "models/orbiter/entry_guidance.hpp"

namespace arfds {
namespace {

guidance::Constants load_for_block(BlockSetup& s) {
  const std::string rel = s.text("constants");
  try {
    const std::string file = s.resolve_path(rel).string();
    return *s.shared<guidance::Constants>(file, [&] { return guidance::load_constants(file); });
  } catch (const LoadError& e) {
    throw LoadError(e.where(), s.path(), e.bare_message());
  }
}

}  // namespace

class EntryGuidanceBlock final : public Block {
 public:
  explicit EntryGuidanceBlock(BlockSetup& s)
      : k_(load_for_block(s)),
        v_(s.input("v_fps")),
        vinert_(s.input("vinert_fps")),
        ha_(s.input("ha_ft")),
        hadot_(s.input("hadot_fps")),
        reh_(s.input("reh_ft")),
        sin_gclat_(s.input("sin_gclat")),
        cos_gclat_(s.input("cos_gclat")),
        rlon_(s.input("rlon_rad")),
        psie_(s.input("psie_rad")),
        gamma_(s.input("gamma_rad")),
        cl_(s.input("cl_total")),
        cd_(s.input("cd_total")),
        cy_(s.input("cy_side")),
        qso_(s.input("qs_over_mass_fps2")),
        alpha_(s.output("alpha_cmd_deg", SigType::Real, "deg")),
        bank_(s.output("bank_cmd_deg", SigType::Real, "deg")),
        phase_(s.output("phase", SigType::Int, "-")),
        drag_(s.output("drag_fps2", SigType::Real, "ft/s^2")),
        dref_(s.output("drag_ref_fps2", SigType::Real, "ft/s^2")),
        range_(s.output("range_nmi", SigType::Real, "nmi")),
        delaz_(s.output("azimuth_error_rad", SigType::Real, "rad")),
        yb_(s.output("deadband_rad", SigType::Real, "rad")),
        hdotref_(s.output("hdot_ref_fps", SigType::Real, "ft/s")),
        l61_(s.output("ldiso61", SigType::Bool)),
        l62_(s.output("ldiso62", SigType::Bool)),
        l63_(s.output("ldiso63", SigType::Bool)),
        l64_(s.output("ldiso64", SigType::Bool)),
        l65_(s.output("ldiso65", SigType::Bool)),
        l46_(s.output("ldiso46", SigType::Bool)),
        l47_(s.output("ldiso47", SigType::Bool)),
        l48_(s.output("ldiso48", SigType::Bool)),
        l109_(s.output("ldiso109", SigType::Bool)),
        islecic_(s.param("ISLECIC")),
        nstrt_(s.param("NSTRT")) {
    s.work<guidance::State>();
  }

  void init(Context& c, double /*period_s*/) const override {
    const double islecic = param(c, islecic_), nstrt = param(c, nstrt_);
    if (!(islecic >= 0.0 && islecic <= 4.0) || islecic != std::floor(islecic))
      throw RunError("block '" + path() + "': ISLECIC must be an integer 0..4, got " +
                     std::to_string(islecic));
    if (nstrt != 0.0 && nstrt != 1.0)
      throw RunError("block '" + path() + "': NSTRT must be 0 or 1, got " + std::to_string(nstrt));
    guidance::reset(k_, work<guidance::State>(c), static_cast<int>(islecic),
                    static_cast<int>(nstrt));
  }

  void output(Context& c) const override {
    guidance::Inputs u;
    u.v_fps = in(c, v_);
    u.vinert_fps = in(c, vinert_);
    u.ha_ft = in(c, ha_);
    u.hadot_fps = in(c, hadot_);
    u.reh_ft = in(c, reh_);
    u.sin_gclat = in(c, sin_gclat_);
    u.cos_gclat = in(c, cos_gclat_);
    u.rlon_rad = in(c, rlon_);
    u.psie_rad = in(c, psie_);
    u.gamma_rad = in(c, gamma_);
    u.ccl1 = in(c, cl_);
    u.ccd1 = in(c, cd_);
    u.cy_side = in(c, cy_);
    u.qso_fps2 = in(c, qso_);
    if (!(u.v_fps > 0.0) || !(u.ccd1 != 0.0) || !(u.reh_ft > 0.0))
      throw RunError("block '" + path() + "': guidance needs V > 0, CD != 0 and REH > 0 (t = " +
                     std::to_string(c.t) + " s)");
    guidance::Outputs o;
    guidance::step(k_, work<guidance::State>(c), u, o);
    if (!std::isfinite(o.rollc_rad) || !std::isfinite(o.alphac_deg))
      throw RunError("block '" + path() + "': guidance command is not finite at t = " +
                     std::to_string(c.t) + " s (phase " + std::to_string(o.islect) + ")");
    out(c, alpha_, o.alphac_deg);
    out(c, bank_, o.phicm_deg);
    out(c, phase_, o.islect);
    out(c, drag_, o.drag_fps2);
    out(c, dref_, o.drefp_fps2);
    out(c, range_, o.trange_nmi);
    out(c, delaz_, o.delaz_rad);
    out(c, yb_, o.yb_rad);
    out(c, hdotref_, o.rdtref_fps);
    out(c, l61_, o.lights.ldiso61);
    out(c, l62_, o.lights.ldiso62);
    out(c, l63_, o.lights.ldiso63);
    out(c, l64_, o.lights.ldiso64);
    out(c, l65_, o.lights.ldiso65);
    out(c, l46_, o.lights.ldiso46);
    out(c, l47_, o.lights.ldiso47);
    out(c, l48_, o.lights.ldiso48);
    out(c, l109_, o.lights.ldiso109);
  }

 private:
  guidance::Constants k_;
  std::uint32_t v_, vinert_, ha_, hadot_, reh_, sin_gclat_, cos_gclat_, rlon_, psie_, gamma_;
  std::uint32_t cl_, cd_, cy_, qso_;
  std::uint32_t alpha_, bank_, phase_, drag_, dref_, range_, delaz_, yb_, hdotref_;
  std::uint32_t l61_, l62_, l63_, l64_, l65_, l46_, l47_, l48_, l109_;
  std::uint32_t islecic_, nstrt_;
};

ARFDS_REGISTER_BLOCK(
    EntryGuidanceBlock, "entry_guidance",
    "orbiter entry guidance, TM X-3496 appendix A (listing 002100-003646): alpha and bank "
    "commands, phase, drag reference, range to the runway",
    (std::vector<ParamDoc>{pd::path("constants", "guidance constants YAML, relative to the diagram", "data/guidance.yaml"),
                           pd::run("ISLECIC", "-", "initial guidance phase ISLECT (000575)", 0.0),
                           pd::run("NSTRT", "-", "initial ISTRT (000577): 1 starts in phase ISLECIC, skipping the constant-attitude test", 0.0)}),
    (std::vector<std::string>{"v_fps", "vinert_fps", "ha_ft", "hadot_fps", "reh_ft",
                              "sin_gclat", "cos_gclat", "rlon_rad", "psie_rad", "gamma_rad", "cl_total", "cd_total",
                              "cy_side", "qs_over_mass_fps2"}),
    (std::vector<std::string>{"alpha_cmd_deg", "bank_cmd_deg", "phase", "drag_fps2",
                              "drag_ref_fps2", "range_nmi", "azimuth_error_rad", "deadband_rad",
                              "hdot_ref_fps", "ldiso61", "ldiso62", "ldiso63", "ldiso64",
                              "ldiso65", "ldiso46", "ldiso47", "ldiso48", "ldiso109"}))

}  // namespace arfds
