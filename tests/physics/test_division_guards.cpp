// Division guards of docs/hardening.md ("Division audit"), physics side: the
// degenerate inputs give finite outputs, equal to what each guard defines.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "models/physics/eom.hpp"
#include "models/physics/viscous_interaction.hpp"

using namespace arfds;
using namespace arfds::physics;

TEST_CASE("EOM at the Euler singularity: |cos theta| floored at 1e-10 as a divisor", "[physics][guards]") {
  const EarthModel e = earth_preset("wgs84");
  RigidBodyState x{};
  x[kX] = 20902910.0 + 200000.0;  // on the equator, 200,000 ft up
  x[kVy] = 24000.0;
  x[kTheta] = std::numbers::pi / 2;  // cos = 6.1e-17 in double: below the floor
  x[kQ] = 0.01;
  x[kR] = 0.02;
  Kinematics k;
  compute_kinematics(e, x, 0.0, {}, nullptr, k);
  REQUIRE(std::fabs(k.cos_theta) < 1e-10);
  // tan = sin / 1e-10 (sin(pi/2) = 1 exactly), psi_dot = (q sin phi + r cos phi) / 1e-10.
  CHECK(k.tan_theta == k.sin_theta / 1e-10);
  const double qs_rc = k.q_rel * k.sin_phi + k.r_rel * k.cos_phi;
  CHECK(k.psi_dot == qs_rc / 1e-10);
  CHECK(std::isfinite(k.phi_dot));
  // Away from it the guard is the identity: tan is sin/cos (sin and cos from the batched
  // trigonometry, engine/kernel/batch_math.hpp, a few ulp from libm's).
  x[kTheta] = 0.3;
  compute_kinematics(e, x, 0.0, {}, nullptr, k);
  CHECK(k.tan_theta == k.sin_theta / k.cos_theta);
  CHECK(k.tan_theta == Approx(std::tan(0.3)).epsilon(1e-15));
}

TEST_CASE("EOM over a pole: cos(latitude) floored at 1e-10 as a divisor", "[physics][guards]") {
  const EarthModel e = earth_preset("wgs84");
  RigidBodyState x{};
  x[kZ] = 20902910.0 + 200000.0;  // over the north pole
  x[kVx] = 24000.0;
  x[kVy] = 100.0;
  Kinematics k;
  compute_kinematics(e, x, 0.0, {}, nullptr, k);
  CHECK(std::fabs(std::cos(k.lat_gc_rad)) < 1e-10);
  CHECK(std::isfinite(k.lon_rate_inertial_rad_s));
  CHECK(std::isfinite(k.psi_dot));
  CHECK(std::isfinite(k.phi_dot));
  CHECK(k.lon_rate_inertial_rad_s == k.v_rg_ft_s.y / k.radius_ft / 1e-10 + e.omega_rad_s);
}

TEST_CASE("viscous interaction with Re = 0, q-bar = 0 or V = 0 adds nothing", "[physics][guards]") {
  const ViscousConstants c;
  ViscousInputs in;
  in.mach = 20.0;
  in.v_fps = 20000.0;
  in.rho_slugft3 = 1e-7;
  in.t_amb_degR = 400.0;
  in.reynolds = 0.0;  // mu = 0 in the block, or no atmosphere
  in.sin_alpha = std::sin(0.7);
  in.cos_alpha = std::cos(0.7);
  in.ccl = 0.8;
  in.ccd = 0.8;
  auto r = viscous_interaction(c, in, false);
  CHECK(r.clv == 0.0);
  CHECK(r.cdv == 0.0);
  CHECK(r.cmv == 0.0);
  CHECK(std::isfinite(r.vbar));
  in.reynolds = 1e5;
  in.rho_slugft3 = 0.0;  // above the atmosphere: no heating, no increments
  r = viscous_interaction(c, in, false);
  CHECK(r.clv == 0.0);
  CHECK(r.cdv == 0.0);
  in.rho_slugft3 = 1e-7;
  in.v_fps = 0.0;
  r = viscous_interaction(c, in, false);
  CHECK(r.cdv == 0.0);
  CHECK(std::isfinite(r.tw_degR));
}
