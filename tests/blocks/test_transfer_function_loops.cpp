// transfer_function's direct feedthrough (issue 28, finding 12): a strictly proper
// num/den outputs its states alone, so it closes a feedback loop as
// convolution_first_order's K/(s+W) does; a proper one with a direct term still makes
// an algebraic loop; a zero leading denominator coefficient is refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/load_warnings.hpp"
#include "engine/kernel/simulation.hpp"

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

// An unstable transfer function (a root of den with a positive real part) loads with a
// warning at its block, which `arfds check` and `arfds run` print; a stable or marginal one
// (a root at 0: an integrator) gets none. Roots by hand: s - 2 -> 2; s^2 - 2s + 5 -> 1 +- 2i;
// s^2 - 1 -> +-1; s^2 + 3s + 2 -> -1, -2; s^2 + 2s + 5 -> -1 +- 2i; s (den [1, 0]) -> 0.
TEST_CASE("an unstable transfer_function loads with a warning naming the block", "[transfer_function][warning]") {
  auto warnings = [](const std::string& den) {
    const auto d = Diagram::load_string("diagram: w\nblocks:\n  - {name: r, type: constant, params: {value: 1}}\n"
                                        "  - {name: tf, type: transfer_function, inputs: {u: r}, params: {num: [1], den: " +
                                            den + "}}\n",
                                        "w.yaml");
    return load_warnings(d);
  };
  for (const char* unstable : {"[1, -2]", "[1, -2, 5]", "[1, 0, -1]", "[1, 1, -2]"}) {
    INFO(unstable);
    const auto w = warnings(unstable);
    REQUIRE(w.size() >= 1);
    CHECK_THAT(w[0], Catch::Contains("w.yaml:4:5: warning: block 'tf': unstable: den has"));
  }
  CHECK_THAT(warnings("[1, -2]")[0], Catch::Contains("the root 2 (positive real part)"));
  for (const char* stable : {"[1, 2]", "[1, 3, 2]", "[1, 2, 5]", "[1, 0]"}) {
    INFO(stable);
    CHECK(warnings(stable).empty());
  }
}
