// The nominal entry, closed loop: what the report's entry must do (issue 5).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>

#include "entry_fixture.hpp"

using namespace arfds;
using namespace arfds::test;

namespace {
const EntryResult& nominal() {
  static const EntryResult r = fly_entry();
  return r;
}
}  // namespace

TEST_CASE("nominal entry: the guidance phases in the report's order, then the interface", "[entry]") {
  const auto& r = nominal();
  REQUIRE(r.reached_interface);
  CHECK_FALSE(r.impact);
  std::vector<int> seq;
  for (const auto& [p, t] : r.phase_changes) {
    seq.push_back(p);
    std::printf("phase %d at t = %.2f s\n", p, t);
  }
  // Appendix A: constant attitude, constant heat rate, equilibrium glide, constant drag, transition.
  CHECK(seq == std::vector<int>{0, 1, 2, 3, 4});
  // The heat-rate phase ends at V_R = 20,500 ft/s and the transition begins at 9,000 ft/s.
  for (const auto& s : r.samples) {
    if (s.phase == 2) CHECK(s.v <= 20600);  // V is air-relative; the switch uses it too
    if (s.phase == 4) CHECK(s.v <= 9000 + 1);
  }
  std::printf("interface: t = %.2f s h = %.0f ft V = %.1f ft/s range to go %.2f nmi\n", r.interface.t,
              r.interface.h, r.interface.v, r.interface.range);
  // The stop is the later of h < 70,000 ft and V < 1,500 ft/s: on the nominal the speed is
  // the later (the last sample is the first below 1,500 ft/s), so the height is an outcome.
  REQUIRE(r.samples.size() >= 2);
  CHECK(r.samples[r.samples.size() - 2].v >= 1500);
  CHECK(r.interface.v < 1500);
  // The report's terminal-area interface (p. 2): 70,000 ft at 1,490 ft/s. This entry reaches
  // 1,500 ft/s at 67,355 ft (3.8 % lower; it passes 70,000 ft at about 1,640 ft/s): within
  // 5 % of the report's height.
  double v_at_70k = 0;
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    const auto &a = r.samples[k - 1], &b = r.samples[k];
    if (a.h >= 70000 && b.h < 70000) v_at_70k = a.v + (b.v - a.v) * (a.h - 70000) / (a.h - b.h);
  }
  std::printf("V at 70,000 ft: %.1f ft/s (the report: 1,490 ft/s)\n", v_at_70k);
  CHECK(r.interface.h == Approx(70000).epsilon(0.05));
}

TEST_CASE("nominal entry: the work-energy balance (first principles, no baseline)", "[entry]") {
  // Earth-fixed energy changes only by the work of the aerodynamic force (Coriolis does no
  // work; gravity and the centrifugal term are in the potential; the RCS adds moments only).
  // The trapezoid rule on once-a-step samples leaves about 2e-8 of the change (RK2, 25
  // steps/s); a wrong force, gravity or integrator term leaves far more.
  const auto& r = nominal();
  REQUIRE(r.reached_interface);
  double work = 0;
  for (std::size_t k = 1; k < r.samples.size(); ++k)
    work += 0.5 * (r.samples[k].t - r.samples[k - 1].t) * (r.samples[k].power + r.samples[k - 1].power);
  const double de = r.samples.back().energy - r.samples.front().energy;
  std::printf("energy change %.6g ft^2/s^2, aerodynamic work %.6g: residual %.3g\n", de, work,
              std::abs(de - work) / std::abs(de));
  CHECK(de < 0);
  CHECK(std::abs(de - work) <= 5e-5 * std::abs(de));
}

