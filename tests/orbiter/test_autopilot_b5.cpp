// Figure B5 (b5_elevon_commands.yaml) against listing 003762, 005207-005272.
#include "test_autopilot_harness.hpp"

using namespace arfds::autopilot_test;

namespace {
struct ElevonOut {
  double dlecl, dlecr, delac;
};
// 005211-005272; `delac_held` is DELAC from the last q-bar >= 2 pass.
ElevonOut elevon_listing(double dlec, double delac, double qb, double delel, double deler,
                         double ratelim, double delac_held) {
  if (qb - 2. < 0) {
    delac = delac_held;  // 004771: jump to 665
  } else {
    dlec = flimit(dlec, -35., 20.);  // 005211
    const double dele = .5 * (deler + delel);
    double abda;
    if (dele - 5. >= 0) abda = 20. - dele;        // 871
    else if (dele + 20. <= 0) abda = 35. + dele;  // 872
    else abda = 15.;                              // 873
    if (std::fabs(delac) - abda > 0) delac = fsign(abda, delac);  // 666
  }
  double dlecl = dlec + delac;  // 005241
  double dif = dlecl - delel;
  if (std::fabs(dif) - ratelim > 0) dlecl = delel + fsign(ratelim, dif);
  double dlecr = dlec - delac;  // 005254
  dif = dlecr - deler;
  if (std::fabs(dif) - ratelim > 0) dlecr = deler + fsign(ratelim, dif);
  return {flimit(dlecl, -35., 20.), flimit(dlecr, -35., 20.), delac};
}
}  // namespace

TEST_CASE("B5 f(delta_e) aileron limit, rate limits and position limits", "[autopilot][b5]") {
  const double ratelim = 20. * 0.04;  // 000616 RATELIM = H*20
  struct Case {
    double dlec, delac, delel, deler;
  };
  for (const Case& c : {Case{30., 5., 18., 19.}, Case{3., 5., 0., 2.}, Case{3., -20., 2.6, 0.},
                        Case{-40., 2., -30., -28.}, Case{-25., -12., -24.5, -25.2},
                        Case{10., 0.3, 9.8, 9.4}}) {
    Figure f("b5_elevon_commands.yaml");
    f.set({{"dlec_deg", c.dlec}, {"delac_cmd_deg", c.delac}, {"qbar_psf", 50.},
           {"delel_deg", c.delel}, {"deler_deg", c.deler}});
    f.evaluate();
    const ElevonOut e = elevon_listing(c.dlec, c.delac, 50., c.delel, c.deler, ratelim, 0.);
    INFO("DLEC " << c.dlec << " DELAC " << c.delac << " DELEL " << c.delel << " DELER " << c.deler);
    CHECK(f.get("delac_deg") == Approx(e.delac).margin(1e-12));
    CHECK(f.get("dlecl_deg") == Approx(e.dlecl).margin(1e-12));
    CHECK(f.get("dlecr_deg") == Approx(e.dlecr).margin(1e-12));
    CHECK(f.get("dele_deg") == Approx(.5 * (c.deler + c.delel)));
    CHECK(f.get("dela_deg") == Approx(.5 * (c.delel - c.deler)));
  }
}

TEST_CASE("B5 below 2 psf DELAC holds and DLEC is not limited", "[autopilot][b5]") {
  const double ratelim = 20. * 0.04;
  Figure f("b5_elevon_commands.yaml");
  f.set({{"dlec_deg", 5.}, {"delac_cmd_deg", 4.}, {"qbar_psf", 50.}, {"delel_deg", 18.},
         {"deler_deg", 19.}});
  f.evaluate();
  const ElevonOut e0 = elevon_listing(5., 4., 50., 18., 19., ratelim, 0.);
  CHECK(f.get("delac_deg") == Approx(e0.delac));
  CHECK(e0.delac == Approx(1.5));
  f.step();
  f.set({{"dlec_deg", 30.}, {"delac_cmd_deg", 7.}, {"qbar_psf", 1.}, {"delel_deg", 19.5},
         {"deler_deg", 19.6}});
  f.evaluate();
  const ElevonOut e1 = elevon_listing(30., 7., 1., 19.5, 19.6, ratelim, e0.delac);
  CHECK(f.get("delac_deg") == Approx(e1.delac));
  CHECK(f.get("dlecl_deg") == Approx(e1.dlecl));
  CHECK(f.get("dlecr_deg") == Approx(e1.dlecr));
}

TEST_CASE("B5 RATELIM is 20 deg/s per control cycle at any step (000616 RATELIM = H*20)",
          "[autopilot][b5]") {
  for (double steps_per_s : {25.0, 50.0, 100.0}) {
    Figure f("b5_elevon_commands.yaml");
    f.sim().options().steps_per_second = steps_per_s;
    // A large command from panels at 0: each panel may move RATELIM = 20 h this cycle.
    f.set({{"dlec_deg", 10.}, {"delac_cmd_deg", 2.}, {"qbar_psf", 50.}, {"delel_deg", 0.},
           {"deler_deg", 0.}});
    f.evaluate();
    const double h = 1.0 / steps_per_s;
    INFO("steps/s " << steps_per_s);
    const ElevonOut e = elevon_listing(10., 2., 50., 0., 0., 20. * h, 0.);
    CHECK(f.get("dlecl_deg") == Approx(20. * h));
    CHECK(f.get("dlecl_deg") == Approx(e.dlecl));
    CHECK(f.get("dlecr_deg") == Approx(e.dlecr));
  }
}
