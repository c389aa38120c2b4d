// The pass plan (Simulation::plan_passes): blocks fixed for the run run once, minor
// passes skip blocks whose inputs cannot have moved, and a repeated block copies its
// twin. Checked two ways: the evaluation counts the plan promises, and bit-identical
// signals against the same run with RunOptions::plan_passes = false (every block on
// every pass, as drawn), including overrides that force and release fixed and twinned
// signals mid-run.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/registry.hpp"
#include "engine/kernel/simulation.hpp"

namespace arfds::test {
namespace {
// output() calls per block path, for the counting gain below (tests run single-threaded).
std::map<std::string, int>& calls() {
  static std::map<std::string, int> c;
  return c;
}
}  // namespace

// y = k u, declared InputsOnly, counting its output() calls outside the run.
class TestCountedGain final : public Block {
 public:
  explicit TestCountedGain(BlockSetup& s)
      : u_(s.input("u")), y_(s.output("y")), k_(s.param("k")) {
    s.output_depends_on(OutputDependence::InputsOnly);
  }
  void output(Context& c) const override {
    ++calls()[path()];
    out(c, y_, param(c, k_) * in(c, u_));
  }

 private:
  std::uint32_t u_, y_, k_;
};
ARFDS_REGISTER_BLOCK(TestCountedGain, "test_counted_gain", "y = k u, counting calls", (std::vector<ParamDoc>{pd::run("k", "-", "gain", 1.0)}), {"u"}, {"y"})

// y = t with the default dependence (Anything: its output() might change its own state
// on any pass), counting its output() calls.
class TestCountedTime final : public Block {
 public:
  explicit TestCountedTime(BlockSetup& s) : y_(s.output("y")) {}
  void output(Context& c) const override {
    ++calls()[path()];
    out(c, y_, c.t);
  }

 private:
  std::uint32_t y_;
};
ARFDS_REGISTER_BLOCK(TestCountedTime, "test_counted_time", "y = t, counting calls", {}, {}, {"y"})
}  // namespace arfds::test

using namespace arfds;

namespace {
const char* kPlan = R"(
diagram: plan
parameters:
  K: {value: 2.0, unit: "-", doc: gain}
blocks:
  - {name: clock, type: test_clock}
  - {name: c3, type: constant, params: {value: 3.0}}
  - {name: c3_again, type: constant, params: {value: 3.0}}
  - {name: fixed_gain, type: test_counted_gain, inputs: {u: c3}, params: {k: K}}
  - {name: moving, type: test_counted_gain, inputs: {u: clock}, params: {k: K}}
  - {name: twin, type: test_counted_gain, inputs: {u: clock}, params: {k: K}}
  - {name: other_k, type: test_counted_gain, inputs: {u: clock}, params: {k: 3.0}}
  - {name: held, type: unit_delay, inputs: {u: moving}}
  - {name: from_held, type: test_counted_gain, inputs: {u: held}, params: {k: K}}
  - {name: big, type: compare, inputs: {a: clock, b: c3}, params: {op: gt}}
  - {name: big_again, type: compare, inputs: {a: clock, b: c3_again}, params: {op: gt}}
  - {name: pick, type: switch, inputs: {cond: big_again, a: twin, b: other_k}}
  - {name: total, type: sum, inputs: [fixed_gain, pick, from_held, big]}
  - {name: x, type: integrator, inputs: {u: total}}
)";

int count(const std::string& path) { return arfds::test::calls()[path]; }

// Every signal after every major pass, for a run of `steps` RK4 steps of diagram `yaml`;
// `script` may force or release signals before a given step.
std::vector<std::vector<double>> history(bool plan, int steps,
                                         const std::function<void(Simulation&, int)>& script,
                                         const char* yaml = kPlan) {
  auto d = Diagram::load_string(yaml);
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.options().scheme = Scheme::RK4;
  sim.options().plan_passes = plan;
  std::vector<std::vector<double>> h;
  sim.start();
  for (int k = 0; k < steps; ++k) {
    script(sim, k);
    sim.evaluate();
    h.push_back(sim.context().sig);
    h.back().insert(h.back().end(), sim.context().x.begin(), sim.context().x.end());
    sim.step();
  }
  return h;
}

bool bit_equal(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].size() != b[k].size() || std::memcmp(a[k].data(), b[k].data(), a[k].size() * sizeof(double)) != 0)
      return false;
  return true;
}
}  // namespace

