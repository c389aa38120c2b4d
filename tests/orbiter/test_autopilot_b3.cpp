// Figure B3 (b3_aileron.yaml) against listing 003776, 004771-005207.
#include "test_autopilot_harness.hpp"

using namespace arfds::autopilot_test;

namespace {
// B3(a), 005002-005020
double ea2_listing(double errphi, double pdg, double rpri, double alpdg) {
  const double errphi2 = std::fabs(errphi) - 20. <= 0 ? errphi : fsign(20., errphi);
  return .25 * errphi2 - pdg * std::cos(alpdg * kDtr) - rpri * std::sin(alpdg * kDtr);
}
// B3(b), 005122-005132
double edela2_listing(double qb, double beta_washout, double pdg, double rpri, double alpdg) {
  const double edela1 = qb - 20. <= 0 ? beta_washout : 0.;
  return rpri / std::tan(alpdg * kDtr) - pdg - edela1 * std::sin(alpdg * kDtr);
}
// 005165-005177
double gkda_listing(double qb) {
  if (qb - 10. <= 0) return 10.;
  if (qb - 30. >= 0) return 2.5;
  return 10. - (qb - 10.) * (7.5 / 20.);
}
// hysteresis 005137-005163 with its memory LATDLA
struct Latdla {
  int lat = 0;
  double operator()(double e) {
    const double a = std::fabs(e);
    if (a - .05 <= 0) { lat = 0; return 0.; }
    if (a - .2 < 0) {
      if (lat < 0 && e <= 0) return e;
      if (lat > 0 && e > 0) return e;
      lat = 0;
      return 0.;
    }
    lat = e <= 0 ? -1 : 1;
    return e;
  }
};
}  // namespace

TEST_CASE("B3(a) roll-attitude control: EA2 and its integral", "[autopilot][b3]") {
  Figure f("b3_aileron.yaml");
  f.set({{"qbar_psf", 50.}, {"mach", 3.}, {"alpha_deg", 10.}, {"errphi_deg", 30.},
         {"p_deg_s", 1.}, {"r_prime_deg_s", 2.}, {"beta_washout_deg", 0.7},
         {"delanud_deg", 3.}});
  f.evaluate();
  const double ea2 = ea2_listing(30., 1., 2., 10.);
  CHECK(f.get("ea2_deg_s") == Approx(ea2));
  CHECK(f.get("delac_cmd_deg") == Approx(ea2 + .1 * 0.));  // 005020, DELANUD not used
  f.step();
  f.set("errphi_deg", 5.);  // not limited
  f.evaluate();
  const double ea2i = f.h() * ea2;  // RK2 with a constant integrand
  const double ea2b = ea2_listing(5., 1., 2., 10.);
  CHECK(f.get("ea2i_deg") == Approx(ea2i));
  CHECK(f.get("delac_cmd_deg") == Approx(ea2b + .1 * ea2i));
}

TEST_CASE("B3(a) below 2 psf EA2 is not computed and keeps its reset value", "[autopilot][b3]") {
  Figure f("b3_aileron.yaml");
  f.set({{"qbar_psf", 1.}, {"mach", 3.}, {"alpha_deg", 10.}, {"errphi_deg", 30.},
         {"p_deg_s", 1.}, {"r_prime_deg_s", 2.}, {"beta_washout_deg", 0.},
         {"delanud_deg", 0.}});
  f.evaluate();
  CHECK(f.get("ea2_deg_s") == Approx(0.0).margin(1e-15));  // 000745 EA2 = 0
  f.step();
  f.evaluate();
  CHECK(f.get("ea2i_deg") == Approx(0.0).margin(1e-15));
}

TEST_CASE("B3(b) turn coordination: EDELA1 switch, GKDA, hysteresis type 2, DELANUD",
          "[autopilot][b3]") {
  Figure f("b3_aileron.yaml");
  const double alpha = 30., rpri = 2., beta_w = 0.5, nud = 1.0;
  f.set({{"qbar_psf", 15.}, {"mach", 10.}, {"alpha_deg", alpha}, {"errphi_deg", 0.},
         {"p_deg_s", 1.}, {"r_prime_deg_s", rpri},
         {"beta_washout_deg", beta_w}, {"delanud_deg", nud}});
  f.evaluate();
  Latdla lat;
  double e = edela2_listing(15., beta_w, 1., rpri, alpha);
  double ermp = lat(e);
  CHECK(f.get("edela2_deg_s") == Approx(e));
  CHECK(f.get("gkda") == Approx(gkda_listing(15.)));
  CHECK(f.get("delac_cmd_deg") == Approx(gkda_listing(15.) * ermp + nud));  // 005203
  f.step();

  // q-bar above 20: EDELA1 = 0 (005125); GKDA at the 2.5 floor.
  f.set("qbar_psf", 40.);
  f.evaluate();
  e = edela2_listing(40., beta_w, 1., rpri, alpha);
  ermp = lat(e);
  CHECK(f.get("delac_cmd_deg") == Approx(2.5 * ermp + nud));
  f.step();

  // Walk the hysteresis band with PDG: E = RPRI/TANALP - PDG (q-bar 40: EDELA1 = 0).
  const double base = rpri / std::tan(alpha * kDtr);
  for (double target : {0.1, 0.3, 0.1, -0.1, -0.3, -0.12, 0.04, 0.15}) {
    f.set("p_deg_s", base - target);
    f.evaluate();
    const double ee = edela2_listing(40., beta_w, base - target, rpri, alpha);
    const double expect = lat(ee);
    INFO("EDELA2 = " << ee);
    CHECK(f.get("ermp_deg_s") == Approx(expect).margin(1e-12));
    CHECK(f.get("delac_cmd_deg") == Approx(2.5 * expect + nud));
    f.step();
  }
}

TEST_CASE("B3(b) hysteresis switches on at 0.2 and off at 0.05 deg/s, either sign (005137-005163)",
          "[autopilot][b3]") {
  // EDELA2 walked to 1e-6 deg/s either side of each threshold: off stays off just below the
  // on point and comes on just above it; on stays on just above the off point and goes off
  // just below it.
  Figure f("b3_aileron.yaml");
  const double alpha = 30., rpri = 2., d = 1e-6;
  f.set({{"qbar_psf", 40.}, {"mach", 10.}, {"alpha_deg", alpha}, {"errphi_deg", 0.},
         {"p_deg_s", 0.}, {"r_prime_deg_s", rpri}, {"beta_washout_deg", 0.}, {"delanud_deg", 0.}});
  const double base = rpri / std::tan(alpha * kDtr);
  struct Point { double e; bool on; };
  for (double s : {1.0, -1.0}) {
    for (Point p : {Point{0.2 - d, false}, Point{0.2 + d, true}, Point{0.05 + d, true},
                    Point{0.05 - d, false}, Point{0.1, false}, Point{0.2 - d, false}}) {
      f.set("p_deg_s", base - s * p.e);
      f.evaluate();
      const double ee = f.get("edela2_deg_s");
      INFO("sign " << s << ", EDELA2 = " << ee << ", expected " << (p.on ? "on" : "off"));
      REQUIRE(ee == Approx(s * p.e).margin(1e-9));
      CHECK(f.get("ermp_deg_s") == (p.on ? ee : 0.0));
      f.step();
    }
    f.set("p_deg_s", base);   // back to zero: off
    f.evaluate();
    f.step();
  }
}
