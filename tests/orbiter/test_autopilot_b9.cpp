// Figure B9 (b9_yaw_rcs.yaml) against listing 004265-004617.
#include "test_autopilot_harness.hpp"

#include <vector>

using namespace arfds::autopilot_test;

namespace {
// Yaw logic 004265-004617, with LATYAW. Returns YAWP - YAWN.
struct YawListing {
  int latyaw = 0;
  double fire(int n, double erryaw) {  // 633/634, 636-638, 813-818
    latyaw = erryaw <= 0 ? -1 : 1;
    return n * latyaw;
  }
  double off() { latyaw = 0; return 0.; }  // 629
  double band(double erryaw) {             // 631
    if (latyaw < 0 && erryaw <= 0) return fire(1, erryaw);
    if (latyaw > 0 && erryaw > 0) return fire(1, erryaw);
    return off();
  }
  double operator()(double alpdg, double mach, double qb, double batadt, double x6,
                    double errphi, double rpri, double rll, double bw, double* erryaw_out) {
    if (alpdg - 18. <= 0 && mach - 5. <= 0) {
      if (alpdg - 10. < 0) { *erryaw_out = 0.; return off(); }  // 626
      const double erryaw = 3. * batadt - 4. * x6;                // 542
      *erryaw_out = erryaw;
      const double abyaw = std::fabs(erryaw);
      if (abyaw - .5 <= 0) return off();         // 820
      if (abyaw - 1. < 0) return band(erryaw);   // 821
      if (abyaw - 1.5 <= 0) return fire(1, erryaw);  // 822 -> 632
      if (abyaw - 2. <= 0) return fire(2, erryaw);   // 823 -> 636
      if (abyaw - 2.5 <= 0) return fire(3, erryaw);  // 824 -> 813
      return fire(4, erryaw);                        // 816
    }
    const double abphi = std::fabs(errphi);
    double erphlm = 0.;  // 640
    if (abphi - 3. > 0) {
      erphlm = abphi - 3.;
      if (erphlm - 10. > 0) erphlm = 10.;
      erphlm = fsign(erphlm, errphi);
    }
    const double ey2 = 2. * rpri + 28.8 / (qb + 10.) * rll;           // 004331, FQBAR 001676
    const double bll = qb - 20. <= 0 ? std::cos(alpdg * kDtr) * bw : 0.;  // 544 / 543
    const double erryaw = erphlm * std::sin(alpdg * kDtr) - ey2 + bll;  // 004346
    *erryaw_out = erryaw;
    const double abyaw = std::fabs(erryaw);
    if (abyaw - .05 <= 0) return off();
    if (abyaw - .2 < 0) return band(erryaw);
    if (abyaw - .5 <= 0) return fire(1, erryaw);  // 632
    if (abyaw - 1. <= 0) return fire(2, erryaw);  // 810 -> 636
    if (qb - 20. < 0) return fire(2, erryaw);     // 811 -> 636
    if (abyaw - 1.5 <= 0) return fire(3, erryaw); // 812 -> 813
    return fire(4, erryaw);                       // 816
  }
};
struct In {
  double alpdg, mach, qb, batadt, x6, errphi, rpri, rll, bw;
};
void run(const std::vector<In>& seq) {
  Figure f("b9_yaw_rcs.yaml");
  YawListing ref;
  for (const In& in : seq) {
    f.set({{"alpha_deg", in.alpdg}, {"mach", in.mach}, {"qbar_psf", in.qb},
           {"beta_dot_deg_s", in.batadt}, {"ay_lag_ft_s", in.x6}, {"errphi_deg", in.errphi},
           {"r_prime_deg_s", in.rpri}, {"r_prime_washout_deg_s", in.rll},
           {"beta_washout_deg", in.bw}});
    f.evaluate();
    double erryaw = 0.;
    const double jets = ref(in.alpdg, in.mach, in.qb, in.batadt, in.x6, in.errphi, in.rpri,
                            in.rll, in.bw, &erryaw);
    INFO("alpha " << in.alpdg << " M " << in.mach << " qbar " << in.qb << " ERRYAW " << erryaw);
    CHECK(f.get("erryaw") == Approx(erryaw).margin(1e-12));
    CHECK(f.get("yawp") == Approx(jets > 0 ? jets : 0.).margin(1e-12));
    CHECK(f.get("yawn") == Approx(jets < 0 ? -jets : 0.).margin(1e-12));
    f.step();
  }
}
}  // namespace

