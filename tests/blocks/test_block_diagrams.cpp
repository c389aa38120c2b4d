// The block wrappers loaded from small YAML diagrams and run by the engine's
// Simulation, against closed-form responses and hand calculations.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;
using Catch::Detail::Approx;

namespace {
std::shared_ptr<const Diagram> load(const std::string& body, const std::string& inputs = "") {
  return Diagram::load_string("diagram: t\n" + (inputs.empty() ? "" : "inputs: [" + inputs + "]\n") +
                              "blocks:\n" + body);
}
std::uint32_t sig(const Simulation& s, const std::string& n) {
  auto id = s.diagram().find_signal(n);
  REQUIRE(id);
  return *id;
}
}  // namespace

TEST_CASE("algebraic blocks", "[diagram]") {
  auto d = load(R"Y(
  - {name: a, type: constant, params: {value: 3.0}}
  - {name: b, type: constant, params: {value: -4.0}}
  - {name: s, type: sum, inputs: [a, b, a], params: {signs: "+-+"}}
  - {name: g, type: gain, inputs: {u: s}, params: {k: 0.5}}
  - {name: p, type: product, inputs: [a, b]}
  - {name: q, type: divide, inputs: {a: a, b: zero}}
  - {name: zero, type: constant, params: {value: 0.0}}
  - {name: ab, type: abs, inputs: {u: b}}
  - {name: sg, type: sign, inputs: {u: zero}}
  - {name: mn, type: min, inputs: [a, b, zero]}
  - {name: mx, type: max, inputs: [a, b, zero]}
  - {name: at, type: trig, inputs: {a: a, b: b}, params: {fn: atan2}}
  - {name: sn, type: trig, inputs: {u: a}, params: {fn: sin}}
  - {name: lt, type: compare, inputs: {a: b, b: a}, params: {op: lt}}
  - {name: eq, type: compare, inputs: {a: b, b: a}, params: {op: eq}}
  - {name: lo, type: logic, inputs: [lt, eq], params: {op: or}}
  - {name: la, type: logic, inputs: [lt, eq], params: {op: and}}
  - {name: ln, type: logic, inputs: [eq], params: {op: not}}
  - {name: sw, type: switch, inputs: {cond: la, a: a, b: b}}
  - {name: ex, type: expression, inputs: {x: a, yv: b}, params: {expr: "2*x + yv^2 + sin(0)"}}
  - {name: lim, type: limiter, inputs: {u: a}, params: {min: -1, max: 2}}
  - {name: vl, type: variable_limiter, inputs: {u: b, limit: a}}
  - {name: db, type: deadband, inputs: {u: b}, params: {width: 1.5}}
)Y");
  Simulation s(d);
  s.evaluate();
  CHECK(s.signal("s.y") == 3 + 4 + 3);
  CHECK(s.signal("g.y") == 5);
  CHECK(s.signal("p.y") == -12);
  CHECK(s.signal("q.y") == 3 / 1e-12);  // sign(0) = + with |b| floored at eps
  CHECK(s.signal("ab.y") == 4);
  CHECK(s.signal("sg.y") == 1);
  CHECK(s.signal("mn.y") == -4);
  CHECK(s.signal("mx.y") == 3);
  CHECK(s.signal("at.y") == Approx(std::atan2(3.0, -4.0)));
  CHECK(s.signal("sn.y") == Approx(std::sin(3.0)));
  CHECK(s.signal("lt.y") == 1);
  CHECK(s.signal("eq.y") == 0);
  CHECK(s.signal("lo.y") == 1);
  CHECK(s.signal("la.y") == 0);
  CHECK(s.signal("ln.y") == 1);
  CHECK(s.signal("sw.y") == -4);
  CHECK(s.signal("ex.y") == Approx(6 + 16));
  CHECK(s.signal("lim.y") == 2);
  CHECK(s.signal("vl.y") == -3);
  CHECK(s.signal("db.y") == -2.5);
}

