// Integrators against problems with known solutions: the error falls as h^p.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;

namespace {

const char* kDecay = R"(
diagram: decay
blocks:
  - {name: ode, type: test_ode, params: {problem: 0, lambda: 2.0, x0: 1.0}}
)";

double decay_error(Scheme s, double steps_per_s, bool predictor_only = false) {
  auto d = Diagram::load_string(kDecay);
  Simulation sim(d);
  sim.options().scheme = s;
  sim.options().steps_per_second = steps_per_s;
  sim.options().predictor_only = predictor_only;
  sim.run_until(2.0);
  REQUIRE(sim.time() == Approx(2.0));
  return std::abs(sim.signal("ode.y") - std::exp(-2.0 * 2.0));
}

double order(Scheme s, bool pred = false) {
  const double e1 = decay_error(s, 80, pred);
  const double e2 = decay_error(s, 160, pred);
  return std::log2(e1 / e2);
}

}  // namespace

TEST_CASE("halving h divides the error by 2^p", "[integrators]") {
  CHECK(order(Scheme::RK2) == Approx(2.0).margin(0.1));
  CHECK(order(Scheme::RK4) == Approx(4.0).margin(0.15));
  CHECK(order(Scheme::AM2) == Approx(2.0).margin(0.1));
  CHECK(order(Scheme::AM4) == Approx(4.0).margin(0.3));
}

TEST_CASE("RK2 one step equals Heun's formula by hand", "[integrators]") {
  // dx/dt = -2x, x0 = 1, h = 0.1: k1 = -2, k2 = -2(1 - 0.2) = -1.6, x1 = 1 + 0.05(-3.6) = 0.82
  auto d = Diagram::load_string(kDecay);
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.start();
  sim.step();
  sim.evaluate();
  CHECK(sim.signal("ode.y") == Approx(0.82).epsilon(1e-15));
}

TEST_CASE("Adams-Moulton starts with a Runge-Kutta step of its order", "[integrators]") {
  // The first AM2 step has no f_{n-1}: it must equal one RK2 step exactly.
  auto d = Diagram::load_string(kDecay);
  Simulation am(d), rk(d);
  am.options().scheme = Scheme::AM2;
  am.options().steps_per_second = 10;
  rk.options().steps_per_second = 10;
  am.start();
  rk.start();
  am.step();
  rk.step();
  am.evaluate();
  rk.evaluate();
  CHECK(am.signal("ode.y") == rk.signal("ode.y"));
  // AM4's first three steps are RK4 steps.
  Simulation am4(d), rk4(d);
  am4.options().scheme = Scheme::AM4;
  rk4.options().scheme = Scheme::RK4;
  for (auto* s : {&am4, &rk4}) {
    s->options().steps_per_second = 10;
    s->run_until(0.3);
  }
  CHECK(am4.signal("ode.y") == rk4.signal("ode.y"));
}

TEST_CASE("predictor-only is the Adams-Bashforth predictor, one pass a step", "[integrators]") {
  // AB2 after the RK2 start: x2 = x1 + h/2 (3 f1 - f0), with f = -2x.
  auto d = Diagram::load_string(kDecay);
  Simulation sim(d);
  sim.options().scheme = Scheme::AM2;
  sim.options().predictor_only = true;
  sim.options().steps_per_second = 10;
  CHECK(sim.passes_per_step() == 1);
  sim.run_until(0.1);
  const double x1 = sim.signal("ode.y");
  CHECK(x1 == Approx(0.82).epsilon(1e-15));  // starting step is RK2
  sim.run_until(0.2);
  const double expect = x1 + 0.05 * (3 * (-2 * x1) - (-2 * 1.0));
  CHECK(sim.signal("ode.y") == Approx(expect).epsilon(1e-15));
  // A predictor is first order worse than its corrector.
  CHECK(order(Scheme::AM2, true) == Approx(2.0).margin(0.15));
  CHECK(decay_error(Scheme::AM2, 20, true) > decay_error(Scheme::AM2, 20, false));
}

TEST_CASE("time-dependent derivative uses the pass's time", "[integrators]") {
  // dx/dt = cos t: RK4 is exact to 4th order; check against sin(t).
  auto d = Diagram::load_string(R"(
blocks:
  - {name: ode, type: test_ode, params: {problem: 1, x0: 0.0}}
)");
  Simulation sim(d);
  sim.options().scheme = Scheme::RK4;
  sim.options().steps_per_second = 25;
  sim.run_until(3.0);
  CHECK(sim.signal("ode.y") == Approx(std::sin(3.0)).margin(1e-8));
}
