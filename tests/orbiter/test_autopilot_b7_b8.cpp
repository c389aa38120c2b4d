// Figures B7 and B8 (b7_pitch_rcs.yaml, b8_roll_rcs.yaml) against listing 004107-004264.
#include "test_autopilot_harness.hpp"

#include <vector>

using namespace arfds::autopilot_test;

namespace {
// Pitch logic 004217-004264. Returns PITP - PITN; LATPIT is the memory.
struct PitchListing {
  int latpit = 0;
  double operator()(double qb, double piterr) {
    if (qb - 20. > 0) { latpit = 0; return 0.; }  // 615
    const double abb = std::fabs(piterr);
    if (abb - .2 <= 0) { latpit = 0; return 0.; }
    if (abb - .25 < 0) {  // 617
      if (latpit < 0 && piterr <= 0) return -2.;
      if (latpit > 0 && piterr > 0) return 2.;
      latpit = 0;
      return 0.;
    }
    latpit = piterr <= 0 ? -1 : 1;  // 619-621
    return 2. * latpit;
  }
};
// Roll logic 004107-004216. Returns ROLP - ROLN; LATROL is the memory.
struct RollListing {
  int latrol = 0;
  double operator()(double qb, double erroll) {
    if (qb - 10. > 0) { latrol = 0; return 0.; }  // 601
    const double abb = std::fabs(erroll);
    if (abb - .05 <= 0) { latrol = 0; return 0.; }
    if (abb - .2 < 0) {  // 603
      if (latrol < 0 && erroll <= 0) return -2.;
      if (latrol > 0 && erroll > 0) return 2.;
      latrol = 0;
      return 0.;
    }
    latrol = erroll <= 0 ? -1 : 1;
    return (abb - 1. <= 0 ? 2. : 4.) * latrol;  // 604 / 610
  }
};
}  // namespace

TEST_CASE("B7 pitch RCS: PITERR, 2 jets, latch band .2-.25, off above 20 psf", "[autopilot][b7]") {
  Figure f("b7_pitch_rcs.yaml");
  PitchListing ref;
  struct In { double erralp, qw, qb; };
  for (const In& in : std::vector<In>{{1., 0.5, 10.}, {0.3, 0.08, 10.}, {0.3, 0.1, 10.},
                                      {-0.1, 0.12, 10.}, {-0.1, 0.2, 10.}, {-0.1, 0.12, 10.},
                                      {0.22, 0., 10.}, {2., -1., 25.}, {0.22, 0., 15.}}) {
    f.set({{"erralp_deg", in.erralp}, {"q_washout_deg_s", in.qw}, {"qbar_psf", in.qb}});
    f.evaluate();
    const double piterr = in.erralp - in.qw;  // 004225
    const double jets = ref(in.qb, piterr);
    INFO("PITERR " << piterr << " qbar " << in.qb);
    CHECK(f.get("pitp") == Approx(jets > 0 ? jets : 0.).margin(1e-12));
    CHECK(f.get("pitn") == Approx(jets < 0 ? -jets : 0.).margin(1e-12));
    f.step();
  }
}