TEST_CASE("load errors name the block and what is wrong", "[diagram]") {
  CHECK_THROWS_WITH(load("  - {name: s, type: sum, inputs: [x, y], params: {signs: \"+\"}}\n"),
                    Catch::Contains("signs"));
  CHECK_THROWS_WITH(load("  - {name: c, type: convolution_first_order, inputs: {u: x}, params: {W: 1, form: \"K/(s+v)\"}}\n"),
                    Catch::Contains("first-order form"));
  CHECK_THROWS_WITH(load("  - {name: c, type: convolution_first_order, inputs: {u: x}, params: {W: 1, nterm: 2, reconstruction: b}}\n"),
                    Catch::Contains("nterm 1"));
  CHECK_THROWS_WITH(load("  - {name: tf, type: transfer_function, inputs: {u: x}, params: {num: [1], den: [1, 3, 3, 1]}}\n", "x"),
                    Catch::Contains("repeated root"));
  CHECK_THROWS_WITH(load("  - {name: e, type: expression, inputs: {a: x}, params: {expr: \"a + b\"}}\n"),
                    Catch::Contains("block 'e'"));
  CHECK_THROWS_AS(load("  - {name: q, type: quantizer_hysteresis, inputs: {u: x}, params: {thresholds: [0.1, 0.2], levels: [2, 4]}}\n"),
                  LoadError);
  CHECK_THROWS_WITH(load("  - {name: l, type: lookup, inputs: [x], params: {file: /nonexistent.csv}}\n"),
                    Catch::Contains("cannot open"));
}

TEST_CASE("convolution_first_order in a run: step and ramp responses", "[diagram][convolution]") {
  // u = 1 (constant), K/(s+W): y(t_k) = K (1 - e^{-W t_k})/W exactly.
  // Ramp u = t (integrator of 1, exact under RK2) with udot connected, nterm 2:
  //   Ks/(s+W) of a ramp: K (1 - e^{-W t})/W.
  auto d = load(R"Y(
  - {name: one, type: constant, params: {value: 1.0}}
  - {name: t, type: integrator, inputs: {u: one}}
  - {name: c, type: convolution_first_order, inputs: {u: one}, params: {W: 4.0, K: 2.0, derivative_output: 1}}
  - {name: r, type: convolution_first_order, inputs: {u: t.y, udot: one}, params: {W: 4.0, K: 2.0, form: "Ks/(s+W)", nterm: 2}}
  - {name: re, type: convolution_first_order, inputs: {u: t.y}, params: {W: 4.0, form: "1/(s+W)", nterm: 2}}
)Y");
  Simulation s(d);
  s.options().steps_per_second = 50;
  for (int k = 0; k <= 100; ++k) {
    s.evaluate();
    const double t = s.time();
    CHECK(s.signal("c.y") == Approx(2 * (1 - std::exp(-4 * t)) / 4).epsilon(1e-12).margin(1e-15));
    CHECK(s.signal("c.xdot") == Approx(1 - 4 * s.signal("c.x")));
    CHECK(s.signal("r.y") == Approx(2 * (1 - std::exp(-4 * t)) / 4).epsilon(1e-11).margin(1e-14));
    // Estimated udot: 0 on the first step, exact backward difference after, so the
    // error is the first step's missing slope term q2*1 decaying as e^{-W t}.
    if (k >= 1) {
      const double exact = t / 4 - (1 - std::exp(-4 * t)) / 16;
      const double q2 = (0.02 - (1 - std::exp(-0.08)) / 4) / 4;
      CHECK(s.signal("re.y") == Approx(exact - q2 * std::exp(-4 * (t - 0.02))).epsilon(1e-10));
    }
    s.step();
  }
}

