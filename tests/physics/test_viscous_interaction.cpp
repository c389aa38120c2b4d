// Hypersonic viscous interaction (appendix C "Viscous Equations"): the TW Newton
// iteration lands on the radiative-equilibrium wall temperature (checked by an
// independent bisection on F(TW) = 0), vbar < 0.007 gives no increment, and the
// increments and bypasses follow the appendix.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "models/physics/viscous_interaction.hpp"
#include "../common/files.hpp"

using namespace arfds;

namespace {

// High-altitude hypersonic point (about 240 kft): T 400 R, Sutherland viscosity.
ViscousInputs high_point() {
  ViscousInputs in;
  const double T = 400.0, rho = 1.0e-7, V = 24000.0;
  const double mu = 2.27e-8 * std::pow(T, 1.5) / (T + 198.72);
  in.mach = V / std::sqrt(1.4 * 1716.49 * T);
  in.v_fps = V;
  in.rho_slugft3 = rho;
  in.t_amb_degR = T;
  in.reynolds = rho * V * 110.7 / mu;
  in.sin_alpha = std::sin(34.25 * M_PI / 180.0);
  in.cos_alpha = std::cos(34.25 * M_PI / 180.0);
  in.ccl = 0.74;
  in.ccd = 0.575;
  return in;
}

const ViscousConstants& constants() {
  static const ViscousConstants k = [] {
    const std::string f = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/vehicle.yaml";
    return ViscousConstants::from_node(parse_yaml(test::read_file(f)), f);
  }();
  return k;
}

// Appendix C, written out: F = -Tw + C1 {Q [1 - c_p Tw/H_o]}^0.25, C1 = 1272.99.
double F(double tw, double shr, double ho) {
  return -tw + 1272.99 * std::pow(shr * (1.0 - 0.24 * tw / ho), 0.25);
}

}  // namespace

TEST_CASE("viscous: stagnation heating rate and enthalpy by hand", "[viscous]") {
  const ViscousInputs in = high_point();
  const ViscousResult r = viscous_interaction(constants(), in, false);
  CHECK(r.shr_btu_ft2s == Approx(17700.0 * std::sqrt(1.0e-7) * std::pow(2.4, 3.07)).epsilon(1e-12));
  CHECK(r.ho_btu_lbm == Approx(0.24 * 400.0 + 24000.0 * 24000.0 / 50063.0).epsilon(1e-12));
}

TEST_CASE("viscous: TW iteration converges to the radiative-equilibrium solution", "[viscous]") {
  for (double rho : {3.0e-8, 1.0e-7, 4.0e-7, 2.0e-6}) {
    ViscousInputs in = high_point();
    in.rho_slugft3 = rho;
    in.reynolds *= rho / 1.0e-7;
    const ViscousResult r = viscous_interaction(constants(), in, false);
    INFO("rho " << rho << " TW " << r.tw_degR << " iterations " << r.iterations);
    // Independent solution: bisection on F over (0, H_o/c_p), where F goes + to -.
    double lo = 1.0, hi = 0.999999 * r.ho_btu_lbm / 0.24;
    REQUIRE(F(lo, r.shr_btu_ft2s, r.ho_btu_lbm) > 0.0);
    REQUIRE(F(hi, r.shr_btu_ft2s, r.ho_btu_lbm) < 0.0);
    for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (lo + hi);
      (F(m, r.shr_btu_ft2s, r.ho_btu_lbm) > 0.0 ? lo : hi) = m;
    }
    const double tw_star = 0.5 * (lo + hi);
    // Newton stops once a step is below 1 R; the step after that is far smaller
    // (quadratic convergence), so TW is within a small fraction of a degree.
    CHECK(std::abs(r.tw_degR - tw_star) < 0.1);
    CHECK(std::abs(F(r.tw_degR, r.shr_btu_ft2s, r.ho_btu_lbm)) < 0.2);
    CHECK(r.iterations < 20);
  }
}