TEST_CASE("B9(a) EY4 thresholds .5/1/1.5/2/2.5 and latch, off below alpha 10", "[autopilot][b9]") {
  run({{12., 3., 50., 0.6, 0.1, 0., 0., 0., 0.},    // 1.4: 1 jet
       {12., 3., 50., 0.8, 0.1, 0., 0., 0., 0.},    // 2.0: 2 jets
       {12., 3., 50., 0.85, 0.1, 0., 0., 0., 0.},   // 2.15: 3 jets
       {12., 3., 50., 1.0, 0.1, 0., 0., 0., 0.},    // 2.6: 4 jets
       {12., 3., 50., 0.3, 0.0, 0., 0., 0., 0.},    // 0.9: latch band, latched +: 1 jet
       {12., 3., 50., -0.3, 0.0, 0., 0., 0., 0.},   // -0.9: opposite sign: off
       {12., 3., 50., -0.55, 0.0, 0., 0., 0., 0.},  // -1.65: 2 jets negative
       {12., 3., 50., -0.3, 0.0, 0., 0., 0., 0.},   // -0.9: latched -: 1 jet
       {8., 3., 50., 1.0, 0.0, 0., 0., 0., 0.}});   // alpha < 10: off
}

TEST_CASE("B9(b) EYA equations, thresholds .05/.2/.5/1/1.5, 2 jets below 20 psf",
          "[autopilot][b9]") {
  run({{30., 10., 10., 0., 0., 8., 0.1, 0.05, 0.2},    // 2.40 -> 4, limited to 2
       {30., 10., 25., 0., 0., 8., 0.1, 0.05, 0.2},    // q-bar 25: BLL = 0, 2.26 -> 4
       {30., 10., 25., 0., 0., 5., 0.1, 0.05, 0.2},    // 0.76 -> 2
       {30., 10., 25., 0., 0., 6.2, 0.1, 0.05, 0.2},   // 1.36 -> 3
       {30., 10., 25., 0., 0., 3.5, 0.1, 0.05, 0.2},   // ERPHLM .5: tiny -> off
       {30., 10., 10., 0., 0., -20., 0.3, -0.1, -0.4}, // ERPHLM -10 -> 2 negative
       {30., 10., 10., 0., 0., 0., 0.05, 0., 0.},      // -0.1: latched -: 1 jet
       {30., 10., 10., 0., 0., 0., 0.2, 0.1, 0.},      // ERRYAW -0.544: 2 jets
       {19., 3., 10., 0., 0., 0., -0.2, -0.05, 0.}});  // alpha 19 still (b): +
}

// At the thresholds: each value exactly at a threshold (inputs chosen so the figure's
// arithmetic is exact: ERRYAW = -4 X6 in (a), -2 R' in (b)) and 1e-6 either side, from both
// latch states and both signs; then the regime boundaries alpha 10 and 18, M 5, q-bar 20.
TEST_CASE("B9(a) yaw RCS at its thresholds .5/1/1.5/2/2.5 and alpha 10", "[autopilot][b9]") {
  const double d = 1e-6;
  for (double s : {1.0, -1.0}) {
    std::vector<In> seq;
    for (double e : {.5, .5 + d, 1., 1. - d, .5 + d, .5, 1.5, 1.5 + d, 2., 2. + d, 2.5, 2.5 + d})
      seq.push_back({12., 3., 50., 0., -s * e / 4., 0., 0., 0., 0.});
    seq.push_back({10., 3., 50., 0., -s * 2.5 / 4., 0., 0., 0., 0.});       // alpha 10: (a) runs
    seq.push_back({10. - d, 3., 50., 0., -s * 2.5 / 4., 0., 0., 0., 0.});   // below: off
    run(seq);
  }
}

TEST_CASE("B9(b) yaw RCS at its thresholds .05/.2/.5/1/1.5, q-bar 20, and the (a)/(b) boundary",
          "[autopilot][b9]") {
  const double d = 1e-6;
  for (double s : {1.0, -1.0}) {
    std::vector<In> seq;
    for (double e : {.05, .05 + d, .2, .2 - d, .05 + d, .05, .5, .5 + d, 1., 1. + d, 1.5, 1.5 + d})
      seq.push_back({30., 10., 25., 0., 0., 0., -s * e / 2., 0., 0.});
    seq.push_back({30., 10., 20., 0., 0., 0., -s * (1.5 + d) / 2., 0., 0.});       // q-bar 20: 4 jets
    seq.push_back({30., 10., 20. - d, 0., 0., 0., -s * (1.5 + d) / 2., 0., 0.});   // below: 2
    // alpha 18 and M 5 belong to (a) (EY4 = 3 BATADT - 4 X6 = 2.6: 4 jets); just above, (b)
    // (ERRYAW = -2 R' = 0: off).
    seq.push_back({18., 5., 50., 0., -0.65, 0., 0., 0., 0.});
    seq.push_back({18. + d, 5., 50., 0., -0.65, 0., 0., 0., 0.});
    seq.push_back({18., 5., 50., 0., -0.65, 0., 0., 0., 0.});
    seq.push_back({18., 5. + d, 50., 0., -0.65, 0., 0., 0., 0.});
    run(seq);
  }
}
