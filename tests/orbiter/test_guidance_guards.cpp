// Division guards of the entry guidance (docs/hardening.md "Division audit"):
// degenerate inputs -- V = 0, CD = 0, no aerodynamic load, a 90 deg bank guess --
// give finite commands in every phase, with the values the guards define.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "models/orbiter/entry_guidance.hpp"

using namespace arfds::guidance;

namespace {
const Constants& consts() {
  static const Constants k = load_constants(std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/guidance.yaml");
  return k;
}
constexpr double kDeg = 3.14159265358979323846 / 180.0;

Inputs at(double v_fps) {
  Inputs in{};
  in.v_fps = v_fps;
  in.vinert_fps = v_fps + 1000.0;
  in.ha_ft = 200000.0;
  in.hadot_fps = -100.0;
  in.reh_ft = 20902910.0 + in.ha_ft;
  in.sin_gclat = std::sin(30.0 * kDeg);
  in.cos_gclat = std::cos(30.0 * kDeg);
  in.rlon_rad = -150.0 * kDeg;
  in.gamma_rad = -0.01;
  in.ccl1 = 0.8;
  in.ccd1 = 0.8;
  in.qso_fps2 = 10.0;
  return in;
}

bool finite(const Outputs& o) {
  for (double v : {o.alphac_deg, o.phicm_deg, o.rollc_rad, o.drag_fps2, o.drefp_fps2, o.rdtref_fps, o.aldref,
                   o.lod1, o.xlod, o.xlfac_fps2, o.trange_nmi, o.t2_fps2, o.c16, o.c17})
    if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace

TEST_CASE("UNVEC floors the magnitude at 1e-5 as the listing does", "[guidance][guards]") {
  double u[3];
  const double z[3] = {0, 0, 0};
  unvec(z, u);
  CHECK((u[0] == 0.0 && u[1] == 0.0 && u[2] == 0.0));
  const double tiny[3] = {3e-6, 4e-6, 0};  // |v| = 5e-6 < 1e-5: divided by 1e-5
  unvec(tiny, u);
  CHECK(u[0] == Approx(0.3));
  CHECK(u[1] == Approx(0.4));
  const double v[3] = {3, 4, 0};
  unvec(v, u);
  CHECK(u[0] == Approx(0.6));
  CHECK(u[1] == Approx(0.8));
}

TEST_CASE("guidance: V = 0, CD = 0 and no load give finite commands in every phase", "[guidance][guards]") {
  const Constants& k = consts();
  struct Case {
    const char* what;
    double v, cl, cd, qso;
  };
  const Case cases[] = {{"V = 0", 0.0, 0.8, 0.8, 10.0},     {"V = 0.5 ft/s", 0.5, 0.8, 0.8, 10.0},
                        {"CD = 0", 15000.0, 0.8, 0.0, 10.0}, {"CL = CD = 0", 15000.0, 0.0, 0.0, 10.0},
                        {"no load", 25000.0, 0.8, 0.8, 0.0}, {"V = 0, CD = 0", 0.0, 0.8, 0.0, 0.0}};
  for (const auto& c : cases)
    for (int phase = 0; phase <= 4; ++phase) {
      INFO(c.what << ", ISLECIC " << phase);
      EntryGuidance g(k);
      g.reset(phase, phase == 0 ? 0 : 1);
      Inputs in = at(c.v);
      in.ccl1 = c.cl;
      in.ccd1 = c.cd;
      in.qso_fps2 = c.qso;
      for (int n = 0; n < 3; ++n) {
        const Outputs& o = g.step(in);
        CHECK(finite(o));
      }
      // CD = 0: L/D is the floor XLOD_MIN (0/0 or x/0 would pass the floor test).
      if (c.cd == 0.0) CHECK(g.outputs().xlod == k.xlod_min);
    }
}

TEST_CASE("guidance: a 90 deg bank guess in the range iteration stays finite", "[guidance][guards]") {
  const Constants& k = consts();
  for (double v : {25000.0, 19000.0, 12000.0}) {
    INFO("V = " << v);
    EntryGuidance g(k);
    g.reset(2, 1);  // equilibrium glide ranging
    g.state().ift = 1;
    g.state().ba1 = 90.0;  // COSBA = cos(pi/2) = 6e-17 < 1e-10: floored
    const Outputs& o = g.step(at(v));
    CHECK(finite(o));
  }
}
