// Loop margins against closed forms: the plant 1/(s+1)^2 under a PI controller
// kp + ki/s (kp = 0.5, ki = 1.5), broken at the controller output u.
//  - continuous: L(s) = kp (s+3) / (s (s+1)^2); the phase crosses -180 deg at w = sqrt(3)
//    where |L| = kp/2, so GM = 2/kp (12.04 dB); PM = 90 + atan(wc/3) - 2 atan(wc) deg at the
//    root wc of w^2 (w^2+1)^2 = kp^2 (w^2+9).
//  - sampled at 25 Hz: the controller u(k) = kp e(k) + ki T sum e (z/(z-1)), the plant
//    through a zero-order hold: P(z) = 1 - (z-1)/(z-a) - T a (z-1)/(z-a)^2, a = exp(-T);
//    margins of L(z) = C(z) P(z) found here by a dense scan of the closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <string>

#include "linear/analysis.hpp"

using namespace arfds;
using namespace arfds::linear;

namespace {

constexpr double kp = 0.5, ki = 1.5, kPi = 3.14159265358979323846;

const char* kContinuous = R"(
diagram: pi_loop
blocks:
  - {name: e, type: gain, inputs: {u: x2}, params: {k: -1}}
  - {name: xi, type: integrator, inputs: {u: e}}
  - {name: u, type: sum, inputs: [e, xi], params: {gains: [0.5, 1.5]}}
  - {name: d1, type: sum, inputs: [u, x1], params: {signs: "+-"}}
  - {name: x1, type: integrator, inputs: {u: d1}}
  - {name: d2, type: sum, inputs: [x1, x2], params: {signs: "+-"}}
  - {name: x2, type: integrator, inputs: {u: d2}, params: {initial: 0.1}}
)";

// The controller sampled every 0.04 s, the plant integrated at 100 steps/s (RK4).
const char* kSampled = R"(
diagram: pi_loop_sampled
parameters:
  IDELT: {value: 100, unit: 1/s, doc: steps per second}
  ISKEM: {value: 2, unit: "-", doc: RK4}
run_options: {steps_per_second: IDELT, scheme: ISKEM}
blocks:
  - {name: e, type: gain, inputs: {u: x2}, params: {k: -1}, rate: {sampled: 0.04}}
  - {name: s, type: sum, inputs: [acc, e], params: {gains: [1, 0.04]}, rate: {sampled: 0.04}}
  - {name: acc, type: unit_delay, inputs: {u: s}, rate: {sampled: 0.04}}
  - {name: u, type: sum, inputs: [e, s], params: {gains: [0.5, 1.5]}, rate: {sampled: 0.04}}
  - {name: d1, type: sum, inputs: [u, x1], params: {signs: "+-"}}
  - {name: x1, type: integrator, inputs: {u: d1}}
  - {name: d2, type: sum, inputs: [x1, x2], params: {signs: "+-"}}
  - {name: x2, type: integrator, inputs: {u: d2}, params: {initial: 0.1}}
)";

using cdx = std::complex<double>;

cdx L_sampled(double w, double T) {
  const cdx z = std::exp(cdx(0, w * T));
  const double a = std::exp(-T);
  const cdx P = 1.0 - (z - 1.0) / (z - a) - T * a * (z - 1.0) / ((z - a) * (z - a));
  const cdx C = kp + ki * T * z / (z - 1.0);
  return C * P;
}

