// Limiters, hysteresis (appendix B sketch b) and the RCS jet quantiser with latch
// (listing 004104-004590), with sweeps and expected values worked out by hand
// from the listing's branch structure.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "blocks/nonlinear.hpp"

using namespace arfds::nl;

TEST_CASE("LIMIT, variable limit, deadband, rate limit", "[nonlinear]") {
  CHECK(limit(-40, -35, 20) == -35);
  CHECK(limit(25, -35, 20) == 20);
  CHECK(limit(3, -35, 20) == 3);
  CHECK(limit(20, -35, 20) == 20);
  CHECK(std::isnan(limit(std::nan(""), -1, 1)));
  CHECK(variable_limit(5, 2) == 2);
  CHECK(variable_limit(-5, 2) == -2);
  CHECK(variable_limit(1, 2) == 1);
  CHECK(variable_limit(1, -2) == 0);
  // ERPHLM-style: |phi| - 3 outside 3 deg (004310-004317).
  CHECK(deadband(2.9, 3) == 0);
  CHECK(deadband(-3, 3) == 0);
  CHECK(deadband(5, 3) == 2);
  CHECK(deadband(-7.5, 3) == -4.5);
  // Rate limit 2 units/s at h = 0.1: at most 0.2 per step.
  CHECK(rate_limit(0, 1, 2, 0.1) == Approx(0.2));
  CHECK(rate_limit(0, -1, 2, 0.1) == Approx(-0.2));
  CHECK(rate_limit(0, 0.1, 2, 0.1) == 0.1);
}

TEST_CASE("hysteresis type 1 and 2: rising and falling sweeps (sketch b)", "[nonlinear]") {
  const double on = 1.0, off = 0.5, level = 3.0;  // b = 1, a = 0.5
  for (int type : {1, 2}) {
    int s = 0;
    auto eval = [&](double u) {
      auto r = hysteresis(type, on, off, level, s, u);
      s = r.state;
      return r.y;
    };
    auto engaged = [&](double u) { return type == 1 ? (u > 0 ? level : -level) : u; };
    // Rising from 0: zero until b.
    for (double u : {0.0, 0.3, 0.6, 0.99}) CHECK(eval(u) == 0.0);
    CHECK(eval(1.0) == engaged(1.0));
    CHECK(eval(2.0) == engaged(2.0));
    // Falling: held until a.
    for (double u : {1.5, 0.9, 0.6, 0.51}) CHECK(eval(u) == engaged(u));
    CHECK(eval(0.5) == 0.0);
    CHECK(eval(0.7) == 0.0);  // below b again: stays off
    // Negative side symmetric.
    CHECK(eval(-0.99) == 0.0);
    CHECK(eval(-1.0) == engaged(-1.0));
    CHECK(eval(-0.6) == engaged(-0.6));
    CHECK(eval(-0.5) == 0.0);
    // Direct reversal from +engaged to beyond -b engages negative.
    eval(2.0);
    CHECK(eval(-2.0) == engaged(-2.0));
  }
}

namespace {
// Roll jets 004112-004216: ROLP - ROLN.
const double kRollT[] = {0.05, 0.2, 1.0};
const double kRollL[] = {2.0, 4.0};
// Independent transcription of the listing's branch structure for comparison.
int listing_roll(double err, int& latrol) {
  const double abb = std::fabs(err);
  if (abb <= 0.05) { latrol = 0; return 0; }                      // 004124 -> 601
  if (abb < 0.2) {                                                 // 004137 -> 603
    if (latrol < 0) { if (err <= 0) { latrol = -1; return -2; } latrol = 0; return 0; }  // 607
    if (latrol == 0) { latrol = 0; return 0; }
    if (err <= 0) { latrol = 0; return 0; }                        // 608
    latrol = 1; return 2;
  }
  if (abb <= 1.0) { if (err <= 0) { latrol = -1; return -2; } latrol = 1; return 2; }  // 604
  if (err <= 0) { latrol = -1; return -4; }                        // 610/611
  latrol = 1; return 4;                                            // 612
}
}  // namespace