TEST_CASE("convolution reconstructions b and c use u(t_k+h) in a run", "[diagram][convolution]") {
  // Driven by a free input set before each major pass; compared with the difference
  // equations of appendix D cases (b) and (c) written out here.
  auto d = load(R"Y(
  - {name: b, type: convolution_first_order, inputs: {u: cmd}, params: {W: 5.0, K: 5.0, reconstruction: b}}
  - {name: c, type: convolution_first_order, inputs: {u: cmd}, params: {W: 5.0, K: 5.0, reconstruction: c}}
  - {name: a, type: convolution_first_order, inputs: {u: cmd}, params: {W: 5.0, K: 5.0, reconstruction: a}}
)Y", "cmd");
  Simulation s(d);
  s.options().steps_per_second = 10;
  const auto cmd = sig(s, "cmd");
  const double p = std::exp(-0.5);
  double xa = 0, xb = 0, xc = 0, uprev = 0;
  for (int k = 0; k < 30; ++k) {
    const double u = std::sin(0.7 * k) + (k % 3);
    s.set_input(cmd, u);
    if (k > 0) {
      xa = p * xa + (1 - p) * uprev;
      xb = p * xb + (1 - p) * u;
      xc = p * xc + (1 - p) * 0.5 * (uprev + u);
    }
    s.evaluate();
    CHECK(s.signal("a.y") == Approx(xa).margin(1e-14));
    CHECK(s.signal("b.y") == Approx(xb).margin(1e-14));
    CHECK(s.signal("c.y") == Approx(xc).margin(1e-14));
    uprev = u;
    s.step();
  }
}

TEST_CASE("convolution_second_order and transfer_function in a run", "[diagram][convolution]") {
  // Step into K/(s^2 + D s + E), D = 2, E = 26 (roots -1 +- 5i):
  //   x1 = (1 - e^{-t}(cos 5t + sin(5t)/5))/26.
  // transfer_function 6/((s+1)(s+2)(s+3)) step: 1 - 3e^{-t} + 3e^{-2t} - e^{-3t}.
  auto d = load(R"Y(
  - {name: one, type: constant, params: {value: 1.0}}
  - {name: c2, type: convolution_second_order, inputs: {u: one}, params: {D: 2.0, E: 26.0, K: 3.0, derivative_output: 1}}
  - {name: tf, type: transfer_function, inputs: {u: one}, params: {num: [6], den: [1, 6, 11, 6]}}
)Y");
  Simulation s(d);
  s.options().steps_per_second = 40;
  for (int k = 0; k <= 120; ++k) {
    s.evaluate();
    const double t = s.time();
    const double x1 = (1 - std::exp(-t) * (std::cos(5 * t) + std::sin(5 * t) / 5)) / 26;
    CHECK(s.signal("c2.y") == Approx(3 * x1).epsilon(1e-11).margin(1e-14));
    CHECK(s.signal("c2.x3") == Approx(1 - 2 * s.signal("c2.x2") - 26 * s.signal("c2.x1")));
    const double tf = 1 - 3 * std::exp(-t) + 3 * std::exp(-2 * t) - std::exp(-3 * t);
    CHECK(s.signal("tf.y") == Approx(tf).epsilon(1e-10).margin(1e-13));
    s.step();
  }
}

TEST_CASE("modlag in a run: exact lag, rate limit from an input, position limit", "[diagram][modlag]") {
  auto d = load(R"Y(
  - {name: cmd, type: constant, params: {value: 1.0}}
  - {name: big, type: constant, params: {value: 30.0}}
  - {name: rmax, type: constant, params: {value: 5.0}}
  - {name: lag, type: modlag, inputs: {u: cmd}, params: {gain: 10.0}}
  - {name: slew, type: modlag, inputs: {u: big, rate_max: rmax}, params: {gain: 10.0, rate_min: -5.0, min: -35, max: 20}}
)Y");
  Simulation s(d);
  s.options().steps_per_second = 200;
  for (int k = 0; k <= 1200; ++k) {
    s.evaluate();
    const double t = s.time();
    CHECK(s.signal("lag.y") == Approx(1 - std::exp(-10 * t)).epsilon(1e-12).margin(1e-15));
    // Slews at 5 deg/s while 10 (30 - y) > 5, i.e. for the whole range up to the 20 limit.
    CHECK(s.signal("slew.y") == Approx(std::min(5 * t, 20.0)).epsilon(1e-9).margin(1e-12));
    if (k >= 1 && t < 3.99) CHECK(s.signal("slew.rate") == Approx(5.0).epsilon(1e-9));
    s.step();
  }
  CHECK(s.signal("slew.y") == 20.0);
  CHECK(s.signal("slew.rate") == 0.0);
}