template <class F>
double bisect(F f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200; ++i) {
    const double c = 0.5 * (a + b), fc = f(c);
    if ((fa < 0) == (fc < 0)) {
      a = c;
      fa = fc;
    } else {
      b = c;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

TEST_CASE("continuous PI loop: margins in closed form", "[linear][margins]") {
  OperatingPoint op(Diagram::load_string(kContinuous), {});
  const LinearModel m = linearize_continuous(op, {"u"}, {"u"});
  REQUIRE(m.A.rows() == 3);
  const Margins r = loop_margins(m, 0, 0, 1e-3, 1e3, 600);
  // Gain margin 2/kp at sqrt(3) rad/s.
  REQUIRE(r.phase_crossovers.size() == 1);
  CHECK(r.gm_w_rad_s == Approx(std::sqrt(3.0)).epsilon(1e-6));
  CHECK(r.gain_margin_db == Approx(20 * std::log10(2 / kp)).epsilon(1e-6));
  const double wc = bisect([](double w) { return w * w * (w * w + 1) * (w * w + 1) - kp * kp * (w * w + 9); }, 1e-6, 10);
  const double pm = 90 + (std::atan(wc / 3) - 2 * std::atan(wc)) * 180 / kPi;
  REQUIRE(r.gain_crossovers.size() == 1);
  CHECK(r.pm_w_rad_s == Approx(wc).epsilon(1e-6));
  CHECK(r.phase_margin_deg == Approx(pm).epsilon(1e-6));
  CHECK(r.closed_loop_stable);
  CHECK(m.warnings.empty());
}

TEST_CASE("PI loop sampled at 25 Hz: the zero-order-hold equivalent's margins", "[linear][margins]") {
  const double T = 0.04;
  OperatingPoint op(Diagram::load_string(kSampled), {});
  LinearizeOptions o;
  o.steps_per_sample = 4;
  const LinearModel m = linearize_discrete(op, {"u"}, {"u"}, o);
  CHECK(m.h_s == Approx(T));
  // The model's loop against the closed form, at a few frequencies.
  for (double w : {0.05, 0.5, 1.0, 3.0, 10.0, 50.0}) {
    const cdx a = -frequency_response(m, 0, 0, w), b = L_sampled(w, T);
    CHECK(std::abs(a - b) < 1e-6 * std::abs(b));
  }
  // Margins of the closed form by a dense scan and bisection.
  const double wn = kPi / T;
  double w_pc = 0, w_gc = 0;
  const int N = 200000;
  for (int k = 1; k < N; ++k) {
    const double w0 = 1e-3 * std::pow(wn / 1e-3, (k - 1.0) / N), w1 = 1e-3 * std::pow(wn / 1e-3, double(k) / N);
    if (!w_pc && (L_sampled(w0, T).imag() < 0) != (L_sampled(w1, T).imag() < 0) && L_sampled(w1, T).real() < 0)
      w_pc = bisect([&](double w) { return L_sampled(w, T).imag(); }, w0, w1);
    if (!w_gc && (std::abs(L_sampled(w0, T)) < 1) != (std::abs(L_sampled(w1, T)) < 1))
      w_gc = bisect([&](double w) { return std::abs(L_sampled(w, T)) - 1; }, w0, w1);
  }
  REQUIRE(w_pc > 0);
  REQUIRE(w_gc > 0);
  const double gm = -20 * std::log10(std::abs(L_sampled(w_pc, T)));
  const double pm = 180 + std::arg(L_sampled(w_gc, T)) * 180 / kPi;
  const Margins r = loop_margins(m, 0, 0, 1e-3, 1e3, 600);
  CHECK(r.gm_w_rad_s == Approx(w_pc).epsilon(1e-5));
  CHECK(r.gain_margin_db == Approx(gm).epsilon(1e-5));
  CHECK(r.pm_w_rad_s == Approx(w_gc).epsilon(1e-5));
  CHECK(r.phase_margin_deg == Approx(pm).epsilon(1e-5));
  // Sampling costs margin: less than the continuous loop's.
  CHECK(r.gain_margin_db < 20 * std::log10(2 / kp));
  CHECK(r.closed_loop_stable);
  // The zero-order-hold equivalent of the continuous plant gives the same plant poles.
  OperatingPoint opc(Diagram::load_string(kContinuous), {});
  const LinearModel mc = c2d_zoh(linearize_continuous(opc, {"u"}, {"u"}), T);
  const auto modes_c = modes(mc);
  int at_a = 0;
  for (const auto& md : modes_c) at_a += std::abs(md.eigenvalue - std::exp(-T)) < 1e-4;
  CHECK(at_a >= 1);
}

TEST_CASE("loop break at a signal that does not exist or is not real", "[linear][errors]") {
  OperatingPoint op(Diagram::load_string(kContinuous), {});
  CHECK_THROWS_WITH(linearize_continuous(op, {"no_such"}, {"u"}), Catch::Contains("'no_such' does not exist"));
  const char* kBool = R"(
diagram: b
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: big, type: compare, inputs: {a: c, b: c}, params: {op: gt}}
  - {name: x, type: integrator, inputs: {u: c}}
)";
  OperatingPoint ob(Diagram::load_string(kBool), {});
  CHECK_THROWS_WITH(linearize_continuous(ob, {"big"}, {"x"}), Catch::Contains("is not real"));
  OperatingPointSpec late;
  late.at_s = 10.0;
  late.stop = {"x2<0.05"};
  CHECK_THROWS_WITH(OperatingPoint(Diagram::load_string(kContinuous), late), Catch::Contains("past the end of the trajectory"));
  CHECK_THROWS_WITH(loop_margins(linearize_continuous(op, {"u"}, {"u"}), 1, 0), Catch::Contains("no such input"));
}
