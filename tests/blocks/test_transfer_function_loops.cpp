// transfer_function's direct feedthrough (issue 28, finding 12): a strictly proper
// num/den outputs its states alone, so it closes a feedback loop as
// convolution_first_order's K/(s+W) does; a proper one with a direct term still makes
// an algebraic loop; a zero leading denominator coefficient is refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "engine/diagram.hpp"
#include "engine/error.hpp"
#include "engine/simulation.hpp"

using namespace arfds;

namespace {
std::string loop(const std::string& num, const std::string& den) {
  return R"(diagram: loop
blocks:
  - {name: r, type: constant, params: {value: 1}}
  - {name: e, type: sum, inputs: [r, tf], params: {signs: "+-"}}
  - {name: tf, type: transfer_function, inputs: {u: e}, params: {num: )" + num + ", den: " + den + "}}\n";
}
}  // namespace

TEST_CASE("a strictly proper transfer_function closes a feedback loop", "[transfer_function][loop]") {
  // y = G e, e = 1 - y, G = 1/(s+1): y' = -2y + 1, y(t) = (1 - e^{-2t})/2.
  auto d = Diagram::load_string(loop("[1]", "[1, 1]"));
  Simulation sim(d);
  sim.options().steps_per_second = 1000;
  sim.run_until(1.0);
  const double exact = 0.5 * (1.0 - std::exp(-2.0));
  // Case a holds the input over each step: first-order in h (1 ms here).
  CHECK(std::abs(sim.signal("tf") - exact) < 2e-3);
  // The same loop from convolution_first_order K/(s+W) gives the same numbers.
  auto c = Diagram::load_string(R"(diagram: loop
blocks:
  - {name: r, type: constant, params: {value: 1}}
  - {name: e, type: sum, inputs: [r, tf], params: {signs: "+-"}}
  - {name: tf, type: convolution_first_order, inputs: {u: e}, params: {W: 1, K: 1}}
)");
  Simulation ref(c);
  ref.options().steps_per_second = 1000;
  ref.run_until(1.0);
  CHECK(sim.signal("tf") == Approx(ref.signal("tf")).epsilon(1e-12));
  // Second order, strictly proper: 2/(s^2 + 3s + 2) in the loop: y'' + 3y' + 4y = 2, y -> 0.5.
  auto d2 = Diagram::load_string(loop("[2]", "[1, 3, 2]"));
  Simulation s2(d2);
  s2.options().steps_per_second = 1000;
  s2.run_until(20.0);
  CHECK(s2.signal("tf") == Approx(0.5).epsilon(1e-6));
}

TEST_CASE("a transfer_function with a direct term in a loop is an algebraic loop", "[transfer_function][loop]") {
  // (s+2)/(s+1) = 1 + 1/(s+1): the direct term reads the current input.
  CHECK_THROWS_WITH(Diagram::load_string(loop("[1, 2]", "[1, 1]")), Catch::Contains("algebraic loop"));
}

TEST_CASE("a zero leading denominator coefficient is refused", "[transfer_function]") {
  CHECK_THROWS_WITH(Diagram::load_string(loop("[1]", "[0, 1, 1]")),
                    Catch::Contains("block 'tf'") && Catch::Contains("leading coefficient is 0"));
}