TEST_CASE("stateful nonlinear blocks in a run", "[diagram]") {
  auto d = load(R"Y(
  - {name: q, type: quantizer_hysteresis, inputs: {u: e, enable: en}, params: {thresholds: [0.05, 0.2, 1.0], levels: [2, 4]}, rate: step}
  - {name: h, type: hysteresis, inputs: {u: e}, params: {type: 1, on: 0.2, off: 0.05, level: 7}}
  - {name: dl, type: unit_delay, inputs: {u: e}, params: {initial: -9}}
  - {name: de, type: derivative_estimate, inputs: {u: e}}
  - {name: rl, type: rate_limiter, inputs: {u: e}, params: {rate: 1.0}}
  - {name: sh, type: sample_hold, inputs: {u: e, trigger: en}}
  - {name: en_c, type: compare, inputs: {a: e, b: zero}, params: {op: ge}}
  - {name: zero, type: constant, params: {value: -100.0}}
  - {name: en, type: logic, inputs: [en_c], params: {op: and}}
)Y", "e");
  Simulation s(d);
  s.options().steps_per_second = 10;
  const auto e = sig(s, "e");
  const double seq[] = {0.0, 0.3, 0.1, 0.04, 0.1, 1.5, 0.5};
  const double q_expect[] = {0, 2, 2, 0, 0, 4, 2};
  const double h_expect[] = {0, 7, 7, 0, 0, 7, 7};
  double prev = 0;
  for (int k = 0; k < 7; ++k) {
    s.set_input(e, seq[k]);
    s.evaluate();
    INFO("k = " << k);
    CHECK(s.signal("q.y") == q_expect[k]);
    CHECK(s.signal("h.y") == h_expect[k]);
    CHECK(s.signal("dl.y") == (k == 0 ? -9 : prev));
    CHECK(s.signal("de.y") == Approx(k == 0 ? 0.0 : (seq[k] - prev) * 10));
    CHECK(s.signal("sh.y") == seq[k]);
    prev = seq[k];
    s.step();
  }
  // Rate limiter: 1 unit/s at 0.1 s per step -> 0.1 per step from the first value (0).
  // Sequence 0, 0.3 -> 0.1, 0.1 -> 0.1, 0.04 -> 0.04, 0.1 -> 0.1, 1.5 -> 0.2, 0.5 -> 0.3.
  CHECK(s.signal("rl.y") == Approx(0.3));
}

TEST_CASE("quantizer enable false releases the latch", "[diagram][rcs]") {
  auto d = load(R"Y(
  - {name: q, type: quantizer_hysteresis, inputs: {u: e, enable: en}, params: {thresholds: [0.05, 0.2, 1.0], levels: [2, 4]}}
  - {name: half, type: constant, params: {value: 0.5}}
  - {name: en, type: compare, inputs: {a: en_in, b: half}, params: {op: gt}}
)Y", "e, en_in");
  Simulation s(d);
  const auto e = sig(s, "e"), en = sig(s, "en_in");
  s.set_input(en, 1);
  s.set_input(e, -0.5);
  s.evaluate();
  CHECK(s.signal("q.y") == -2);
  CHECK(s.signal("q.latch") == -1);
  s.step();
  s.set_input(en, 0);  // q-bar above the RCS limit: 601 resets LATROL
  s.evaluate();
  CHECK(s.signal("q.y") == 0);
  s.step();
  s.set_input(en, 1);
  s.set_input(e, -0.1);  // band: would hold if still latched
  s.evaluate();
  CHECK(s.signal("q.y") == 0);
}

