// filters.yaml: the six convolution filters against appendix D / PQ1 / CONVOL written out
// (W from 000233-000240, NTERM 2, u and udot stored at the major pass, 005764-006006).
#include "test_autopilot_harness.hpp"

using namespace arfds::autopilot_test;

namespace {
struct PQ {
  double P, q1, q2;
};
PQ pq1_listing(double W, double h) {  // subroutine PQ1 000006-000031
  const double z = 1. / W;
  const double p = std::exp(-W * h);
  const double q1 = (1. - p) * z;
  return {p, q1, (h - q1) * z};
}
}  // namespace

TEST_CASE("filters: washouts u - W x and the a_y lag over two steps", "[autopilot][filters]") {
  Figure f("filters.yaml");
  const double h = 0.04;
  const double beta = 1.5, batadt = -0.3, q = 0.8, qdot = 2.0, rpri = 0.4, ay = -1.2;
  f.set({{"beta_deg", beta}, {"beta_dot_deg_s", batadt}, {"q_deg_s", q},
         {"q_dot_deg_s2", qdot}, {"r_prime_deg_s", rpri}, {"ay_ft_s2", ay}});
  f.evaluate();
  // Reset state 0 (000632): the washouts pass the input, the lag gives 0.
  CHECK(f.get("beta_washout_roll_deg") == Approx(beta));
  CHECK(f.get("q_washout_deg_s") == Approx(q));
  CHECK(f.get("r_prime_washout_deg_s") == Approx(rpri));
  CHECK(f.get("ay_lag_ft_s") == Approx(0.0).margin(1e-15));
  f.step();
  const double beta1 = 1.7;  // new input: the output uses the current-pass input
  f.set("beta_deg", beta1);
  f.evaluate();
  // CONVOL with NTERM 2: x1 = P x0 + q1 u0 + q2 ud0, from the values stored at the major pass.
  const PQ s05 = pq1_listing(.05, h);
  const double xb = s05.q1 * beta + s05.q2 * batadt;
  const double xq = s05.q1 * q + s05.q2 * qdot;
  CHECK(f.get("beta_washout_roll_deg") == Approx(beta1 - .05 * xb));   // ER1 004112
  CHECK(f.get("beta_washout_yaw_deg") == Approx(beta1 - .05 * xb));    // BLL 004342
  CHECK(f.get("beta_washout_aileron_deg") == Approx(beta1 - .05 * xb));  // EDELA1 005127
  CHECK(f.get("q_washout_deg_s") == Approx(q - .05 * xq));              // EP1 004222
  // Filters 3 and 6 estimate udot from past values: with a steady input the second step has
  // udot = 0, so x2 = P x1 + q1 u whatever the first step's estimate was.
  const double x3_1 = rpri - f.get("r_prime_washout_deg_s");  // W = 1: y = u - x
  const double x6_1 = f.get("ay_lag_ft_s");
  f.step();
  f.evaluate();
  const PQ s1 = pq1_listing(1., h), s2 = pq1_listing(2., h);
  CHECK(f.get("r_prime_washout_deg_s") == Approx(rpri - (s1.P * x3_1 + s1.q1 * rpri)));
  CHECK(f.get("ay_lag_ft_s") == Approx(s2.P * x6_1 + s2.q1 * ay));
  CHECK(x6_1 != 0.0);
}