TEST_CASE("the pass plan runs fixed blocks once, skips unmoved blocks on minor passes and copies twins",
          "[plan]") {
  arfds::test::calls().clear();
  auto d = Diagram::load_string(kPlan);
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.options().scheme = Scheme::RK4;  // 4 passes a step
  sim.start();
  for (int k = 0; k < 10; ++k) sim.step();
  sim.evaluate();
  // 10 steps x 4 passes + the final major pass = 41 passes, 11 of them major.
  CHECK(count("fixed_gain") == 1);  // a gain on a constant: once, when the run starts
  CHECK(count("moving") == 41);     // reads the clock: every pass
  CHECK(count("twin") == 0);        // same type, input and K as `moving`: copies it
  CHECK(count("other_k") == 41);    // k differs: not a twin
  CHECK(count("from_held") == 11);  // fed by a unit delay: nothing moves on minor passes
  // The twins computed what they would have: twin = moving, big_again = big.
  CHECK(sim.signal("twin.y") == sim.signal("moving.y"));
  CHECK(sim.signal("big_again.y") == sim.signal("big.y"));
  CHECK(sim.signal("fixed_gain.y") == 6.0);

  arfds::test::calls().clear();
  Simulation drawn(d);
  drawn.options().steps_per_second = 10;
  drawn.options().scheme = Scheme::RK4;
  drawn.options().plan_passes = false;
  drawn.start();
  for (int k = 0; k < 10; ++k) drawn.step();
  drawn.evaluate();
  CHECK(count("fixed_gain") == 41);
  CHECK(count("twin") == 41);
  CHECK(count("from_held") == 41);
}

TEST_CASE("planned and as-drawn runs agree bit for bit, with overrides of fixed and twinned signals",
          "[plan]") {
  auto none = [](Simulation&, int) {};
  CHECK(bit_equal(history(true, 60, none), history(false, 60, none)));

  // Force the constant under the fixed gain (so the fixed set runs again), force the
  // block a twin copies (the twin must keep computing its own value), then release both.
  auto forcing = [](Simulation& s, int k) {
    const auto c3 = *s.diagram().find_signal("c3.y");
    const auto moving = *s.diagram().find_signal("moving.y");
    if (k == 10) s.override_signal(c3, 5.0);
    if (k == 20) s.override_signal(moving, -1.0);
    if (k == 25) s.override_signal(c3, 7.0);
    if (k == 30) s.release_signal(c3);
    if (k == 40) s.release_signal(moving);
  };
  const auto planned = history(true, 60, forcing);
  CHECK(bit_equal(planned, history(false, 60, forcing)));
  // And the overrides took: fixed_gain = K * forced c3 while forced, 6 after release.
  auto d = Diagram::load_string(kPlan);
  const auto fg = *d->find_signal("fixed_gain.y"), tw = *d->find_signal("twin.y"),
             mv = *d->find_signal("moving.y");
  CHECK(planned[15][fg] == 10.0);
  CHECK(planned[27][fg] == 14.0);
  CHECK(planned[35][fg] == 6.0);
  CHECK(planned[22][mv] == -1.0);
  CHECK(planned[22][tw] == Approx(2.0 * 2.2).margin(1e-12));  // its own K t at t = 2.2 s
}

namespace {
// A minor pass only feeds the integrator its stage derivatives: blocks whose outputs
// no derivatives() call reads (directly or through a chain) are skipped there.
const char* kMinorCone = R"(
diagram: cone
blocks:
  - {name: clock, type: test_clock}
  - {name: decay, type: integrator, inputs: {u: minus_decay}, params: {initial: 1.0}}
  - {name: minus_decay, type: test_counted_gain, inputs: {u: decay}, params: {k: -1.0}}
  - {name: rate, type: test_counted_gain, inputs: {u: clock}, params: {k: 2.0}}
  - {name: ramp, type: integrator, inputs: {u: rate}}
  - {name: unread, type: test_counted_gain, inputs: {u: clock}, params: {k: 3.0}}
  - {name: unread_chain, type: test_counted_gain, inputs: {u: unread}, params: {k: 1.0}}
  - {name: held, type: unit_delay, inputs: {u: unread_chain}}
  - {name: side_effects, type: test_counted_time}
)";
}  // namespace