TEST_CASE("lookup and schedule blocks", "[diagram][table]") {
  const std::string cl = std::string(ARFDS_SHARED_DIR) + "/reference/orbiter-aero/CL.csv";
  auto d = load(R"Y(
  - {name: m, type: constant, params: {value: 1.1}}
  - {name: a, type: constant, params: {value: -7.5}}
  - {name: far, type: constant, params: {value: 99.0}}
  - {name: cl, type: lookup, inputs: [m, a], params: {file: )Y" + cl + R"Y(}}
  - {name: clx, type: lookup, inputs: [m, far], params: {file: )Y" + cl + R"Y(}}
  - {name: t2, type: lookup, inputs: [m, a], params: {breakpoints: [[1, 2], [-10, 0]], values: [0, 10, 100, 110]}}
  - {name: gk, type: schedule, inputs: {u: a}, params: {points: [[-10, 1], [0, 3], [5, 3]]}}
)Y");
  Simulation s(d);
  s.evaluate();
  CHECK(s.signal("cl.y") == Approx((-0.64225 + -0.35685) / 2));  // first rows of CL.csv
  CHECK(s.signal("cl.out_of_range") == 0);
  CHECK(s.signal("clx.out_of_range") == 1);
  // t2: x frac 0.1, y frac 0.25: (0 + 2.5) + 0.1 * ((100 + 2.5) - 2.5) = 12.5
  CHECK(s.signal("t2.y") == Approx(12.5));
  CHECK(s.signal("gk.y") == Approx(1.5));
  s.step();
  s.evaluate();
  CHECK(s.signal("clx.out_of_range") == 2);
}

TEST_CASE("up_down_counter counts jets that came on", "[diagram][rcs]") {
  auto d = load(R"Y(
  - {name: c, type: up_down_counter, inputs: {yaw_neg: yn, yaw_pos: yp, roll_neg: rn, roll_pos: rp}}
)Y", "yn, yp, rn, rp");
  Simulation s(d);
  const auto yn = sig(s, "yn"), yp = sig(s, "yp"), rn = sig(s, "rn"), rp = sig(s, "rp");
  auto step = [&](double a, double b, double c, double e) {
    s.set_input(yn, a);
    s.set_input(yp, b);
    s.set_input(rn, c);
    s.set_input(rp, e);
    s.evaluate();
    const double out = s.signal("c.count");
    s.step();
    return out;
  };
  CHECK(step(0, 0, 0, 0) == 0);
  CHECK(step(3, 0, 0, 0) == 3);    // 830: int(3 + .1)
  CHECK(s.signal("c.y") == Approx(0.3));
  CHECK(step(3, 0, 0, 0) == 0);    // no change: nothing came on
  CHECK(step(0, 2, 0, 0) == -2);   // 832: int(0 - 2 - .1)
  CHECK(step(0, 2, 0, 4) == 4);    // 836
  CHECK(step(1, 0, 2, 0) == -1);   // 830 then 834: int(int(1 + .1) + 0 - 2 - .1) = int(-1.1)
  // The listing's mixed-mode quirk: 3 from yaw, then 834 int(3 - 2 - .1) = int(0.9) = 0.
  CHECK(step(4, 0, 4, 0) == 0);
  CHECK(s.signal("c.y") == Approx(0.3 - 0.2 + 0.4 - 0.1 + 0.0));
}

