// Rigid-body core: initial conditions round trips, torque-free rotation, Kepler orbit.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "models/physics/initial_conditions.hpp"
#include "rk4_driver.hpp"

using namespace arfds::physics;
constexpr double kDeg = std::numbers::pi / 180.0;

namespace {

void check_round_trip(const EarthModel& e, const ListingInitialConditions& ic) {
  const RigidBodyState x = state_from_listing_ic(e, ic);
  Kinematics k;
  compute_kinematics(e, x, ic.t_s, ic.wind_rg_ft_s, nullptr, k);
  CHECK(k.altitude_ft == Approx(ic.altitude_ft).margin(1e-6));
  CHECK(k.lat_gc_rad / kDeg == Approx(ic.lat_gc_deg).margin(1e-12));
  CHECK(k.lon_rad / kDeg == Approx(ic.lon_deg).margin(1e-12));
  CHECK(k.v_relative_ft_s == Approx(ic.v_relative_ft_s).margin(1e-8));
  CHECK(k.gamma_rad / kDeg == Approx(ic.gamma_deg).margin(1e-10));
  const double dpsi = std::remainder(k.psi_e_rad / kDeg - ic.psi_e_deg, 360.0);
  CHECK(dpsi == Approx(0).margin(1e-10));
  CHECK(k.alpha_rad / kDeg == Approx(ic.alpha_deg).margin(1e-10));
  CHECK(k.beta_rad / kDeg == Approx(ic.beta_deg).margin(1e-10));
  CHECK(x[kPhi] / kDeg == Approx(ic.phi_deg).margin(1e-12));
  CHECK(x[kP] / kDeg == Approx(ic.p_deg_s).margin(1e-12));
  CHECK(x[kQ] / kDeg == Approx(ic.q_deg_s).margin(1e-12));
  CHECK(x[kR] / kDeg == Approx(ic.r_deg_s).margin(1e-12));
  // SINGCL, COSGCL as the block hands them on (sin_lat_gc, cos_lat_gc) come from the
  // position vector: the sine and cosine of the latitude to rounding.
  CHECK(k.lat_lon_trig.sin_lat == Approx(std::sin(k.lat_gc_rad)).margin(1e-15));
  CHECK(k.lat_lon_trig.cos_lat == Approx(std::cos(k.lat_gc_rad)).margin(1e-15));
}

ListingInitialConditions listing_defaults() {
  // The listing's run (000443-000462).
  ListingInitialConditions ic;
  ic.altitude_ft = 400000;
  ic.lat_gc_deg = 47.84;
  ic.lon_deg = 17.2;
  ic.v_relative_ft_s = 26046;
  ic.gamma_deg = -0.84;
  ic.psi_e_deg = 336.72;
  ic.alpha_deg = 34.25;
  ic.phi_deg = -15;
  return ic;
}

}  // namespace

TEST_CASE("initial conditions -> state -> auxiliaries recover the inputs", "[physics][ic]") {
  for (const char* preset : {"arfds_oblate", "arfds_spherical"}) {
    const EarthModel e = earth_preset(preset);
    SECTION(std::string("listing run, no wind, ") + preset) { check_round_trip(e, listing_defaults()); }
    SECTION(std::string("sideslip, rates, wind, later start, ") + preset) {
      ListingInitialConditions ic = listing_defaults();
      ic.t_s = 250;
      ic.beta_deg = 3.5;
      ic.p_deg_s = 1;
      ic.q_deg_s = -2;
      ic.r_deg_s = 0.5;
      ic.wind_rg_ft_s = {120, -300, 15};
      ic.gamma_deg = -12;
      ic.lat_gc_deg = -33;
      check_round_trip(e, ic);
    }
    SECTION(std::string("low speed, strong wind, ") + preset) {
      ListingInitialConditions ic = listing_defaults();
      ic.altitude_ft = 70000;
      ic.v_relative_ft_s = 1500;
      ic.wind_rg_ft_s = {-150, 200, 0};
      ic.alpha_deg = 8;
      ic.beta_deg = -2;
      ic.phi_deg = 40;
      check_round_trip(e, ic);
    }
  }
  ListingInitialConditions bad = listing_defaults();
  bad.v_relative_ft_s = 1000;
  bad.gamma_deg = -89;
  bad.alpha_deg = 60;  // B3 = cos^2(60) = 0.25 < sin^2(89 deg)
  bad.phi_deg = 90;
  bad.beta_deg = 0;
  CHECK_THROWS_WITH(state_from_listing_ic(earth_preset("arfds_oblate"), bad),
                    Catch::Contains("no pitch attitude"));
}