TEST_CASE("viscous: the iteration starts from the previous pass's TW, as the listing's TW does",
          "[viscous]") {
  // 000612 sets TW = 1000 once; 002010 leaves each pass's result in TW for the next.
  // Started from the last pass's TW the iteration lands on the same root (bisection
  // below) and, when the flight condition moved little, in one Newton step.
  ViscousInputs in = high_point();
  const ViscousResult cold = viscous_interaction(constants(), in, false);
  REQUIRE(cold.iterations >= 2);  // from TW_start = 1000 R
  in.tw_guess_degR = cold.tw_degR;
  in.rho_slugft3 *= 1.001;  // the next pass: 0.1 % denser air
  in.reynolds *= 1.001;
  const ViscousResult warm = viscous_interaction(constants(), in, false);
  ViscousInputs fresh = in;
  fresh.tw_guess_degR = 0.0;  // <= 0: from TW_start
  const ViscousResult ref = viscous_interaction(constants(), fresh, false);
  double lo = 1.0, hi = 0.999999 * warm.ho_btu_lbm / 0.24;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (F(m, warm.shr_btu_ft2s, warm.ho_btu_lbm) > 0.0 ? lo : hi) = m;
  }
  INFO("cold " << cold.iterations << " warm " << warm.iterations << " fresh " << ref.iterations);
  CHECK(warm.iterations == 1);
  CHECK(ref.iterations > warm.iterations);
  CHECK(std::abs(warm.tw_degR - 0.5 * (lo + hi)) < 1.0);  // within the 1 degR tolerance
  CHECK(std::abs(warm.tw_degR - ref.tw_degR) < 1.0);
}

TEST_CASE("viscous: increments by hand when vbar >= 0.007", "[viscous]") {
  const ViscousInputs in = high_point();
  const ViscousResult r = viscous_interaction(constants(), in, false);
  // vbar from appendix C with the converged TW.
  const double T = in.t_amb_degR, tw = r.tw_degR;
  const double cprime = std::sqrt(tw / T) * (T + 198.72) / (tw + 198.72);
  const double vbar = in.mach * std::sqrt(cprime / in.reynolds);
  CHECK(r.vbar == Approx(vbar).epsilon(1e-12));
  REQUIRE(vbar >= 0.007);
  REQUIRE(r.active);
  const double alpha = 34.25 * M_PI / 180.0;
  const double caf = 0.575 * std::cos(alpha) - 0.74 * std::sin(alpha);
  const double dcaf = (std::pow(vbar / 0.007, 0.636) - 1.0) * caf;
  CHECK(r.clv == Approx(-dcaf * std::sin(alpha)).epsilon(1e-12));
  CHECK(r.cdv == Approx(dcaf * std::cos(alpha)).epsilon(1e-12));
  CHECK(r.cmv == Approx(0.11583825 * dcaf).epsilon(1e-12));
}

TEST_CASE("viscous: vbar < 0.007 gives no increment", "[viscous]") {
  ViscousInputs in = high_point();
  // Denser air (about 150 kft) at Mach 8: Reynolds number large, vbar small.
  in.rho_slugft3 = 3.0e-6;
  in.v_fps = 8000.0;
  in.mach = 8.0;
  in.reynolds = 3.0e-6 * 8000.0 * 110.7 / 3.0e-7;
  const ViscousResult r = viscous_interaction(constants(), in, false);
  REQUIRE(r.tw_degR > 0.0);
  const double cprime = std::sqrt(r.tw_degR / 400.0) * (400.0 + 198.72) / (r.tw_degR + 198.72);
  CHECK(8.0 * std::sqrt(cprime / in.reynolds) < 0.007);
  CHECK_FALSE(r.active);
  CHECK(r.clv == 0.0);
  CHECK(r.cdv == 0.0);
  CHECK(r.cmv == 0.0);
}

TEST_CASE("viscous: Mach < 4 and LOGIC(1) bypass the model", "[viscous]") {
  ViscousInputs in = high_point();
  const ViscousResult off = viscous_interaction(constants(), in, true);
  CHECK_FALSE(off.active);
  CHECK(off.clv == 0.0);
  CHECK(off.cdv == 0.0);
  CHECK(off.cmv == 0.0);
  in.mach = 3.9;
  const ViscousResult low = viscous_interaction(constants(), in, false);
  CHECK_FALSE(low.active);
  CHECK(low.cdv == 0.0);
  CHECK(low.tw_degR == 0.0);  // no iteration was run
}

TEST_CASE("viscous: F(TW) by square roots is appendix C's power 0.25", "[viscous]") {
  // viscous_wall_residual_degR takes the fourth root as sqrt(sqrt(x)); the printed
  // **.25 by pow agrees to rounding: a few ulps of C1 Q^0.25 (~1e3..1e4 degR).
  for (double shr : {0.5, 7.0, 40.0, 90.5, 300.0}) {
    for (double tw : {1.0, 500.0, 1000.0, 2500.0}) {
      const double ho = 12000.0;
      const double by_pow = -tw + 1272.992266 * std::pow(shr * (1.0 - 0.24 * tw / ho), 0.25);
      CHECK(viscous_wall_residual_degR(tw, shr, ho) == Approx(by_pow).margin(1e-11));
    }
  }
}