TEST_CASE("weighted sum, scaled product and trig in degrees", "[diagram]") {
  auto d = load(R"Y(
  - {name: a, type: constant, params: {value: 3.0}}
  - {name: b, type: constant, params: {value: -4.0}}
  - {name: ang, type: constant, params: {value: 30.0}}
  - {name: ws, type: sum, inputs: [a, b], params: {signs: "+-", gains: [0.25, 6.0], bias: 21.25}}
  - {name: kp, type: product, inputs: [a, b], params: {k: 19047.0}}
  - {name: sd, type: trig, inputs: {u: ang}, params: {fn: sin, angle_unit: deg}}
  - {name: cd, type: trig, inputs: {u: ang}, params: {fn: cos, angle_unit: deg}}
  - {name: td, type: trig, inputs: {u: ang}, params: {fn: tan, angle_unit: deg}}
  - {name: half, type: constant, params: {value: 0.5}}
  - {name: asd, type: trig, inputs: {u: half}, params: {fn: asin, angle_unit: deg}}
  - {name: a2d, type: trig, inputs: {a: a, b: a}, params: {fn: atan2, angle_unit: deg}}
)Y");
  Simulation s(d);
  s.start();
  s.evaluate();
  CHECK(s.signal(sig(s, "ws")) == Approx(21.25 + 0.25 * 3.0 + 6.0 * 4.0));
  CHECK(s.signal(sig(s, "kp")) == Approx(-12.0 * 19047.0));
  CHECK(s.signal(sig(s, "sd")) == Approx(0.5));             // sin 30 deg
  CHECK(s.signal(sig(s, "cd")) == Approx(std::sqrt(3.0) / 2));
  CHECK(s.signal(sig(s, "td")) == Approx(1.0 / std::sqrt(3.0)));
  CHECK(s.signal(sig(s, "asd")) == Approx(30.0));           // inverse gives degrees
  CHECK(s.signal(sig(s, "a2d")) == Approx(45.0));
  // A junction of 0.5 gains is exact: 0.5*(l + r) bit for bit (scaling by 2^-1 commutes
  // with rounding), as the elevator/aileron mixing DELE, DELA (003762) needs.
  auto e = load(R"Y(
  - {name: l, type: constant, params: {value: 0.1}}
  - {name: r, type: constant, params: {value: 0.7}}
  - {name: m, type: sum, inputs: [l, r], params: {gains: [0.5, 0.5]}}
)Y");
  Simulation t(e);
  t.start();
  t.evaluate();
  CHECK(t.signal(sig(t, "m")) == 0.5 * (0.7 + 0.1));

  CHECK_THROWS_WITH(load("  - {name: s, type: sum, inputs: [x, y], params: {gains: [1]}}\n", "x, y"),
                    Catch::Contains("gains"));
  CHECK_THROWS_WITH(load("  - {name: t, type: trig, inputs: {u: x}, params: {fn: sin, angle_unit: grad}}\n", "x"),
                    Catch::Contains("angle_unit"));
}

TEST_CASE("sample_period gives the block's own interval: h, or T when sampled", "[diagram]") {
  auto d = load(R"Y(
  - {name: every_pass, type: sample_period}
  - {name: every_step, type: sample_period, rate: step}
  - {name: sampled, type: sample_period, rate: {sampled: 0.2}}
  - {name: rate_limit, type: gain, inputs: {u: every_pass}, params: {k: 20.0}}
)Y");
  for (double steps_per_s : {25.0, 40.0}) {
    Simulation s(d);
    s.options().steps_per_second = steps_per_s;
    s.evaluate();
    INFO("steps/s " << steps_per_s);
    CHECK(s.signal(sig(s, "every_pass.y")) == 1.0 / steps_per_s);
    CHECK(s.signal(sig(s, "every_step.y")) == 1.0 / steps_per_s);
    CHECK(s.signal(sig(s, "sampled.y")) == Approx(0.2).epsilon(1e-12));
    CHECK(s.signal(sig(s, "rate_limit.y")) == Approx(20.0 / steps_per_s));
    CHECK(d->signals()[sig(s, "every_pass.y")].unit == "s");
    for (int k = 0; k < 12; ++k) s.step();  // constant through steps and sample hits
    s.evaluate();
    CHECK(s.signal(sig(s, "every_pass.y")) == 1.0 / steps_per_s);
    CHECK(s.signal(sig(s, "sampled.y")) == Approx(0.2).epsilon(1e-12));
  }
}