TEST_CASE("B8 roll RCS: ERROLL, 2/4 jets, latch band .05-.2, off above 10 psf", "[autopilot][b8]") {
  Figure f("b8_roll_rcs.yaml");
  RollListing ref;
  const double alpha = 40.;
  struct In { double bw, rpri, p, qb; };
  const double cot = 1. / std::tan(alpha * kDtr);
  for (const In& in : std::vector<In>{{0.2, 1., 0.5, 5.}, {0.2, 2., 0.5, 5.},
                                      {0., 1., cot - 0.1, 5.}, {0., 1., cot + 0.1, 5.},
                                      {0., 1., cot + 0.5, 5.}, {0., 1., cot + 0.1, 5.},
                                      {0., 1., cot + 0.03, 5.}, {0., 1., cot + 0.1, 5.},
                                      {0.2, 2., 0.5, 12.}}) {
    f.set({{"beta_washout_deg", in.bw}, {"alpha_deg", alpha}, {"r_prime_deg_s", in.rpri},
           {"p_deg_s", in.p}, {"qbar_psf", in.qb}});
    f.evaluate();
    const double er1 = in.bw * std::sin(alpha * kDtr);           // 004112
    const double er2 = in.rpri / std::tan(alpha * kDtr) - in.p;  // 004116
    const double jets = ref(in.qb, er2 - er1);
    INFO("ERROLL " << er2 - er1 << " qbar " << in.qb);
    CHECK(f.get("erroll_deg_s") == Approx(er2 - er1).margin(1e-12));
    CHECK(f.get("rolp") == Approx(jets > 0 ? jets : 0.).margin(1e-12));
    CHECK(f.get("roln") == Approx(jets < 0 ? -jets : 0.).margin(1e-12));
    f.step();
  }
}

// At the thresholds: each value exactly at a threshold (inputs chosen so the figure's
// arithmetic is exact) and 1e-6 either side, from both latch states and both signs.
TEST_CASE("B7 pitch RCS at its thresholds: off at .2, on at .25, off above 20 psf", "[autopilot][b7]") {
  Figure f("b7_pitch_rcs.yaml");
  PitchListing ref;
  const double d = 1e-6;
  struct In { double piterr, qb; int jets; };   // PITP - PITN the listing gives
  for (double s : {1.0, -1.0}) {
    for (const In& in : std::vector<In>{{.25 - d, 10., 0}, {.25, 10., 2}, {.2 + d, 10., 2}, {.2, 10., 0},
                                        {.2 + d, 10., 0}, {.25 + d, 10., 2}, {.25 + d, 20., 2},
                                        {.25 + d, 20. + d, 0}, {.2 + d, 10., 0}}) {
      f.set({{"erralp_deg", s * in.piterr}, {"q_washout_deg_s", 0.}, {"qbar_psf", in.qb}});
      f.evaluate();
      const double jets = ref(in.qb, s * in.piterr);
      INFO("PITERR " << s * in.piterr << " qbar " << in.qb);
      REQUIRE(jets == s * in.jets);   // the listing's logic, as written out above
      CHECK(f.get("pitp") == (jets > 0 ? jets : 0.));
      CHECK(f.get("pitn") == (jets < 0 ? -jets : 0.));
      f.step();
    }
  }
}

TEST_CASE("B8 roll RCS at its thresholds: off at .05, on at .2, 4 jets above 1, off above 10 psf",
          "[autopilot][b8]") {
  Figure f("b8_roll_rcs.yaml");
  RollListing ref;
  const double d = 1e-6;
  struct In { double erroll, qb; int jets; };
  for (double s : {1.0, -1.0}) {
    for (const In& in : std::vector<In>{{.2 - d, 5., 0}, {.2, 5., 2}, {.05 + d, 5., 2}, {.05, 5., 0},
                                        {.05 + d, 5., 0}, {.2 + d, 5., 2}, {1., 5., 2}, {1. + d, 5., 4},
                                        {1. + d, 10., 4}, {1. + d, 10. + d, 0}}) {
      // R' = 0 and no washed-out beta: ERROLL = -P exactly (004112-004116).
      f.set({{"beta_washout_deg", 0.}, {"alpha_deg", 40.}, {"r_prime_deg_s", 0.},
             {"p_deg_s", -s * in.erroll}, {"qbar_psf", in.qb}});
      f.evaluate();
      const double jets = ref(in.qb, s * in.erroll);
      INFO("ERROLL " << s * in.erroll << " qbar " << in.qb);
      REQUIRE(f.get("erroll_deg_s") == s * in.erroll);
      REQUIRE(jets == s * in.jets);
      CHECK(f.get("rolp") == (jets > 0 ? jets : 0.));
      CHECK(f.get("roln") == (jets < 0 ? -jets : 0.));
      f.step();
    }
  }
}
