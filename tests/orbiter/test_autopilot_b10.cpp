// Figure B10 (b10_actuators.yaml) against listing 005275-005351 and subroutine MODLAG.
#include "test_autopilot_harness.hpp"

using namespace arfds::autopilot_test;

namespace {
double demx_listing(double hm) {  // 005304-005322
  if (std::fabs(hm) - 1.17e6 >= 0) return 0.;
  double d = 32. * std::sqrt(1. - hm / 1.17e6);
  if (d - 20. > 0) d = 20.;
  return d;
}
// Subroutine MODLAG 000012-000122, written out (arithmetic IFs as comparisons).
double modlag_listing(double u, double y, double gain, double rmin, double rmax, double dmin,
                      double dmax, double upast, double xk, double h) {
  const double error = gain * (u - y);
  const double ud = (u - upast) / h;
  double xdot, phwre, phwrt;
  if (error - rmin <= 0) { xdot = rmin; phwre = phwrt = 0.; }
  else if (error - rmax >= 0) { xdot = rmax; phwre = phwrt = 0.; }
  else { xdot = error; phwre = 1.; phwrt = gain * ud; }
  const double pgwrx = (xk - dmin <= 0 || xk - dmax >= 0) ? 0. : 1.;
  const double a = -gain * phwre * pgwrx;
  double p, q;
  if (a == 0.) { p = h; q = h * h / 2.; }
  else { p = (std::exp(a * h) - 1.) / a; q = (p - h) / a; }
  const double y1 = xk + p * xdot + q * phwrt;
  if (y1 - dmin <= 0) return dmin;
  if (y1 - dmax >= 0) return dmax;
  return y1;
}
}  // namespace

TEST_CASE("B10 elevon hinge-moment rate limits", "[autopilot][b10]") {
  Figure f("b10_actuators.yaml");
  f.set({{"dlecl_deg", 1.}, {"dlecr_deg", 1.}, {"delrc_deg", 0.}, {"qbar_psf", 300.},
         {"cher", 0.15}, {"chel", 0.25}, {"rudder_rate_min_deg_s", -10.},
         {"rudder_rate_max_deg_s", 10.}});
  f.evaluate();
  const double hmec = 19047. * 300. * 1.;  // 005275, GCHE = 1
  CHECK(f.get("demxr_deg_s") == Approx(demx_listing(hmec * 0.15)));
  CHECK(demx_listing(hmec * 0.15) == Approx(16.548).epsilon(1e-3));
  CHECK(f.get("demxl_deg_s") == Approx(0.0).margin(1e-15));  // |HMEL| >= 1.17E6
  Figure g("b10_actuators.yaml", {{"GCHE", 0.5}});
  g.set({{"dlecl_deg", 1.}, {"dlecr_deg", 1.}, {"delrc_deg", 0.}, {"qbar_psf", 300.},
         {"cher", -0.01}, {"chel", 0.25}, {"rudder_rate_min_deg_s", -10.},
         {"rudder_rate_max_deg_s", 10.}});
  g.evaluate();
  CHECK(g.get("demxr_deg_s") == Approx(20.));  // 32*sqrt(1+...) capped at 20
  CHECK(g.get("demxl_deg_s") == Approx(demx_listing(0.5 * hmec * 0.25)));
}

TEST_CASE("B10 MODLAG elevons and rudder: rate-limited travel, position limits", "[autopilot][b10]") {
  Figure f("b10_actuators.yaml", {{"DELEIC", 1.0}, {"DELRIC", 0.0}});
  const double h = 0.04;
  // Large commands: the error exceeds the rate limits, so XDOT = limit and A = 0 (P = h),
  // whatever the past command is.
  f.set({{"dlecl_deg", 19.}, {"dlecr_deg", -30.}, {"delrc_deg", 22.}, {"qbar_psf", 300.},
         {"cher", 0.15}, {"chel", 0.1}, {"rudder_rate_min_deg_s", -7.},
         {"rudder_rate_max_deg_s", 7.}});
  f.evaluate();
  CHECK(f.get("delel_deg") == Approx(1.0));
  CHECK(f.get("delr_deg") == Approx(0.0).margin(1e-15));
  const double demxr = demx_listing(19047. * 300. * 0.15);
  const double demxl = demx_listing(19047. * 300. * 0.10);
  double yl = 1., yr = 1., yd = 0.;
  for (int k = 0; k < 3; ++k) {
    f.step();
    f.evaluate();
    yl = modlag_listing(19., yl, 10., -demxl, demxl, -35., 20., 19., yl, h);
    yr = modlag_listing(-30., yr, 10., -demxr, demxr, -35., 20., -30., yr, h);
    yd = modlag_listing(22., yd, 20., -7., 7., -22.8, 22.8, 22., yd, h);
    CHECK(f.get("delel_deg") == Approx(yl).epsilon(1e-12));
    CHECK(f.get("deler_deg") == Approx(yr).epsilon(1e-12));
    CHECK(f.get("delr_deg") == Approx(yd).epsilon(1e-12));
  }
  CHECK(yl == Approx(1. + 3. * h * demxl));  // rate-limited straight line
  CHECK(f.get("dele_deg") == Approx(.5 * (yl + yr)));
  CHECK(f.get("dela_deg") == Approx(.5 * (yl - yr)));

  CHECK(f.get("delr_deg") == Approx(3. * h * 7.).epsilon(1e-12));
}

TEST_CASE("B10 MODLAG linear region: y1 = y + P*GAIN*(u - y) with a steady command",
          "[autopilot][b10]") {
  // Rudder command 0.2 deg from t0, rate limits +-7: GAIN*(u - y) = 4 < 7, inside all limits.
  Figure f("b10_actuators.yaml");
  const double h = 0.04, u = 0.2;
  f.set({{"dlecl_deg", 1.}, {"dlecr_deg", 1.}, {"delrc_deg", u}, {"qbar_psf", 0.},
         {"cher", 0.}, {"chel", 0.}, {"rudder_rate_min_deg_s", -7.},
         {"rudder_rate_max_deg_s", 7.}});
  f.evaluate();
  f.step();
  f.evaluate();
  // First step: the listing's UPAST is PASTD = 0 from reset (000735); the modlag block takes
  // UPAST = u (no input slope). Check the block's convention, then the listing from step 2 on.
  const double y1 = modlag_listing(u, 0., 20., -7., 7., -22.8, 22.8, u, 0., h);
  CHECK(f.get("delr_deg") == Approx(y1).epsilon(1e-12));
  f.step();
  f.evaluate();
  const double y2 = modlag_listing(u, y1, 20., -7., 7., -22.8, 22.8, u, y1, h);
  CHECK(f.get("delr_deg") == Approx(y2).epsilon(1e-12));
  const double p = (std::exp(-20. * h) - 1.) / -20.;
  CHECK(y2 == Approx(y1 + p * 20. * (u - y1)).epsilon(1e-12));
  CHECK(f.get("rudr_deg_s") == Approx((y2 - y1) / h).epsilon(1e-9));  // 006221 RUDR
  // Elevons at rest on their command: DELEL = DELEIC = 1 stays.
  CHECK(f.get("delel_deg") == Approx(1.0).epsilon(1e-12));
}
