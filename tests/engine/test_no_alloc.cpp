// The per-step path allocates nothing: global operator new is counted while
// steps run.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "../common/alloc_counter.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

using arfds::test::g_allocs;
using arfds::test::g_counting;

using namespace arfds;

TEST_CASE("no heap allocation after load, on any pass or scheme", "[alloc]") {
  if (!arfds::test::kAllocCounting) {
    WARN("SKIPPED: allocation counting is off under AddressSanitizer (the normal build checks it)");
    return;
  }
  auto d = Diagram::load_string(R"(
parameters:
  DT: {value: 0.08, unit: s, doc: sample period}
blocks:
  - {name: clock, type: test_clock}
  - {name: fb, type: test_gain, inputs: {u: ode}, params: {k: -1.0}}
  - {name: ode, type: test_ode, inputs: {u: fb}, params: {problem: 2}}
  - {name: s, type: test_probe, inputs: {u: clock}, rate: {sampled: DT}}
  - {name: p, type: test_probe, inputs: {u: ode}, rate: step}
)");
  for (Scheme sc : {Scheme::RK2, Scheme::RK4, Scheme::AM2, Scheme::AM4}) {
    Simulation sim(d);
    sim.options().scheme = sc;
    sim.start();
    sim.override_signal(*d->find_signal("fb.y"), 0.5);  // overrides are set up before counting
    sim.step();
    g_allocs = 0;
    g_counting = true;
    for (int i = 0; i < 500; ++i) sim.step();
    sim.evaluate();
    g_counting = false;
    CHECK(g_allocs.load() == 0);
  }
}