TEST_CASE("sum and product of 1 to 6 inputs: the documented formula, term by term", "[diagram]") {
  // 1-4 inputs use the unrolled implementations, 5 and 6 the general one: each must give
  // bias + c1*u1 + c2*u2 + ... and k*u1*u2*... evaluated left to right, bit for bit.
  const double u[6] = {0.1, -0.7, 1.0 / 3.0, 2.5e-3, -41.75, 0.3};
  const double g[6] = {0.25, 6.0, 1.1, -3.0, 0.01, 7.0};
  const char* signs = "+-+--+";
  auto exact = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  for (int n = 1; n <= 6; ++n) {
    std::string body, list, gains, sg;
    for (int i = 0; i < n; ++i) {
      body += "  - {name: c" + std::to_string(i) + ", type: constant, params: {value: " +
              exact(u[i]) + "}}\n";
      list += (i ? ", c" : "c") + std::to_string(i);
      gains += (i ? ", " : "") + exact(g[i]);
      sg += signs[i];
    }
    body += "  - {name: s, type: sum, inputs: [" + list + "], params: {signs: \"" + sg +
            "\", gains: [" + gains + "], bias: 0.125}}\n";
    body += "  - {name: p, type: product, inputs: [" + list + "], params: {k: 19047.0}}\n";
    Simulation s(load(body));
    s.evaluate();
    double sum = 0.125, prod = 19047.0;
    for (int i = 0; i < n; ++i) {
      sum += (signs[i] == '+' ? g[i] : -g[i]) * s.signal(sig(s, "c" + std::to_string(i)));
      prod *= s.signal(sig(s, "c" + std::to_string(i)));
    }
    INFO(n << " inputs");
    CHECK(s.signal(sig(s, "c0")) == u[0]);  // the constants arrive exactly
    CHECK(s.signal(sig(s, "s")) == sum);
    CHECK(s.signal(sig(s, "p")) == prod);
  }
}