TEST_CASE("quantiser reproduces the roll-jet logic and its latch", "[nonlinear][rcs]") {
  int latch = 0;
  auto q = [&](double e) {
    auto r = quantize_latched(kRollT, kRollL, 2, latch, e);
    latch = r.latch;
    return r.y;
  };
  // Rising sweep from 0: 0 up to 0.05, still 0 in the band (no latch), 2 from 0.2, 4 above 1.
  CHECK(q(0.0) == 0);
  CHECK(q(0.05) == 0);
  CHECK(q(0.1) == 0);
  CHECK(q(0.19999) == 0);
  CHECK(q(0.2) == 2);
  CHECK(q(1.0) == 2);
  CHECK(q(1.0001) == 4);
  // Falling: 4 -> 2 at 1.0, then held at 2 through the band (latched), off at 0.05.
  CHECK(q(0.9) == 2);
  CHECK(q(0.15) == 2);
  CHECK(q(0.0500001) == 2);
  CHECK(q(0.05) == 0);
  CHECK(latch == 0);
  CHECK(q(0.1) == 0);  // released: band does not re-fire
  // Negative side, with e = 0 boundary handling: sign(e) <= 0 is negative.
  CHECK(q(-0.3) == -2);
  CHECK(q(-1.5) == -4);
  CHECK(q(-0.1) == -2);  // latched negative, band
  // Latch in the opposite direction does not fire: from -latched straight to +band.
  CHECK(q(0.1) == 0);
  CHECK(latch == 0);
  CHECK(q(-0.1) == 0);  // and the release holds
  // Dense sweep against the listing transcription.
  int lat_ref = 0;
  latch = 0;
  for (int i = 0; i < 4000; ++i) {
    const double e = 1.6 * std::sin(i * 0.013) * std::cos(i * 0.0021);
    const int ref = listing_roll(e, lat_ref);
    REQUIRE(q(e) == ref);
    REQUIRE(latch == lat_ref);
  }
}

TEST_CASE("quantiser as pitch (004222-004264) and yaw (004354-004590) jets", "[nonlinear][rcs]") {
  // Pitch: off <= 0.2, band (0.2, 0.25), 2 jets >= 0.25.
  const double pt[] = {0.2, 0.25}, pl[] = {2.0};
  int latch = 0;
  auto p = [&](double e) {
    auto r = quantize_latched(pt, pl, 1, latch, e);
    latch = r.latch;
    return r.y;
  };
  CHECK(p(0.2) == 0);
  CHECK(p(0.24) == 0);
  CHECK(p(0.25) == 2);
  CHECK(p(5.0) == 2);
  CHECK(p(0.21) == 2);
  CHECK(p(0.2) == 0);
  CHECK(p(-0.25) == -2);
  // Yaw: 1 jet in [0.2, 0.5], 2 in (0.5, 1], 3 in (1, 1.5], 4 above; latched band fires 1.
  const double yt[] = {0.05, 0.2, 0.5, 1.0, 1.5}, yl[] = {1, 2, 3, 4};
  latch = 0;
  auto y = [&](double e) {
    auto r = quantize_latched(yt, yl, 4, latch, e);
    latch = r.latch;
    return r.y;
  };
  CHECK(y(0.1) == 0);
  CHECK(y(0.2) == 1);
  CHECK(y(0.5) == 1);
  CHECK(y(0.51) == 2);
  CHECK(y(1.0) == 2);
  CHECK(y(1.2) == 3);
  CHECK(y(1.5) == 3);
  CHECK(y(1.51) == 4);
  CHECK(y(0.1) == 1);  // band, latched positive: YAWP = 1 (004426)
  CHECK(y(-1.7) == -4);
  CHECK(y(-0.06) == -1);
  CHECK(y(0.04) == 0);
  CHECK(quantize_latched(yt, yl, 4, 1, std::nan("")).y == 0.0);
}
