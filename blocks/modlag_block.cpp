// modlag: actuator with gain, rate and position limits (listing MODLAG; called at
// 006166-006204 after each step, rate output as ELERL = (DELEL - X1)*HI at 006213).
// u and the optional rate inputs are not feedthrough (y is the state); they are read in
// sample(), at the end of the major pass, and used in update().
// The first step's past command: by default UPAST = u (no slope); past_zero = 1 starts it
// from 0 as the listing does (PASTD = PASTR = PASTL = 0 at 000735, U1 = PASTL at 006007:
// the first step's command ramps from 0, a one-step kick of the panels).
#include "blocks/modlag.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/discrete_state.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class ModlagBlock final : public Block {
 public:
  struct State {
    double y, rate, upast, u, rmin, rmax, h;
    int started;
  };
  explicit ModlagBlock(BlockSetup& s)
      : u_(s.input("u", SigType::Real, false)),
        rmin_in_(s.optional_input("rate_min", SigType::Real, false)),
        rmax_in_(s.optional_input("rate_max", SigType::Real, false)),
        y_(s.output("y")), rate_(s.output("rate")),
        gain_(s.param("gain")),
        rmin_(s.param("rate_min")),
        rmax_(s.param("rate_max")),
        pmin_(s.param("min")),
        pmax_(s.param("max")),
        init_(s.param("initial")),
        past_zero_(s.param("past_zero")) {
    s.output_depends_on(OutputDependence::DiscreteState);
    s.work<State>();
    s.uses_sample();
  }
  void init(Context& c, double period_s) const override {
    if (!(param(c, pmin_) <= param(c, pmax_))) throw RunError("block '" + path() + "': min > max");
    // Crossed rate limits ran the actuator the wrong way. Wired as inputs they are the
    // model's (the orbiter's hinge-moment limits), as in the listing's MODLAG.
    if (!rmin_in_ && !rmax_in_ && !(param(c, rmin_) <= param(c, rmax_)))
      throw RunError("block '" + path() + "': rate_min > rate_max");
    auto& st = work<State>(c);
    st = State{};
    st.y = nl_clamp(param(c, init_), param(c, pmin_), param(c, pmax_));
    st.h = period_s;
  }
  void output(Context& c) const override {
    const auto& st = work<State>(c);
    out(c, y_, st.y);
    out(c, rate_, st.rate);
  }
  void sample(Context& c) const override {
    auto& st = work<State>(c);
    st.u = in(c, u_);
    st.rmin = rmin_in_ ? in(c, *rmin_in_) : param(c, rmin_);
    st.rmax = rmax_in_ ? in(c, *rmax_in_) : param(c, rmax_);
  }
  void update(Context& c) const override {
    auto& st = work<State>(c);
    if (!st.started) st.upast = param(c, past_zero_) > 0.5 ? 0.0 : st.u;
    const ModlagLimits lim{st.rmin, st.rmax, param(c, pmin_), param(c, pmax_)};
    const double y1 = modlag_step(st.u, st.y, param(c, gain_), lim, st.upast, st.y, st.h);
    st.rate = (y1 - st.y) / st.h;  // 006213
    st.y = y1;
    st.upast = st.u;
    st.started = 1;
  }
  // Position, past command and rate (the rate output is the last step's), for linear
  // analysis (engine/kernel/discrete_state.hpp).
  static std::size_t discrete_state(const Block& b, Context& c, double** out, std::size_t max) {
    auto& st = static_cast<const ModlagBlock&>(b).work<State>(c);
    double* p[] = {&st.y, &st.upast, &st.rate};
    for (std::size_t i = 0; i < 3 && i < max; ++i) out[i] = p[i];
    return 3;
  }
 private:
  static double nl_clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
  std::uint32_t u_;
  std::optional<std::uint32_t> rmin_in_, rmax_in_;
  std::uint32_t y_, rate_, gain_, rmin_, rmax_, pmin_, pmax_, init_, past_zero_;
};
const DiscreteStateRegistrar modlag_discrete_state{"modlag", &ModlagBlock::discrete_state};
ARFDS_REGISTER_BLOCK(ModlagBlock, "modlag", "actuator lag with rate and position limits (MODLAG)",
    (std::vector<ParamDoc>{pd::run("gain", "1/s", "lag gain (10 elevons, 20 rudder)"),
                           pd::run("rate_min", "units/s", "lower rate limit (or input rate_min)", -1e30),
                           pd::run("rate_max", "units/s", "upper rate limit (or input rate_max)", 1e30),
                           pd::run("min", "units", "lower deflection limit", -1e30),
                           pd::run("max", "units", "upper deflection limit", 1e30),
                           pd::run("initial", "units", "deflection at t0", 0.0),
                           pd::run("past_zero", "bool", "1: the first step's past command is 0 (listing 000735), 0: the command", 0.0)}),
    (std::vector<std::string>{"u", "rate_min (optional)", "rate_max (optional)"}),
    (std::vector<std::string>{"y", "rate (units/s)"}))
}  // namespace arfds
