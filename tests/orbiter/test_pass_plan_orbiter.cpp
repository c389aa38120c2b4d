// The whole orbiter (guidance, the autopilot figures, aerodynamics, equations of motion)
// flown with the pass plan (fixed blocks once, minor-pass skips, common subexpressions:
// engine/kernel/simulation.cpp plan_passes) and as drawn (every block on every pass): every
// signal and state agrees bit for bit at every step, under RK2 and RK4. The first 400 s
// cover the constant-attitude, heat-rate and equilibrium-glide phases and the first
// bank reversal.
#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include "entry_fixture.hpp"

using namespace arfds;

namespace {
std::vector<double> fly(bool plan, Scheme scheme, double t_end_s, std::size_t& steps,
                        bool compiled = true, Simulation::PlanStats* stats = nullptr) {
  Simulation sim(arfds::test::orbiter());
  sim.options().steps_per_second = 25;
  sim.options().scheme = scheme;
  sim.options().plan_passes = plan;
  sim.options().compiled_tapes = compiled;
  std::vector<double> all;
  sim.start();
  while (sim.time() < t_end_s) {
    sim.evaluate();
    all.insert(all.end(), sim.context().sig.begin(), sim.context().sig.end());
    all.insert(all.end(), sim.context().x.begin(), sim.context().x.end());
    sim.step();
  }
  steps = static_cast<std::size_t>(sim.steps_taken());
  if (stats) *stats = sim.plan_stats();
  return all;
}
}  // namespace

TEST_CASE("the orbiter flies the same bit for bit with and without the pass plan", "[plan][orbiter]") {
  for (Scheme scheme : {Scheme::RK2, Scheme::RK4}) {
    std::size_t n_plan = 0, n_drawn = 0;
    const auto planned = fly(true, scheme, 400.0, n_plan);
    const auto drawn = fly(false, scheme, 400.0, n_drawn);
    INFO("scheme " << static_cast<int>(scheme));
    REQUIRE(n_plan == 10000);
    REQUIRE(planned.size() == drawn.size());
    CHECK(std::memcmp(planned.data(), drawn.data(), planned.size() * sizeof(double)) == 0);
  }
}

// The plan's runs of lowered blocks (sums, gains, limiters...) run as tapes: compiled code
// generated at build time (cmake/codegen.cmake), or interpreted. Both compute what
// the blocks compute one call at a time, bit for bit.
TEST_CASE("the orbiter's compiled tapes compute what its blocks do, bit for bit", "[plan][orbiter]") {
  std::size_t n_compiled = 0, n_interpreted = 0, n_drawn = 0;
  Simulation::PlanStats compiled{}, interpreted{}, drawn_stats{};
  const auto with_code = fly(true, Scheme::RK2, 400.0, n_compiled, true, &compiled);
  const auto with_interpreter = fly(true, Scheme::RK2, 400.0, n_interpreted, false, &interpreted);
  const auto drawn = fly(false, Scheme::RK2, 400.0, n_drawn, true, &drawn_stats);
  // The file the build generates from this diagram matches this plan: every tape runs
  // compiled code, and they hold most of the small blocks.
  CHECK(compiled.tapes > 0);
  CHECK(compiled.compiled_tapes == compiled.tapes);
  CHECK(compiled.tape_ops >= 100);
  CHECK(interpreted.tapes == compiled.tapes);
  CHECK(interpreted.compiled_tapes == 0);
  CHECK(drawn_stats.tapes == 0);  // evaluated as drawn: one call per block
  REQUIRE(n_compiled == 10000);
  REQUIRE(with_code.size() == drawn.size());
  REQUIRE(with_interpreter.size() == drawn.size());
  CHECK(std::memcmp(with_code.data(), drawn.data(), drawn.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(with_interpreter.data(), drawn.data(), drawn.size() * sizeof(double)) == 0);
}
