// MODLAG (listing subroutine) against the exact first-order lag, a pure slew,
// and its position limits, driven the way the listing calls it (006166-006226).
#include <catch2/catch.hpp>

#include <cmath>

#include "blocks/modlag.hpp"

using arfds::ModlagLimits;
using arfds::modlag_step;
using Catch::Detail::Approx;

namespace {
// Listing calling sequence: U = u(t_k), UPAST = u(t_{k-1}), Y = XK = y(t_k).
struct Runner {
  double gain, h;
  double y = 0.0, upast = 0.0;
  void step(double u, const ModlagLimits& l) {
    y = modlag_step(u, y, gain, l, upast, y, h);
    upast = u;
  }
};
constexpr ModlagLimits kFree{-1e30, 1e30, -1e30, 1e30};
}  // namespace

TEST_CASE("MODLAG unlimited is the exact first-order lag for a ramp", "[modlag]") {
  // y' = G (u - y), u = r t, y(0) = 0: y = r t - (r/G)(1 - e^{-G t}). The listing's
  // reconstruction (u(t_k) plus backward-difference slope) is exact for a ramp.
  const double G = 10.0, h = 0.005, r = 3.0;
  Runner m{G, h};
  m.upast = -r * h;  // the ramp existed before t = 0
  for (int k = 0; k < 400; ++k) {
    m.step(r * k * h, kFree);
    const double t = (k + 1) * h;
    REQUIRE(m.y == Approx(r * t - r / G * (1 - std::exp(-G * t))).epsilon(1e-12));
  }
}

TEST_CASE("MODLAG unlimited step response is 1 - e^{-Gt}", "[modlag]") {
  const double G = 20.0, h = 0.01;
  Runner m{G, h};
  m.upast = 1.0;  // command already at its value (no slope)
  for (int k = 1; k <= 100; ++k) {
    m.step(1.0, kFree);
    CHECK(m.y == Approx(1 - std::exp(-G * k * h)).epsilon(1e-12));
  }
}

TEST_CASE("MODLAG rate limit: exact slew, then the lag", "[modlag]") {
  // Step of 10 with rate limit 5/s and G = 10: error G(u - y) > 5 while y < 9.5, so y
  // slews at exactly 5/s (0.025 per 5-ms step) until then.
  const double G = 10.0, h = 0.005;
  const ModlagLimits lim{-5.0, 5.0, -100, 100};
  Runner m{G, h};
  m.upast = 10.0;
  int k = 0;
  while (G * (10.0 - m.y) > 5.0) {
    const double before = m.y;
    m.step(10.0, lim);
    ++k;
    // The step that crosses into the linear band ends in the lag, never beyond 5 h.
    CHECK(m.y - before <= 5.0 * h * (1 + 1e-12));
    if (G * (10.0 - m.y) > 5.0) CHECK(m.y == Approx(5.0 * h * k).epsilon(1e-12));
  }
  CHECK(k == Approx(9.5 / (5.0 * h)).margin(1));
  // Afterwards the unlimited lag: y -> 10 exponentially, without overshoot.
  for (int i = 0; i < 2000; ++i) m.step(10.0, lim);
  CHECK(m.y == Approx(10.0).epsilon(1e-9));
  // Negative direction uses rate_min.
  Runner n{G, h};
  const ModlagLimits asym{-2.0, 50.0, -100, 100};
  n.upast = -10;
  n.step(-10.0, asym);
  CHECK(n.y == Approx(-2.0 * h));
}

TEST_CASE("MODLAG position limits clamp and release", "[modlag]") {
  const double G = 10.0, h = 0.005;
  const ModlagLimits lim{-1e30, 1e30, -35.0, 20.0};  // elevon limits OLIMITE 000555
  Runner m{G, h};
  m.upast = 30;
  for (int k = 0; k < 1000; ++k) m.step(30.0, lim);
  CHECK(m.y == 20.0);
  m.upast = -50;
  for (int k = 0; k < 2000; ++k) m.step(-50.0, lim);
  CHECK(m.y == -35.0);
  // Leaving the limit: the lag moves off it in the first step (command back inside).
  m.upast = 0;
  m.step(0.0, lim);
  CHECK(m.y > -35.0);
  // At the limit the linearisation slope is dropped (PGWRX = 0): the step is a plain
  // h*XDOT: y = -35 + h * G * 35.
  CHECK(m.y == Approx(-35.0 + h * G * 35.0).epsilon(1e-12));
}

TEST_CASE("MODLAG rate limits changed mid-run take effect at once", "[modlag]") {
  const double G = 10.0, h = 0.01;
  Runner m{G, h};
  m.upast = 100;
  ModlagLimits lim{-2.0, 2.0, -1000, 1000};
  for (int k = 0; k < 50; ++k) m.step(100.0, lim);
  CHECK(m.y == Approx(2.0 * 0.5).epsilon(1e-12));
  lim.rate_max = 8.0;  // like RLIMITL from DEMXL at 005347, recomputed every step
  for (int k = 0; k < 50; ++k) m.step(100.0, lim);
  CHECK(m.y == Approx(1.0 + 8.0 * 0.5).epsilon(1e-12));
}

TEST_CASE("MODLAG 10-unit steps at the orbiter's 25 steps/s: the rate limit on, off, on again",
          "[modlag]") {
  // The listing's sequence (000012-000121) worked by hand for a constant command u after a
  // step: the rate branch is chosen on the error at t_k, so while G (u - y_k) is beyond the
  // rate limit R the step is exactly R h (even the step that ends inside the linear band);
  // inside the band the command rate is zero and the step is the exact lag,
  // y_{k+1} = u - (u - y_k) e^{-G h}. Elevon gain G = 10/s (006166), h = 0.04 s, R = 20 deg/s:
  // 10 deg up for 1 s, back to 0 for 1 s, so the limit switches on, off, on and off.
  const double G = 10.0, h = 0.04, R = 20.0;
  const ModlagLimits lim{-R, R, -35.0, 20.0};
  Runner m{G, h};
  double expect = 0.0, u_prev = 0.0;
  int limited_steps = 0, lag_steps = 0, switches = 0;
  bool was_limited = false;
  for (int k = 0; k < 50; ++k) {
    const double u = k < 25 ? 10.0 : 0.0;
    const double e = G * (u - expect);
    const bool limited = std::fabs(e) >= R;
    if (limited) {
      expect += (e > 0 ? R : -R) * h;
      ++limited_steps;
    } else {
      // The first step after the command moves has a command rate: never inside the band
      // here (the step is 10 units, G*10 = 100 > R).
      REQUIRE(u == u_prev);
      expect = u - (u - expect) * std::exp(-G * h);
      ++lag_steps;
    }
    if (limited != was_limited) ++switches;
    was_limited = limited;
    m.step(u, lim);
    u_prev = u;
    INFO("k " << k << " u " << u << (limited ? " rate limited" : " lag"));
    REQUIRE(m.y == Approx(expect).epsilon(1e-12).margin(1e-12));
  }
  CHECK(switches == 4);
  CHECK(limited_steps == 21);   // 0.8 deg a step: 11 up (to 8.8), 10 down (from 9.99 to 1.99)
  CHECK(lag_steps >= 2 * 10);
}
