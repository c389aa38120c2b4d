// Toy blocks for the scenario tests (the engine tests' fixture pattern, with
// their own type names): known closed-form signals, so stop crossings and
// recorded rows can be checked against hand calculations.
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"

namespace arfds::scenario_test {

// y = t
class ScnClock final : public Block {
 public:
  explicit ScnClock(BlockSetup& s) : y_(s.output("y", SigType::Real, "s")) {}
  void output(Context& c) const override { out(c, y_, c.t); }

 private:
  std::uint32_t y_;
};

// A falling ramp: y = y0 - rate * t (an altitude in ft, say).
class ScnFall final : public Block {
 public:
  explicit ScnFall(BlockSetup& s)
      : y_(s.output("y", SigType::Real, "ft")),
        y0_(s.param("y0")),
        rate_(s.param("rate")) {}
  void output(Context& c) const override { out(c, y_, param(c, y0_) - param(c, rate_) * c.t); }

 private:
  std::uint32_t y_, y0_, rate_;
};

// y = x, dx/dt = u (no feedthrough).
class ScnIntegrator final : public Block {
 public:
  explicit ScnIntegrator(BlockSetup& s)
      : u_(s.input("u", SigType::Real, false)),
        y_(s.output("y", SigType::Real, "ft/s")),
        x0_(s.param("x0")) {
    s.continuous_states(1);
  }
  void init(Context& c, double) const override { x(c)[0] = param(c, x0_); }
  void output(Context& c) const override { out(c, y_, x(c)[0]); }
  void derivatives(Context& c) const override { xdot(c)[0] = in(c, u_); }

 private:
  std::uint32_t u_, y_, x0_;
};

// y = k u
class ScnGain final : public Block {
 public:
  explicit ScnGain(BlockSetup& s)
      : u_(s.input("u")), y_(s.output("y", SigType::Real, "ft/s2")), k_(s.param("k")) {}
  void output(Context& c) const override { out(c, y_, param(c, k_) * in(c, u_)); }

 private:
  std::uint32_t u_, y_, k_;
};

ARFDS_REGISTER_BLOCK(ScnClock, "scn_clock", "y = t", {}, {}, {"y"})
ARFDS_REGISTER_BLOCK(ScnFall, "scn_fall", "y = y0 - rate t",
                     (std::vector<ParamDoc>{pd::run("y0", "ft", "value at t = 0", 1000.0), pd::run("rate", "ft/s", "fall rate", 10.0)}),
                     {}, {"y"})
ARFDS_REGISTER_BLOCK(ScnIntegrator, "scn_integrator", "dy/dt = u",
                     (std::vector<ParamDoc>{pd::run("x0", "ft/s", "initial value", 0.0)}), {"u"}, {"y"})
ARFDS_REGISTER_BLOCK(ScnGain, "scn_gain", "y = k u", (std::vector<ParamDoc>{pd::run("k", "-", "gain", 1.0)}), {"u"}, {"y"})

}  // namespace arfds::scenario_test
