// The physics blocks in a diagram run by the engine: rigid_body_6dof must follow the
// same trajectory as the core driven by the test-local RK4, and atmosphere_1962 /
// air_data must give the core's values at the block's altitude.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/diagram.hpp"
#include "engine/simulation.hpp"
#include "models/physics/atmosphere.hpp"
#include "models/physics/initial_conditions.hpp"
#include "rk4_driver.hpp"

using namespace arfds;

TEST_CASE("rigid_body_6dof + atmosphere_1962 + air_data in the engine", "[physics][blocks]") {
  const char* yaml = R"(
diagram: physics_blocks
inputs: [fx, fy, fz, ml, mm, mn]
blocks:
  - name: rb
    type: rigid_body_6dof
    inputs: {Fx_lbf: fx, Fy_lbf: fy, Fz_lbf: fz, L_ftlbf: ml, M_ftlbf: mm, N_ftlbf: mn}
    params: {WEIGHT: 182986.0, EX: 759000.0, EY: 5765000.0, EZ: 5912000.0, EXZ: 131000.0,
             earth: arfds_oblate, WYRG: 50.0}
  - name: atm
    type: atmosphere_1962
    inputs: {altitude_ft: rb.altitude_ft}
  - name: air
    type: air_data
    inputs: {V_ft_s: rb.V_ft_s, rho_slug_ft3: atm.rho_slug_ft3, a_ft_s: atm.a_ft_s, mu_slug_ft_s: atm.mu_slug_ft_s}
    params: {RNREF: 110.7}
)";
  auto d = Diagram::load_string(yaml, "physics_blocks");
  Simulation sim(d);
  sim.options().scheme = Scheme::RK4;
  sim.options().steps_per_second = 25.0;
  sim.set_param("rb.PDGIC", 0.5);
  sim.start();
  sim.evaluate();
  CHECK(sim.signal("rb.altitude_ft") == Approx(400000.0).margin(1e-6));
  CHECK(sim.signal("rb.alpha_deg") == Approx(34.25).margin(1e-10));
  CHECK(sim.signal("rb.gamma_deg") == Approx(-0.84).margin(1e-10));
  CHECK(sim.signal("rb.p_deg_s") == Approx(0.5).margin(1e-12));
  sim.run_until(20.0);

  // The same run with the core and the test-local RK4.
  physics::ListingInitialConditions ic;
  ic.altitude_ft = 400000; ic.lat_gc_deg = 47.84; ic.lon_deg = 17.2; ic.v_relative_ft_s = 26046;
  ic.gamma_deg = -0.84; ic.psi_e_deg = 336.72; ic.alpha_deg = 34.25; ic.phi_deg = -15;
  ic.p_deg_s = 0.5; ic.wind_rg_ft_s = {0, 50, 0};
  test::Rk4Model m{physics::earth_preset("arfds_oblate"),
                   physics::MassProperties::from(182986.0 / 32.174, 759000, 5765000, 5912000, 0, 131000, 0),
                   {0, 50, 0}, nullptr, {}};
  physics::RigidBodyState x = physics::state_from_listing_ic(m.earth, ic);
  for (int i = 0; i < 500; ++i) m.step(i * 0.04, 0.04, x);
  physics::Kinematics k;
  physics::compute_kinematics(m.earth, x, 20.0, {0, 50, 0}, nullptr, k);
  CHECK(sim.time() == Approx(20.0));
  CHECK(sim.signal("rb.altitude_ft") == Approx(k.altitude_ft).epsilon(1e-9));
  CHECK(sim.signal("rb.phi_rad") == Approx(x[physics::kPhi]).epsilon(1e-9));
  CHECK(sim.signal("rb.alpha_rad") == Approx(k.alpha_rad).epsilon(1e-9));
  const auto atm = physics::us1962_english(sim.signal("rb.altitude_ft"));
  CHECK(sim.signal("atm.rho_slug_ft3") == Approx(atm.density_slug_ft3).epsilon(1e-14));
  CHECK(sim.signal("air.qbar_lbf_ft2") ==
        Approx(0.5 * atm.density_slug_ft3 * std::pow(sim.signal("rb.V_ft_s"), 2)).epsilon(1e-14));
}