TEST_CASE("nominal entry: alpha tracks its command, sideslip stays small", "[entry]") {
  const auto& r = nominal();
  // Outside the first 30 s after each phase change and while the alpha command moves slowly
  // (transients the guidance itself creates), |alpha - alpha_c| <= 2 deg (the elevator
  // law's error limit, 004016).
  double worst = 0, worst_t = 0, max_beta = 0;
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    const auto& s = r.samples[k];
    max_beta = std::max(max_beta, std::abs(s.beta));
    bool transient = s.t < 30;
    for (const auto& [p, t] : r.phase_changes) transient |= (s.t >= t && s.t < t + 30);
    const double cmd_rate = std::abs(s.alpha_cmd - r.samples[k - 1].alpha_cmd) / (s.t - r.samples[k - 1].t);
    if (transient || cmd_rate > 0.5) continue;
    const double e = std::abs(s.alpha - s.alpha_cmd);
    if (e > worst) worst = e, worst_t = s.t;
  }
  std::printf("worst |alpha - alpha_c| = %.3f deg at t = %.1f s; max |beta| = %.3f deg\n", worst, worst_t, max_beta);
  CHECK(worst <= 2.0);
  CHECK(max_beta <= 2.0);
}

TEST_CASE("nominal entry: bank reversals happen when the azimuth error exceeds the deadband", "[entry]") {
  const auto& r = nominal();
  int reversals = 0;
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    const auto &a = r.samples[k - 1], &b = r.samples[k];
    if (a.phase == 0 || b.phase == 0) continue;  // constant-attitude phase holds the initial bank
    if (a.bank_cmd * b.bank_cmd < 0 && std::abs(a.bank_cmd - b.bank_cmd) > 20) {
      ++reversals;
      std::printf("bank reversal at t = %.1f s: |DELAZ| = %.4f rad, YB = %.4f rad\n", b.t, std::abs(b.delaz), b.yb);
      // 003557: a reversal is commanded when |DELAZ| >= YB with DELAZ*RK2ROL > 0.
      CHECK(std::abs(b.delaz) >= b.yb);
    }
  }
  CHECK(reversals >= 1);
}

TEST_CASE("guidance controls range: the entry point moved 100 nmi up or down range", "[entry][range]") {
  const double lat0 = 47.84, lon0 = 17.2, psi0 = 336.72;
  const auto& nom = nominal();
  for (double shift : {-100.0, 100.0}) {  // -: up-range (farther from the target), +: down-range
    const auto [lat, lon] = move_along(lat0, lon0, psi0, shift);
    // The initial heading is kept (for 100 nmi the great circle's heading changes by about
    // 1.2 deg; the guidance's azimuth error absorbs it).
    const auto r = fly_entry({{"GCLDGIC", lat}, {"RLONDIC", lon}});
    REQUIRE(r.reached_interface);
    std::printf("entry moved %+.0f nmi: interface range to go %.2f nmi (nominal %.2f), t = %.1f s\n", shift,
                r.interface.range, nom.interface.range, r.interface.t);
    CHECK(std::abs(r.interface.range - nom.interface.range) < 5.0);
  }
}

TEST_CASE("a lateral CG offset makes the up-down counter trim the aileron", "[entry][cg]") {
  // Appendix B: with a lateral offset the positive and negative yaw/roll firings differ and
  // the up-down counter (figure B4) builds the steady aileron DELANUD that offsets it.
  const auto centred = fly_entry({{"YOFF", 0.0}}, 900);
  const auto offset = fly_entry({{"YOFF", 1.0}}, 900);
  const double ud0 = centred.samples.back().delanud, ud1 = offset.samples.back().delanud;
  std::printf("DELANUD at t = 900 s: YOFF 0 -> %.3f deg, YOFF 1 ft -> %.3f deg\n", ud0, ud1);
  CHECK(std::abs(ud1) > std::abs(ud0) + 0.2);
  // A c.g. to the right (YOFF > 0) with lift up rolls the vehicle right (L = -YOFF*FZ > 0
  // for FZ < 0); the trim aileron must roll it left: DELA < 0 (CLDA > 0), DELANUD < 0.
  CHECK(ud1 < 0);
}
