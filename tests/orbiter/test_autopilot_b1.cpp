// Figure B1 (b1_speedbrake_bodyflap.yaml) against listing 003727-003762 and 000436.
#include "test_autopilot_harness.hpp"

using namespace arfds::autopilot_test;

namespace {
// Listing 003727-003762, branch by branch.
double delsb_listing(double vr) {
  if (vr - 10000. >= 0) return 0.;              // 670
  if (vr - 8000. > 0) return 85. + .0425 * (8000. - vr);  // 672
  if (vr - 4500. >= 0) return 85.;              // 674
  if (vr - 4000. > 0) return 55. + 0.06 * (vr - 4000.);   // 676
  return 55.;                                   // 677
}
}  // namespace

TEST_CASE("B1 speed brake follows the VR schedule of 003727-003762", "[autopilot][b1]") {
  for (double vr : {26000., 10000., 9999., 9000., 8000., 6000., 4500., 4200., 4000., 3000., 1500.}) {
    Figure g("b1_speedbrake_bodyflap.yaml");
    g.set("vr_ft_s", vr);
    g.evaluate();
    INFO("VR = " << vr);
    CHECK(g.get("delsb_deg") == Approx(delsb_listing(vr)).margin(1e-12));
    CHECK(g.get("delbf_deg") == Approx(-11.7).margin(1e-12));  // 000436
  }
}

TEST_CASE("B1 body flap is the run parameter DELBF", "[autopilot][b1]") {
  Figure f("b1_speedbrake_bodyflap.yaml", {{"DELBF", -5.0}});
  f.set("vr_ft_s", 20000.);
  f.evaluate();
  CHECK(f.get("delbf_deg") == Approx(-5.0));
  CHECK(f.get("delsb_deg") == Approx(0.0).margin(1e-12));
}
