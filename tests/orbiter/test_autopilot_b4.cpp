// Figure B4 (b4_up_down_counter.yaml) against listing 004076-004103, 004617-004706.
#include "test_autopilot_harness.hpp"

#include <vector>

using namespace arfds::autopilot_test;

namespace {
// The listing's once-per-step code with its integer NUDCTR (FORTRAN assignment truncates).
struct UpDownListing {
  double yawnl = 0, yawpl = 0, rolnl = 0, rolpl = 0, delanud = 0;  // 000652, 000732
  double step(double yawn, double yawp, double roln, double rolp, double vr, double qb) {
    int nudctr = 0;                                                       // 004617
    if (yawn - yawnl - .1 > 0) nudctr = static_cast<int>(yawn - yawnl + .1);         // 830
    else if (yawp - yawpl - .1 > 0) nudctr = static_cast<int>(yawpl - yawp - .1);    // 832
    if (roln - rolnl - .1 > 0) nudctr = static_cast<int>(nudctr + rolnl - roln - .1);  // 834
    else if (rolp - rolpl - .1 > 0) nudctr = static_cast<int>(nudctr + rolp - rolpl + .1);  // 836
    const double gnud = vr - 10000. <= 0 ? .1 : 2. / (qb + 10.);         // 861, 862 (ROQB)
    delanud = delanud + gnud * nudctr;                                    // 863
    if (std::fabs(delanud) - 5. > 0) delanud = fsign(5., delanud);        // 864
    yawnl = yawn; yawpl = yawp; rolnl = roln; rolpl = rolp;               // 004076-004103
    return delanud;
  }
};
struct Jets {
  double yawn, yawp, roln, rolp, vr, qb;
};
}  // namespace

TEST_CASE("B4 counts jets that come on and integrates them into DELANUD", "[autopilot][b4]") {
  const std::vector<Jets> seq = {
      {0, 0, 0, 0, 8000, 50},   {2, 0, 0, 4, 8000, 50},  {2, 0, 2, 0, 8000, 50},
      {0, 3, 0, 4, 12000, 30},  {1, 0, 0, 2, 12000, 30}, {4, 0, 4, 0, 12000, 5},
      {0, 0, 0, 0, 12000, 5},   {0, 4, 0, 0, 9000, 20},  {0, 4, 0, 0, 9000, 20},
      {3, 0, 0, 0, 9000, 20}};
  Figure f("b4_up_down_counter.yaml");
  UpDownListing ref;
  for (const auto& j : seq) {
    f.set({{"yaw_neg_jets", j.yawn}, {"yaw_pos_jets", j.yawp}, {"roll_neg_jets", j.roln},
           {"roll_pos_jets", j.rolp}, {"vr_ft_s", j.vr}, {"qbar_psf", j.qb}});
    f.evaluate();
    const double expect = ref.step(j.yawn, j.yawp, j.roln, j.rolp, j.vr, j.qb);
    INFO("jets " << j.yawn << " " << j.yawp << " " << j.roln << " " << j.rolp);
    CHECK(f.get("delanud_deg") == Approx(expect).margin(1e-12));
    f.step();
  }
  CHECK(ref.delanud != 0.0);  // the sequence exercised the counter
}

TEST_CASE("B4 DELANUD saturates at 5 deg", "[autopilot][b4]") {
  Figure f("b4_up_down_counter.yaml");
  UpDownListing ref;
  for (int k = 0; k < 40; ++k) {
    const double on = (k % 2) ? 4. : 0.;  // positive roll jets: 0,4,0,4...: +4 every other step
    f.set({{"yaw_neg_jets", on}, {"yaw_pos_jets", 0.}, {"roll_neg_jets", 0.},
           {"roll_pos_jets", on}, {"vr_ft_s", 5000.}, {"qbar_psf", 80.}});
    f.evaluate();
    CHECK(f.get("delanud_deg") == Approx(ref.step(on, 0., 0., on, 5000., 80.)).margin(1e-12));
    f.step();
  }
  CHECK(ref.delanud == Approx(5.0));
}