TEST_CASE("minor passes run only what the stage derivatives read, and Anything blocks", "[plan]") {
  arfds::test::calls().clear();
  auto d = Diagram::load_string(kMinorCone);
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.options().scheme = Scheme::RK4;
  sim.start();
  for (int k = 0; k < 10; ++k) sim.step();
  sim.evaluate();
  // 41 passes, 11 major (see above).
  CHECK(count("rate") == 41);          // the ramp integrator's input
  CHECK(count("minus_decay") == 41);   // drawn after the integrator it feeds (no feedthrough)
  CHECK(count("unread") == 11);        // moves, but only a unit delay reads it, at pass 0
  CHECK(count("unread_chain") == 11);
  CHECK(count("side_effects") == 41);  // Anything: kept on every pass
  // The integrals are still right: x' = -x from 1 (RK4, h = 0.1) and x' = 2t.
  CHECK(sim.signal("decay.y") == Approx(std::exp(-1.0)).epsilon(1e-6));
  CHECK(sim.signal("ramp.y") == Approx(1.0).epsilon(1e-12));
  // The delay sampled the major-pass value: 3 t at the previous step, t = 0.9 s.
  CHECK(sim.signal("held.y") == Approx(2.7).epsilon(1e-15));

  auto none = [](Simulation&, int) {};
  CHECK(bit_equal(history(true, 30, none, kMinorCone), history(false, 30, none, kMinorCone)));
}

namespace {
// Four chains clock -> gain -> limiter -> gain, declared chain by chain, then a sum and an
// integrator: 18 runs of one class in declaration order. Grouped by class (group_by_class in
// engine/kernel/simulation.cpp) the major pass needs six, the fewest its dependencies allow: the
// clocks, the first gains, the limiters, the second gains, the sum, the integrator. The
// gains of one chain cannot share a run (the second reads the limiter that reads the first).
const char* kChains = R"(
diagram: chains
blocks:
  - {name: t1, type: test_counted_time}
  - {name: a1, type: gain, inputs: {u: t1}, params: {k: 1.5}}
  - {name: l1, type: limiter, inputs: {u: a1}, params: {min: -1.0, max: 1.0}}
  - {name: b1, type: gain, inputs: {u: l1}, params: {k: 2.5}}
  - {name: t2, type: test_counted_time}
  - {name: a2, type: gain, inputs: {u: t2}, params: {k: 1.25}}
  - {name: l2, type: limiter, inputs: {u: a2}, params: {min: -2.0, max: 2.0}}
  - {name: b2, type: gain, inputs: {u: l2}, params: {k: 3.5}}
  - {name: t3, type: test_counted_time}
  - {name: a3, type: gain, inputs: {u: t3}, params: {k: 0.75}}
  - {name: l3, type: limiter, inputs: {u: a3}, params: {min: -3.0, max: 3.0}}
  - {name: b3, type: gain, inputs: {u: l3}, params: {k: 4.5}}
  - {name: t4, type: test_counted_time}
  - {name: a4, type: gain, inputs: {u: t4}, params: {k: 0.5}}
  - {name: l4, type: limiter, inputs: {u: a4}, params: {min: -4.0, max: 4.0}}
  - {name: b4, type: gain, inputs: {u: l4}, params: {k: 5.5}}
  - {name: total, type: sum, inputs: [b1, b2, b3, b4, t1]}
  - {name: x, type: integrator, inputs: {u: total}}
)";
}  // namespace

TEST_CASE("the pass lists run blocks of one class back to back, changing no value", "[plan]") {
  auto d = Diagram::load_string(kChains);
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.start();
  const Simulation::PlanStats st = sim.plan_stats();
  CHECK(st.major == 18);      // every block moves (the clocks read time)
  CHECK(st.major_runs == 6);  // clocks, gains, limiters, gains, sum, integrator
  Simulation drawn(d);
  drawn.options().plan_passes = false;
  drawn.start();
  CHECK(drawn.plan_stats().major_runs == 18);  // as declared: every neighbour differs
  // The gains and limiters are lowered blocks: one tape of 12 operations on each pass (the
  // integrator reads them all on the minor pass too), interpreted: the program has no
  // compiled code for this diagram.
  CHECK(st.tapes == 2);
  CHECK(st.tape_ops == 24);
  CHECK(st.compiled_tapes == 0);
  CHECK(drawn.plan_stats().tapes == 0);
  // The reordered passes compute what the declared order does, bit for bit (a block placed
  // before one it reads would see the previous pass's value).
  auto none = [](Simulation&, int) {};
  CHECK(bit_equal(history(true, 40, none, kChains), history(false, 40, none, kChains)));
}
