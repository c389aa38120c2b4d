// Figure B6 (b6_rudder.yaml) against listing 005024-005122.
#include "test_autopilot_harness.hpp"

using namespace arfds::autopilot_test;

namespace {
double gkr_listing(double vr) {  // 005024-005035
  if (vr - 2000. <= 0) return 2.;
  if (vr - 2500. >= 0) return 4.;
  return 2. + .004 * (vr - 2000.);
}
double drmx_listing(double qb, double chr, double delr, double chb, double betdg) {
  const double hmr = qb * 7331. * (chr * delr + chb * betdg);  // 005071
  if (std::fabs(hmr) - 9.9e5 >= 0) return 0.;                  // 882
  double drmx = 21. * std::sqrt(1. - hmr / 9.9e5);             // 883
  if (drmx - 10. > 0) drmx = 10.;                              // 880
  return drmx;
}
double delrc_listing(double ey5, double ey5i, double delr, double ratlimr) {
  double delrc = -ey5 - .05 * ey5i;  // 005046
  const double dif = delrc - delr;
  if (std::fabs(dif) - ratlimr > 0) delrc = delr + fsign(ratlimr, dif);  // 890
  if (std::fabs(delrc) - 22.8 > 0) delrc = fsign(22.8, delrc);          // 6575
  return delrc;
}
}  // namespace

TEST_CASE("B6 rudder command with GKR schedule, integral, rate and position limits",
          "[autopilot][b6]") {
  const double ratlimr = 10. * 0.04;  // 000620 RATLIMR = H*10
  Figure f("b6_rudder.yaml");
  const double vr = 2200., batadt = 0.5, x6 = 0.1, delr = 0.;
  f.set({{"qbar_psf", 200.}, {"alpha_deg", 10.}, {"mach", 3.}, {"vr_ft_s", vr},
         {"beta_dot_deg_s", batadt}, {"ay_lag_ft_s", x6}, {"delr_deg", delr},
         {"beta_deg", 1.}, {"chr_per_deg", -0.01}, {"chb_per_deg", 0.55}});
  f.evaluate();
  const double ey5 = gkr_listing(vr) * (3.4 * batadt - 4. * x6);  // 005041
  CHECK(f.get("gkr") == Approx(2.8));
  CHECK(f.get("ey5_deg_s") == Approx(ey5));
  CHECK(f.get("delrc_deg") == Approx(delrc_listing(ey5, 0., delr, ratlimr)));
  const double drmx = drmx_listing(200., -0.01, delr, 0.55, 1.);
  CHECK(drmx < 10.);  // the square-root branch, not the cap
  CHECK(f.get("rudder_rate_max_deg_s") == Approx(drmx));
  CHECK(f.get("rudder_rate_min_deg_s") == Approx(-drmx));
  f.step();

  // Small command near the current rudder position: no rate limit; EY5I = h*EY5.
  const double delr1 = -0.6, batadt1 = 0.2, x6b = 0.15;
  f.set({{"delr_deg", delr1}, {"beta_dot_deg_s", batadt1}, {"ay_lag_ft_s", x6b},
         {"vr_ft_s", 3000.}, {"chb_per_deg", 0.1}});
  f.evaluate();
  const double ey5i = f.h() * ey5;
  const double ey5b = gkr_listing(3000.) * (3.4 * batadt1 - 4. * x6b);
  CHECK(f.get("ey5i_deg") == Approx(ey5i));
  CHECK(f.get("delrc_deg") == Approx(delrc_listing(ey5b, ey5i, delr1, ratlimr)));
  CHECK(f.get("rudder_rate_max_deg_s") == Approx(drmx_listing(200., -0.01, delr1, 0.1, 1.)));
  CHECK(drmx_listing(200., -0.01, delr1, 0.1, 1.) == Approx(10.));  // capped
  f.step();

  // |HMR| >= 9.9E5: no rudder rate.
  f.set({{"chb_per_deg", 0.9}});
  f.evaluate();
  CHECK(f.get("rudder_rate_max_deg_s") == Approx(0.0).margin(1e-15));
}

