// The sampled linear model of a second-order convolution block (its x(t_k) and stored input
// terms as discrete states, engine/kernel/discrete_state.hpp) against the block's own transfer
// function K/(s^2 + D s + E) by its zero-order-hold equivalent (the convolution with one
// Taylor term holds u over the step, appendix D): frequency response and poles. And the
// held blocks that a linear model names.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <string>

#include "linear/analysis.hpp"

using namespace arfds;
using namespace arfds::linear;

TEST_CASE("second-order convolution: sampled model = ZOH equivalent of its transfer function", "[linear][discrete]") {
  // At t = 1 s: the block has input history (at t0 its first pass has none to convolve).
  OperatingPointSpec spec;
  spec.at_s = 1.0;
  OperatingPoint op(Diagram::load(std::string(ARFDS_SOURCE_DIR) + "/tests/linear/second_order.yaml"), spec);
  const LinearModel m = linearize_discrete(op, {"u"}, {"filter.y"});
  REQUIRE(m.h_s == Approx(1.0 / 25.0));
  // Analytic: x1'' + D x1' + E x1 = K u, y = x1 (companion form), by its ZOH equivalent.
  const double K = 2.0, D = 0.8, E = 4.0;
  LinearModel c;
  c.A = Eigen::MatrixXd(2, 2);
  c.A << 0, 1, -E, -D;
  c.B = Eigen::MatrixXd(2, 1);
  c.B << 0, K;
  c.C = Eigen::MatrixXd(1, 2);
  c.C << 1, 0;
  c.D = Eigen::MatrixXd::Zero(1, 1);
  const LinearModel z = c2d_zoh(c, m.h_s);
  double worst = 0;
  for (double w : {0.01, 0.3, 1.0, 2.0, 5.0, 20.0, 60.0}) {
    const cd g = frequency_response(m, 0, 0, w), ref = frequency_response(z, 0, 0, w);
    INFO("w = " << w << " rad/s: model " << g << ", ZOH " << ref);
    CHECK(std::abs(g - ref) <= 1e-6 * std::abs(ref));
    worst = std::max(worst, std::abs(g - ref) / std::abs(ref));
  }
  // DC gain K/E.
  CHECK(std::abs(frequency_response(m, 0, 0, 1e-6) - cd(K / E, 0)) <= 1e-6);
  // The filter's poles: z = exp(s h) at s = -D/2 +- j sqrt(E - D^2/4); the rest deadbeat.
  const cd s_ref(-D / 2, std::sqrt(E - D * D / 4));
  bool found = false;
  for (const auto& md : modes(m))
    if (!md.deadbeat && std::abs(md.s - s_ref) <= 1e-6 * std::abs(s_ref)) found = true;
  CHECK(found);
  WARN("largest relative |G - G_zoh| at 7 frequencies: " << worst);
  // The hysteresis is named as held, with why.
  bool relay = false;
  for (const auto& h : m.held)
    if (h.find("relay (hysteresis): piecewise constant") == 0) relay = true;
  CHECK(relay);
  for (const auto& s : m.states) CHECK(s.find("relay") == std::string::npos);
}