TEST_CASE("logic of 1 to 5 inputs against counting, compare against IEEE order", "[diagram]") {
  // and = all true, or = any true, xor = an odd number true; every pattern of 1..5 inputs
  // (1-3 are unrolled, 4 and 5 take the general loop).
  for (int n = 1; n <= 5; ++n) {
    for (int bits = 0; bits < (1 << n); ++bits) {
      std::string body, list;
      int ones = 0;
      for (int i = 0; i < n; ++i) {
        const int v = (bits >> i) & 1;
        ones += v;
        body += "  - {name: c" + std::to_string(i) + ", type: constant, params: {value: " +
                std::to_string(v) + "}}\n  - {name: b" + std::to_string(i) +
                ", type: compare, inputs: {a: c" + std::to_string(i) + ", b: half}, params: {op: gt}}\n";
        list += (i ? ", b" : "b") + std::to_string(i);
      }
      body += "  - {name: half, type: constant, params: {value: 0.5}}\n";
      for (const char* op : {"and", "or", "xor"})
        body += std::string("  - {name: ") + op + ", type: logic, inputs: [" + list +
                "], params: {op: " + op + "}}\n";
      if (n == 1) body += "  - {name: nt, type: logic, inputs: [b0], params: {op: not}}\n";
      Simulation s(load(body));
      s.evaluate();
      INFO(n << " inputs, pattern " << bits);
      CHECK(s.signal(sig(s, "and")) == (ones == n ? 1.0 : 0.0));
      CHECK(s.signal(sig(s, "or")) == (ones > 0 ? 1.0 : 0.0));
      CHECK(s.signal(sig(s, "xor")) == (ones % 2 == 1 ? 1.0 : 0.0));
      if (n == 1) CHECK(s.signal(sig(s, "nt")) == (ones == 0 ? 1.0 : 0.0));
    }
  }
  // Every operator on a < b, a == b, a > b and a NaN (every ordered test false, ne true).
  const double nan = std::nan("");
  const double pairs[4][2] = {{1.0, 2.0}, {2.0, 2.0}, {3.0, 2.0}, {nan, 2.0}};
  for (const auto& p : pairs) {
    Simulation s(load(R"Y(
  - {name: lt, type: compare, inputs: {a: a, b: b}, params: {op: lt}}
  - {name: le, type: compare, inputs: {a: a, b: b}, params: {op: le}}
  - {name: gt, type: compare, inputs: {a: a, b: b}, params: {op: gt}}
  - {name: ge, type: compare, inputs: {a: a, b: b}, params: {op: ge}}
  - {name: eq, type: compare, inputs: {a: a, b: b}, params: {op: eq}}
  - {name: ne, type: compare, inputs: {a: a, b: b}, params: {op: ne}}
)Y", "a, b"));
    s.options().check_finite = false;
    s.set_input(sig(s, "a"), p[0]);
    s.set_input(sig(s, "b"), p[1]);
    s.evaluate();
    const double a = p[0], b = p[1];
    INFO("a = " << a << ", b = " << b);
    CHECK(s.signal(sig(s, "lt")) == (a < b ? 1.0 : 0.0));
    CHECK(s.signal(sig(s, "le")) == (a <= b ? 1.0 : 0.0));
    CHECK(s.signal(sig(s, "gt")) == (a > b ? 1.0 : 0.0));
    CHECK(s.signal(sig(s, "ge")) == (a >= b ? 1.0 : 0.0));
    CHECK(s.signal(sig(s, "eq")) == (a == b ? 1.0 : 0.0));
    CHECK(s.signal(sig(s, "ne")) == (a != b ? 1.0 : 0.0));
  }
}

TEST_CASE("schedule: linear between points, clamped, wherever the input jumps", "[diagram][table]") {
  // The schedule keeps the last segment as its search's starting point; the value must
  // not depend on where the input came from. Walk the input up, down and across several
  // segments at once, through breakpoints, beyond both ends and onto -0.
  const double xs[5] = {-10.0, -2.5, 0.0, 5.0, 8.0}, ys[5] = {1.0, 0.3, 3.0, 3.0, -2.0};
  auto d = load(R"Y(
  - {name: g, type: schedule, inputs: {u: u}, params: {points: [[-10, 1], [-2.5, 0.3], [0, 3], [5, 3], [8, -2]]}}
  - {name: one, type: schedule, inputs: {u: u}, params: {points: [[2, 7]]}}
)Y", "u");
  auto expected = [&](double x) {
    if (x <= xs[0]) return ys[0];
    if (x >= xs[4]) return ys[4];
    std::size_t i = 0;
    while (!(x < xs[i + 1])) ++i;
    const double f = (x - xs[i]) / (xs[i + 1] - xs[i]);
    return ys[i] + f * (ys[i + 1] - ys[i]);
  };
  Simulation s(d);
  const auto u = sig(s, "u");
  const double walk[] = {-11.0, -10.0, -9.0, -2.5, -2.4999, 0.0, -0.0, 4.9, 5.0, 7.9, 8.0,
                         30.0, 7.0, -9.5, 6.0, -0.0, -1.0, 2.5, -2.5, -10.0, 1e300, -1e300, 0.1};
  for (double x : walk) {
    s.set_input(u, x);
    s.evaluate();
    INFO("u = " << x);
    CHECK(s.signal(sig(s, "g")) == expected(x));
    CHECK(s.signal(sig(s, "one")) == 7.0);
    s.step();
  }
}