TEST_CASE("B6 outside alpha <= 18, M <= 5 the rudder command and rate limit hold",
          "[autopilot][b6]") {
  Figure f("b6_rudder.yaml");
  f.set({{"qbar_psf", 100.}, {"alpha_deg", 30.}, {"mach", 3.}, {"vr_ft_s", 2600.},
         {"beta_dot_deg_s", 0.5}, {"ay_lag_ft_s", 0.}, {"delr_deg", 0.}, {"beta_deg", 0.},
         {"chr_per_deg", 0.}, {"chb_per_deg", 0.}});
  f.evaluate();
  CHECK(f.get("delrc_deg") == Approx(0.0).margin(1e-15));             // reset 000726
  CHECK(f.get("rudder_rate_max_deg_s") == Approx(0.0).margin(1e-15));  // reset 000740
  f.step();
  f.set("alpha_deg", 15.);  // enter the branch
  f.evaluate();
  const double ey5 = 4. * (3.4 * 0.5);
  const double held = delrc_listing(ey5, 0., 0., 0.4);
  CHECK(f.get("delrc_deg") == Approx(held));
  CHECK(f.get("rudder_rate_max_deg_s") == Approx(10.));
  f.step();
  f.set({{"mach", 6.}, {"beta_dot_deg_s", -3.}});  // leave it: DELRC keeps its value
  f.evaluate();
  CHECK(f.get("delrc_deg") == Approx(held));
  CHECK(f.get("rudder_rate_max_deg_s") == Approx(10.));
}

TEST_CASE("B6 RATLIMR is 10 deg/s per control cycle at any step (000620 RATLIMR = H*10)",
          "[autopilot][b6]") {
  for (double steps_per_s : {25.0, 50.0}) {
    Figure f("b6_rudder.yaml");
    f.sim().options().steps_per_second = steps_per_s;
    const double vr = 2200., batadt = 0.5, x6 = 0.1;
    f.set({{"qbar_psf", 200.}, {"alpha_deg", 10.}, {"mach", 3.}, {"vr_ft_s", vr},
           {"beta_dot_deg_s", batadt}, {"ay_lag_ft_s", x6}, {"delr_deg", 0.},
           {"beta_deg", 1.}, {"chr_per_deg", -0.01}, {"chb_per_deg", 0.55}});
    f.evaluate();
    const double h = 1.0 / steps_per_s;
    const double ey5 = gkr_listing(vr) * (3.4 * batadt - 4. * x6);
    INFO("steps/s " << steps_per_s);
    REQUIRE(std::fabs(ey5) > 10. * h);  // the command is rate limited
    CHECK(std::fabs(f.get("delrc_deg")) == Approx(10. * h));
    CHECK(f.get("delrc_deg") == Approx(delrc_listing(ey5, 0., 0., 10. * h)));
  }
}

TEST_CASE("B6 rudder command held at its +-22.8 deg position limit (6575)", "[autopilot][b6]") {
  // The rudder near +-22.6 deg and a command far beyond it: the rate limit lets DELR +- 0.4
  // through (23.0), then the position limit cuts it to +-22.8.
  const double ratlimr = 10. * 0.04;
  for (double side : {1.0, -1.0}) {
    Figure f("b6_rudder.yaml");
    const double vr = 2200., batadt = -3.15 * side, delr = 22.6 * side;
    f.set({{"qbar_psf", 200.}, {"alpha_deg", 10.}, {"mach", 3.}, {"vr_ft_s", vr},
           {"beta_dot_deg_s", batadt}, {"ay_lag_ft_s", 0.}, {"delr_deg", delr},
           {"beta_deg", 0.}, {"chr_per_deg", 0.}, {"chb_per_deg", 0.}});
    f.evaluate();
    const double ey5 = gkr_listing(vr) * 3.4 * batadt;
    INFO("side " << side << ", unlimited command " << -ey5 << " deg");
    REQUIRE(std::fabs(ey5) > 22.8 + ratlimr);
    CHECK(f.get("delrc_deg") == Approx(22.8 * side).epsilon(1e-12));
    CHECK(f.get("delrc_deg") == Approx(delrc_listing(ey5, 0., delr, ratlimr)).epsilon(1e-12));
    // Inside the limit the rate limit alone acts: 0.4 deg a cycle from 20 deg.
    f.step();
    f.set("delr_deg", 20.0 * side);
    f.evaluate();
    CHECK(f.get("delrc_deg") == Approx((20.0 + ratlimr) * side).epsilon(1e-12));
  }
}