TEST_CASE("geodetic NED initial conditions round trip", "[physics][ic]") {
  const EarthModel e = earth_preset("wgs84");
  GeodeticInitialConditions ic;
  ic.t_s = 12;
  ic.lat_gd_deg = 52;
  ic.lon_deg = -120;
  ic.height_ft = 35000;
  ic.v_ned_ft_s = {500, -200, 30};
  ic.roll_deg = 10;
  ic.pitch_deg = 5;
  ic.yaw_deg = -70;
  const RigidBodyState x = state_from_geodetic_ic(e, ic);
  Kinematics k;
  compute_kinematics(e, x, ic.t_s, {}, nullptr, k);
  const GeodeticOutputs g = compute_geodetic(e, x, ic.t_s, k);
  CHECK(g.lat_gd_rad / kDeg == Approx(52).epsilon(1e-13));
  CHECK(g.lon_rad / kDeg == Approx(-120).epsilon(1e-13));
  CHECK(g.height_ft == Approx(35000).margin(1e-6));
  CHECK(g.v_ned_ft_s.x == Approx(500).epsilon(1e-12));
  CHECK(g.v_ned_ft_s.y == Approx(-200).epsilon(1e-12));
  CHECK(g.v_ned_ft_s.z == Approx(30).epsilon(1e-11));
  CHECK(g.roll_rad / kDeg == Approx(10).epsilon(1e-12));
  CHECK(g.pitch_rad / kDeg == Approx(5).epsilon(1e-12));
  CHECK(g.yaw_rad / kDeg == Approx(-70).epsilon(1e-12));
  // Geocentric latitude of the vehicle is below the geodetic one in the north.
  CHECK(k.lat_gc_rad < 52 * kDeg);
}

TEST_CASE("inverse of the full inertia tensor (000672-000721)", "[physics][eom]") {
  // Orbiter values (000424-000432) with made-up Ixy, Iyz to exercise every term.
  const MassProperties m = MassProperties::from(5687.4, 759000, 5765000, 5912000, 21000, 131000, -8000);
  // [I] * [I]^-1 column 1 = e1, with [I] = [[a,-d,-e],[-d,b,-f],[-e,-f,c]].
  const double a = 759000, b = 5765000, c = 5912000, d = 21000, e = 131000, f = -8000;
  const double c1 = m.deti * m.terma, c2 = m.deti * m.termb, c3 = m.deti * m.termc;
  CHECK(a * c1 - d * c2 - e * c3 == Approx(1).epsilon(1e-14));
  CHECK(-d * c1 + b * c2 - f * c3 == Approx(0).margin(1e-14));
  CHECK(-e * c1 - f * c2 + c * c3 == Approx(0).margin(1e-14));
  const double c5 = m.deti * m.termd, c6 = m.deti * m.terme, c9 = m.deti * m.termf;
  CHECK(-d * c2 + b * c5 - f * c6 == Approx(1).epsilon(1e-14));
  CHECK(-e * c3 - f * c6 + c * c9 == Approx(1).epsilon(1e-14));
  CHECK_THROWS_WITH(MassProperties::from(1, 1, 1, 1, 0, 2, 0), Catch::Contains("not positive definite"));
  CHECK_THROWS_WITH(MassProperties::from(0, 1, 1, 1, 0, 0, 0), Catch::Contains("mass must be positive"));
}

TEST_CASE("Euler equations: torque-free body with products of inertia", "[physics][eom]") {
  // Rotational kinetic energy and inertial angular momentum magnitude are conserved; the
  // angular-momentum vector is fixed in inertial space.
  arfds::test::Rk4Model m{earth_preset("arfds_oblate"),
                          MassProperties::from(10, 3, 5, 6, 0.3, 0.5, -0.2), {}, nullptr, {}};
  RigidBodyState x = state_from_listing_ic(m.earth, listing_defaults());
  x[kP] = 0.8; x[kQ] = -0.3; x[kR] = 0.5;
  auto energy_momentum = [&](const RigidBodyState& s) {
    const double p = s[kP], q = s[kQ], r = s[kR];
    const auto& mp = m.mass;
    const double h1 = mp.ixx * p - mp.ixy * q - mp.ixz * r;
    const double h2 = -mp.ixy * p + mp.iyy * q - mp.iyz * r;
    const double h3 = -mp.ixz * p - mp.iyz * q + mp.izz * r;
    return std::pair{0.5 * (p * h1 + q * h2 + r * h3), std::sqrt(h1 * h1 + h2 * h2 + h3 * h3)};
  };
  const auto [e0, h0] = energy_momentum(x);
  double t = 0;
  for (int i = 0; i < 2000; ++i, t += 0.005) m.step(t, 0.005, x);
  const auto [e1, h1] = energy_momentum(x);
  CHECK(e1 / e0 - 1 == Approx(0).margin(1e-10));
  CHECK(h1 / h0 - 1 == Approx(0).margin(1e-10));
}

// The Kepler orbit (J = 0, no atmosphere, ten orbits, RK4 at 10 s) runs through the engine:
// tests/physics/test_physics_blocks.cpp.
