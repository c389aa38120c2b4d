// Modes against a damped oscillator x'' + 2 zeta w x' + w^2 x = 0 (w = 2 rad/s,
// zeta = 0.1): the eigenvalues of the linearised diagram, and the frequency (zero
// crossings) and damping (logarithmic decrement) of its simulated free response.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "linear/analysis.hpp"

using namespace arfds;
using namespace arfds::linear;

namespace {
const char* kOsc = R"(
diagram: oscillator
parameters:
  IDELT: {value: 100, unit: 1/s, doc: steps per second}
  ISKEM: {value: 2, unit: "-", doc: RK4}
run_options: {steps_per_second: IDELT, scheme: ISKEM}
blocks:
  - {name: acc, type: sum, inputs: [x, v], params: {gains: [4, 0.4], signs: "--"}}
  - {name: v, type: integrator, inputs: {u: acc}}
  - {name: x, type: integrator, inputs: {u: v}, params: {initial: 1}}
)";
}

TEST_CASE("oscillator: eigenvalues, frequency and damping of the simulated response", "[linear][modes]") {
  OperatingPoint op(Diagram::load_string(kOsc), {});
  const LinearModel m = linearize_continuous(op, {}, {"x"});
  const auto md = modes(m);
  REQUIRE(md.size() == 1);
  CHECK(md[0].wn_rad_s == Approx(2.0).epsilon(1e-8));
  CHECK(md[0].zeta == Approx(0.1).epsilon(1e-7));
  // The free response: zero crossings give the damped frequency, successive peaks the decrement.
  Simulation& sim = op.sim();
  op.restore();
  std::vector<double> cross, peaks;
  double xp = sim.signal(*sim.diagram().find_signal("x")), xpp = xp, tp = sim.time();
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    sim.evaluate();
    const double x = sim.signal(*sim.diagram().find_signal("x")), t = sim.time();
    if ((xp < 0) != (x < 0)) cross.push_back(tp + (t - tp) * xp / (xp - x));
    if (xp > xpp && xp > x && xp > 0) peaks.push_back(xp);
    xpp = xp;
    xp = x;
    tp = t;
  }
  REQUIRE(cross.size() > 6);
  REQUIRE(peaks.size() > 3);
  const double Td = 2 * (cross[5] - cross[1]) / 4;
  const double wd = 2 * 3.14159265358979323846 / Td;
  const double delta = std::log(peaks[1] / peaks[2]);
  const double zeta_sim = delta / std::sqrt(4 * 9.8696044010893586 + delta * delta);
  CHECK(wd == Approx(md[0].wn_rad_s * std::sqrt(1 - md[0].zeta * md[0].zeta)).epsilon(1e-3));
  CHECK(zeta_sim == Approx(md[0].zeta).epsilon(2e-2));
}
