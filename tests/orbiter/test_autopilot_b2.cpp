// Figure B2 (b2_elevator.yaml) against listing 004014-004076, the FORTRAN written out here.
#include "test_autopilot_harness.hpp"

using namespace arfds::autopilot_test;

namespace {
struct ElevatorIn {
  double alphac, alpdg, qdg, vr, mach, qb, delsb;
};
// 004014-004021
double erralp_listing(double alphac, double alpdg) {
  double erralp = alphac - alpdg;
  if (std::fabs(erralp) - 2. > 0) erralp = fsign(2., erralp);
  return erralp;
}
// 004033-004051
double gkal_listing(double vr) {
  if (vr - 12000. >= 0) return 2.;
  if (vr - 10000. <= 0) return 6.;
  return 6. + .002 * (10000. - vr);
}
// 004053-004060
double sbterm_listing(double mach, double delsb) { return mach - 7. > 0 ? 0. : .25 * (85. - delsb); }
// 004066
double dlec_listing(double erralpd, double erali, double qdg, double sbterm, double delet) {
  return -erralpd - .1 * erali + 6. * qdg - sbterm + delet;
}
void set(Figure& f, const ElevatorIn& in) {
  f.set({{"alpha_cmd_deg", in.alphac}, {"alpha_deg", in.alpdg}, {"q_deg_s", in.qdg},
         {"vr_ft_s", in.vr}, {"mach", in.mach}, {"qbar_psf", in.qb}, {"delsb_deg", in.delsb}});
}
}  // namespace

TEST_CASE("B2 below 2 psf the elevator command is DELEIC", "[autopilot][b2]") {
  Figure f("b2_elevator.yaml");
  const ElevatorIn in{40., 34.25, 0.3, 26000., 25., 0.5, 0.};
  set(f, in);
  f.evaluate();
  CHECK(f.get("dlec_deg") == Approx(1.0));  // 004030 DLEC = DELEIC = 1 (000466)
  CHECK(f.get("erralp_deg") == Approx(erralp_listing(in.alphac, in.alpdg)));  // limited to +2
  CHECK(f.get("erralp_deg") == Approx(2.0));
  f.step();
  f.evaluate();
  CHECK(f.get("erali_deg_x_s") == Approx(0.0).margin(1e-15));  // 004027: the integral stays 0
}

TEST_CASE("B2 above 2 psf: GKAL, SBTERM, DELET latched at the initial pass, ERALI integral",
          "[autopilot][b2]") {
  Figure f("b2_elevator.yaml");
  // Initial pass with q-bar >= 2: DELET = DELEIC + SBTERM (004064, INT = 0 pass).
  const ElevatorIn in0{20., 21., 0.5, 11000., 3., 50., 55.};
  set(f, in0);
  f.evaluate();
  const double erralp = erralp_listing(in0.alphac, in0.alpdg);
  const double gkal = gkal_listing(in0.vr);
  const double erralpd = gkal * erralp;  // 004051
  const double sbterm0 = sbterm_listing(in0.mach, in0.delsb);
  const double delet = 1.0 + sbterm0;
  CHECK(gkal == Approx(4.0));
  CHECK(f.get("gkal") == Approx(gkal));
  CHECK(f.get("sbterm_deg") == Approx(sbterm0));
  CHECK(f.get("delet_deg") == Approx(delet));
  CHECK(f.get("dlec_deg") == Approx(dlec_listing(erralpd, 0.0, in0.qdg, sbterm0, delet)));

  // One RK2 step with constant ERRALPD: ERALI = h*ERRALPD. DELET holds while SBTERM changes.
  f.step();
  const ElevatorIn in1{20., 21., -0.2, 12500., 8., 60., 30.};
  set(f, in1);
  f.evaluate();
  const double erali = f.h() * erralpd;
  const double erralpd1 = gkal_listing(in1.vr) * erralp_listing(in1.alphac, in1.alpdg);
  const double sbterm1 = sbterm_listing(in1.mach, in1.delsb);  // M > 7: 0
  CHECK(sbterm1 == 0.0);
  CHECK(f.get("erali_deg_x_s") == Approx(erali));
  CHECK(f.get("delet_deg") == Approx(delet));
  CHECK(f.get("dlec_deg") == Approx(dlec_listing(erralpd1, erali, in1.qdg, sbterm1, delet)));
}

TEST_CASE("B2 crossing 2 psf in operate keeps DELET = DELEIC", "[autopilot][b2]") {
  Figure f("b2_elevator.yaml", {{"DELEIC", 2.5}});
  ElevatorIn in{30., 29., 0., 9000., 6., 1.5, 60.};
  set(f, in);
  f.evaluate();
  CHECK(f.get("dlec_deg") == Approx(2.5));
  f.step();
  in.qb = 2.5;  // now above: 004066 with DELET = DELEIC (set at 004030, not re-latched)
  set(f, in);
  f.evaluate();
  const double erralpd = gkal_listing(in.vr) * erralp_listing(in.alphac, in.alpdg);
  const double sbterm = sbterm_listing(in.mach, in.delsb);
  CHECK(f.get("delet_deg") == Approx(2.5));
  CHECK(f.get("dlec_deg") == Approx(dlec_listing(erralpd, 0.0, in.qdg, sbterm, 2.5)));
}
