// Rates: per-pass blocks run on every pass, once-per-step blocks at the major
// pass only (seeing the completed state's inputs), sampled blocks exactly at
// their sample times, and update() after the step of each hit.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;

namespace {
const char* kRates = R"(
diagram: rates
parameters:
  DT_SAMPLE: {value: 0.2, unit: s, doc: sampling period}
  FS1: {value: 1, unit: "-", doc: switch gating the sampled rate}
blocks:
  - {name: clock, type: test_clock}
  - {name: every_pass, type: test_probe, inputs: {u: clock}}
  - {name: once_per_step, type: test_probe, inputs: {u: clock}, rate: step}
  - {name: sampled, type: test_probe, inputs: {u: clock}, rate: {sampled: DT_SAMPLE, when: FS1}}
)";
}

TEST_CASE("per-pass, once-per-step and sampled rates", "[rates]") {
  auto d = Diagram::load_string(kRates);
  Simulation sim(d);
  sim.options().steps_per_second = 25;  // h = 0.04 s, sampled every 5 steps
  sim.options().scheme = Scheme::RK4;   // 4 passes a step
  std::vector<double> sampled_seen_times, step_seen;
  sim.set_observer([&](const Simulation& s) {
    step_seen.push_back(s.signal("once_per_step.seen") - s.time());
    if (s.context().step % 5 == 0) sampled_seen_times.push_back(s.signal("sampled.seen"));
  });
  sim.start();
  for (int i = 0; i < 20; ++i) sim.step();
  sim.evaluate();
  // Per pass: 4 passes x 20 steps + the final evaluation.
  CHECK(sim.signal("every_pass.calls") == 81);
  // Once per step: at each major pass, and it saw t_n, never a minor pass's time.
  CHECK(sim.signal("once_per_step.calls") == 21);
  for (double e : step_seen) CHECK(e == 0.0);
  // Sampled at 0.2 s: hits at steps 0, 5, 10, 15, 20 and it saw those times.
  CHECK(sim.signal("sampled.calls") == 5);
  REQUIRE(sampled_seen_times.size() == 5);
  for (std::size_t k = 0; k < 5; ++k) CHECK(sampled_seen_times[k] == Approx(0.2 * k).margin(1e-12));
  // update() ran after each hit's step: 4 completed hits in 20 steps (the 5th
  // hit's step has not been taken yet), holding the input of the last hit.
  CHECK(sim.signal("sampled.updates") == 4);
  CHECK(sim.signal("sampled.held") == Approx(0.6).margin(1e-12));
  // once-per-step update ran every step and holds the previous major input.
  CHECK(sim.signal("once_per_step.updates") == 20);
  CHECK(sim.signal("once_per_step.held") == Approx(0.76).margin(1e-12));
}

TEST_CASE("a 'when' switch at 0 makes a sampled block run every pass", "[rates]") {
  auto d = Diagram::load_string(kRates);
  Simulation sim(d);
  sim.set_param("FS1", 0.0);
  sim.options().scheme = Scheme::RK2;
  sim.start();
  for (int i = 0; i < 10; ++i) sim.step();
  sim.evaluate();
  CHECK(sim.signal("sampled.calls") == 21);
}

TEST_CASE("control sampling set apart from the integration step", "[rates]") {
  // Equations of motion at 100 steps/s, the sampled block held at 25 Hz.
  auto d = Diagram::load_string(kRates);
  Simulation sim(d);
  sim.set_param("DT_SAMPLE", 0.04);
  sim.options().steps_per_second = 100;
  sim.run_until(1.0);
  CHECK(sim.signal("sampled.calls") == 26);  // t = 0, 0.04, ..., 1.00
  CHECK(sim.signal("once_per_step.calls") == 101);
}

TEST_CASE("a sampling period that is not a multiple of the step is refused", "[rates]") {
  auto d = Diagram::load_string(kRates);
  Simulation sim(d);
  sim.set_param("DT_SAMPLE", 0.05);
  sim.options().steps_per_second = 25;
  CHECK_THROWS_WITH(sim.start(), Catch::Contains("sampled") && Catch::Contains("not a whole multiple"));
}

TEST_CASE("a NaN stops the run naming the signal, its block and the time", "[faults]") {
  // dx/dt = -lambda x with lambda = NaN from t = 0: the first evaluation is fine
  // (x0 = 1), the state turns NaN after the first step.
  auto d = Diagram::load_string(R"(
blocks:
  - {name: ode, type: test_ode, params: {problem: 0, lambda: 1.0, x0: 1.0}}
)");
  Simulation sim(d);
  sim.set_param("ode.lambda", std::nan(""));
  sim.options().steps_per_second = 10;
  try {
    sim.run_until(1.0);
    FAIL("no error");
  } catch (const RunError& e) {
    CHECK_THAT(e.what(), Catch::Contains("t = 0.1 s") && Catch::Contains("'ode.y'") &&
                             Catch::Contains("block 'ode' (test_ode)"));
  }
}

TEST_CASE("sample() reads a non-feedthrough input after its producer ran", "[rates]") {
  // The delay feeds the gain that feeds it: the loop is broken by the delay, which the
  // scheduler puts first; its sample() still sees this pass's gain output.
  auto d = Diagram::load_string(R"(
blocks:
  - {name: delay, type: test_delay, inputs: {u: g}}
  - {name: clock, type: test_clock}
  - {name: g, type: test_gain, inputs: {u: clock}, params: {k: 1}}
)");
  REQUIRE(d->blocks().front()->path() == "delay");
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.run_until(1.0);
  CHECK(sim.signal("delay") == Approx(0.9));  // the clock one step earlier
}

TEST_CASE("every non-finite value stops the run, and no finite one does", "[faults]") {
  // check_finite tests exponent bits; check it against std::isfinite on the values that
  // sit at the edges: +-inf, NaNs of both signs and payloads, the largest finite, the
  // smallest subnormal, -0.
  const double values[] = {std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::signaling_NaN(),
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::denorm_min(),
                           -0.0, 1.0};
  for (double v : values) {
    auto d = Diagram::load_string(R"(
inputs: [u]
blocks:
  - {name: g, type: test_gain, inputs: {u: u}, params: {k: 1}}
)");
    Simulation sim(d);
    sim.options().steps_per_second = 10;
    sim.set_input(*d->find_signal("u"), v);
    INFO("value " << v);
    if (std::isfinite(v)) {
      CHECK_NOTHROW(sim.run_until(0.3));
    } else {
      CHECK_THROWS_AS(sim.run_until(0.3), RunError);
    }
  }
}
