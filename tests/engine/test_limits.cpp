// Limits on absurd-but-finite rates (docs/hardening.md, "Guarantees"): a sampling period of
// 2^32 steps or more, and an integration rate above kMaxStepsPerSecond, are RunErrors that
// name the block and the numbers, never a wrapped cast (SIGFPE) or a run that never advances.
#include <catch2/catch.hpp>

#include <string>

#include "engine/diagram.hpp"
#include "engine/simulation.hpp"

using namespace arfds;

namespace {
std::string sampled_diagram(const std::string& period) {
  return R"(
parameters:
  DT: {value: )" + period + R"(, unit: s, doc: sampling period}
blocks:
  - {name: clock, type: test_clock}
  - {name: s, type: test_probe, inputs: {u: clock}, rate: {sampled: DT}}
)";
}
}  // namespace

TEST_CASE("a sampling period of 2^32 steps or more is a RunError, not a SIGFPE", "[limits]") {
  // 1e20 s at 10 steps/s is 1e21 steps: the 32-bit cast of the stride once wrapped to 0
  // and the per-step modulo divided by zero (issue 28, finding 1).
  for (const char* period : {"1e20", "429496729.6", "1e300"}) {
    INFO("period " << period);
    auto d = Diagram::load_string(sampled_diagram(period));
    Simulation sim(d);
    sim.options().steps_per_second = 10;
    try {
      sim.start();
      FAIL("no error");
    } catch (const RunError& e) {
      CHECK_THAT(e.what(), Catch::Contains("block 's'") && Catch::Contains("more than the limit of 4294967295 steps"));
    }
  }
}

TEST_CASE("the longest sampling period allowed runs and samples at step 0 only", "[limits]") {
  // 429496729.5 s at 10 steps/s = 4294967295 steps, the largest stride.
  auto d = Diagram::load_string(sampled_diagram("429496729.5"));
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.run_until(1.0);
  CHECK(sim.signal("s.seen") == 0.0);  // the clock at t = 0, held since
}

TEST_CASE("an integration rate above 1e6 steps/s is refused with the number", "[limits]") {
  auto d = Diagram::load_string(sampled_diagram("0.2"));
  for (double rate : {1e300, 1.0000001e6}) {
    Simulation sim(d);
    sim.options().steps_per_second = rate;
    CHECK_THROWS_WITH(sim.start(), Catch::Contains("above the limit of 1e+06"));
  }
  Simulation ok(d);
  ok.options().steps_per_second = 1e6;
  CHECK_NOTHROW(ok.start());
}
