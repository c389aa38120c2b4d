// The physics blocks in a diagram run by the engine: rigid_body_6dof must follow the
// same trajectory as the core driven by the test-local RK4, and atmosphere_1962 /
// air_data must give the core's values at the block's altitude.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "models/physics/earth.hpp"
#include "engine/kernel/simulation.hpp"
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

namespace {
// A rigid body with no loads, started in the NESC convention (initial_conditions: geodetic_ned).
const char* kFreeBody = R"(
diagram: free_body
blocks:
  - {name: zero, type: constant, params: {value: 0.0}}
  - name: rb
    type: rigid_body_6dof
    inputs: {Fx_lbf: zero, Fy_lbf: zero, Fz_lbf: zero, L_ftlbf: zero, M_ftlbf: zero, N_ftlbf: zero}
    params: {initial_conditions: geodetic_ned, earth: EARTH,
             WEIGHT: 182986.0, EX: 759000.0, EY: 5765000.0, EZ: 5912000.0, EXZ: 131000.0}
)";
std::shared_ptr<const Diagram> free_body(const std::string& earth) {
  std::string y = kFreeBody;
  y.replace(y.find("EARTH"), 5, earth);
  return Diagram::load_string(y, "free_body");
}
}  // namespace

TEST_CASE("rigid_body_6dof initial_conditions: geodetic_ned", "[physics][blocks]") {
  // The block's geodetic outputs give back the NESC-convention initial state (CASES.md 2.3).
  Simulation sim(free_body("wgs84"));
  sim.options().scheme = Scheme::RK4;
  sim.options().steps_per_second = 100.0;
  const std::array<std::pair<const char*, double>, 12> ic{{
      {"ic_lat_gd_deg", 37.5}, {"ic_lon_deg", -122.25}, {"ic_height_ft", 30000.0},
      {"ic_vn_ft_s", 120.0}, {"ic_ve_ft_s", -45.0}, {"ic_vd_ft_s", 12.5},
      {"ic_roll_deg", 10.0}, {"ic_pitch_deg", -20.0}, {"ic_yaw_deg", 135.0},
      {"ic_p_deg_s", 1.0}, {"ic_q_deg_s", -2.0}, {"ic_r_deg_s", 3.0}}};
  for (const auto& [k, v] : ic) sim.set_param(std::string("rb.") + k, v);
  sim.start();
  sim.evaluate();
  CHECK(sim.signal("rb.lat_gd_deg") == Approx(37.5).margin(1e-10));
  CHECK(sim.signal("rb.lon_deg") == Approx(-122.25).margin(1e-10));
  CHECK(sim.signal("rb.height_gd_ft") == Approx(30000.0).margin(1e-6));
  CHECK(sim.signal("rb.vn_ft_s") == Approx(120.0).margin(1e-9));
  CHECK(sim.signal("rb.ve_ft_s") == Approx(-45.0).margin(1e-9));
  CHECK(sim.signal("rb.vd_ft_s") == Approx(12.5).margin(1e-9));
  CHECK(sim.signal("rb.roll_ned_deg") == Approx(10.0).margin(1e-10));
  CHECK(sim.signal("rb.pitch_ned_deg") == Approx(-20.0).margin(1e-10));
  CHECK(sim.signal("rb.yaw_ned_deg") == Approx(135.0).margin(1e-10));
  CHECK(sim.signal("rb.p_deg_s") == Approx(1.0).margin(1e-12));
  CHECK(sim.signal("rb.q_deg_s") == Approx(-2.0).margin(1e-12));
  CHECK(sim.signal("rb.r_deg_s") == Approx(3.0).margin(1e-12));
  // The listing's entries are not parameters of this convention, and vice versa.
  const auto d = free_body("wgs84");
  CHECK_FALSE(d->find_param("rb.HAIC").has_value());
  CHECK_FALSE(d->find_param("rb.PDGIC").has_value());
  CHECK(d->find_param("rb.WXRG").has_value());  // the wind and TIC stay
  CHECK(d->find_param("rb.TIC").has_value());
  std::string bad = kFreeBody;
  bad.replace(bad.find("geodetic_ned"), 12, "geodetic");
  bad.replace(bad.find("EARTH"), 5, "wgs84");
  CHECK_THROWS_AS(Diagram::load_string(bad, "bad"), LoadError);
}

TEST_CASE("constant_drag: -CD qbar S along the velocity", "[physics][blocks]") {
  const char* yaml = R"(
diagram: drag
inputs: [qbar, u, v, w]
blocks:
  - name: d
    type: constant_drag
    inputs: {qbar_lbf_ft2: qbar, u_ft_s: u, v_ft_s: v, w_ft_s: w}
    params: {CD: 0.1, S_ft2: 0.1963495}
)";
  Simulation sim(Diagram::load_string(yaml, "drag"));
  sim.start();
  sim.set_input(*sim.diagram().find_signal("qbar"), 100.0);
  sim.set_input(*sim.diagram().find_signal("u"), 3.0);
  sim.set_input(*sim.diagram().find_signal("v"), 0.0);
  sim.set_input(*sim.diagram().find_signal("w"), -4.0);
  sim.evaluate();
  const double drag = 0.1 * 100.0 * 0.1963495;  // by hand: CD qbar S
  CHECK(sim.signal("d.D_lbf") == Approx(drag).epsilon(1e-15));
  CHECK(sim.signal("d.Fx_lbf") == Approx(-drag * 3.0 / 5.0).epsilon(1e-15));
  CHECK(sim.signal("d.Fy_lbf") == 0.0);
  CHECK(sim.signal("d.Fz_lbf") == Approx(drag * 4.0 / 5.0).epsilon(1e-15));
  // At rest: no direction, no force (and no NaN).
  Simulation rest(Diagram::load_string(yaml, "drag"));
  rest.start();
  rest.evaluate();
  CHECK(rest.signal("d.Fx_lbf") == 0.0);
  CHECK(rest.signal("d.Fz_lbf") == 0.0);
}

TEST_CASE("Keplerian orbit in the engine, J = 0, no atmosphere: energy and angular momentum",
          "[physics][blocks][eom]") {
  // rigid_body_6dof with no loads over the NESC round non-rotating Earth (J = 0,
  // inverse-square gravitation), run by the engine's RK4 at 10 s (~650 steps per orbit, a
  // usual choice for orbit propagation) for ten orbits. An eccentric orbit, e = 0.1, perigee
  // 1.2e6 ft up, in a plane inclined 0.3 rad; period ~6 400 s.
  Simulation sim(free_body("nesc_round_nonrotating"));
  const physics::EarthModel e = physics::earth_preset("nesc_round_nonrotating");
  const double mu = e.mu_ft3_s2, lat = 0.3;
  const double rp = e.equatorial_radius_ft + 1.2e6, ecc = 0.1;
  const double a = rp / (1 - ecc);
  const double vp = std::sqrt(mu * (1 + ecc) / rp);
  const double period = 2 * std::numbers::pi * std::sqrt(a * a * a / mu);
  const double dt = 10.0;
  sim.options().scheme = Scheme::RK4;
  sim.options().steps_per_second = 1.0 / dt;
  sim.set_param("rb.ic_lat_gd_deg", lat * 180.0 / std::numbers::pi);  // geodetic = geocentric on a sphere
  sim.set_param("rb.ic_height_ft", 1.2e6);
  sim.set_param("rb.ic_ve_ft_s", vp);  // perigee: horizontal, due east (no Earth rotation)
  sim.set_param("rb.ic_pitch_deg", 5.7);
  sim.set_param("rb.ic_q_deg_s", 0.01);
  sim.start();
  sim.evaluate();
  auto invariants = [&] {
    const double x = sim.signal("rb.x_ft"), y = sim.signal("rb.y_ft"), z = sim.signal("rb.z_ft");
    const double vx = sim.signal("rb.vx_ft_s"), vy = sim.signal("rb.vy_ft_s"), vz = sim.signal("rb.vz_ft_s");
    const double r = std::sqrt(x * x + y * y + z * z);
    return std::array<double, 4>{0.5 * (vx * vx + vy * vy + vz * vz) - mu / r,
                                 y * vz - z * vy, z * vx - x * vz, x * vy - y * vx};
  };
  const auto i0 = invariants();
  CHECK(std::sqrt(sim.signal("rb.x_ft") * sim.signal("rb.x_ft") + sim.signal("rb.z_ft") * sim.signal("rb.z_ft")) ==
        Approx(rp).epsilon(1e-12));
  const double h0 = std::sqrt(i0[1] * i0[1] + i0[2] * i0[2] + i0[3] * i0[3]);
  const auto n = static_cast<std::int64_t>(std::ceil(10 * period / dt));
  double max_de = 0, max_dh = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    sim.step();
    sim.evaluate();
    const auto iv = invariants();
    max_de = std::max(max_de, std::abs(iv[0] / i0[0] - 1));
    const double dh = std::sqrt(std::pow(iv[1] - i0[1], 2) + std::pow(iv[2] - i0[2], 2) +
                                std::pow(iv[3] - i0[3], 2));
    max_dh = std::max(max_dh, dh / h0);
  }
  std::printf("Kepler orbit (engine), 10 orbits (%.0f s) RK4 dt=%.1f s: max |dE/E| = %.2e, max |dh|/|h| = %.2e\n",
              10 * period, dt, max_de, max_dh);
  CHECK(sim.time() >= 10 * period);
  CHECK(max_de < 1e-9);
  CHECK(max_dh < 1e-9);
}

TEST_CASE("rigid_body_6dof geodetic_outputs: false drops the geodetic set, nothing else", "[physics][blocks]") {
  const std::string body = R"(
diagram: rb_geo
inputs: [fx, fy, fz, ml, mm, mn]
blocks:
  - name: rb
    type: rigid_body_6dof
    inputs: {Fx_lbf: fx, Fy_lbf: fy, Fz_lbf: fz, L_ftlbf: ml, M_ftlbf: mm, N_ftlbf: mn}
    params: {WEIGHT: 182986.0, EX: 759000.0, EY: 5765000.0, EZ: 5912000.0, EXZ: 131000.0GEO}
)";
  auto with = [&](const std::string& geo) {
    std::string y = body;
    y.replace(y.find("GEO"), 3, geo);
    return Diagram::load_string(y, "rb_geo");
  };
  auto full = with(""), lean = with(", geodetic_outputs: false");
  CHECK(full->find_signal("rb.lat_gd_deg"));
  CHECK_FALSE(lean->find_signal("rb.lat_gd_deg"));
  CHECK_FALSE(lean->find_signal("rb.ecef_z_ft"));
  REQUIRE(lean->find_signal("rb.lat_rate_rad_s"));  // the two after the set stay
  // A pitching moment and a side force: the states move, and both runs move the same.
  Simulation a(full), b(lean);
  for (Simulation* s : {&a, &b}) {
    s->options().steps_per_second = 25.0;
    s->set_input(*s->diagram().find_signal("mm"), 2.0e5);
    s->set_input(*s->diagram().find_signal("fy"), 3.0e3);
    s->start();
    s->run_until(10.0);
  }
  for (const char* n : {"rb.alpha_deg", "rb.beta_deg", "rb.altitude_ft", "rb.lat_rate_rad_s",
                        "rb.q_rad_s", "rb.x_ft", "rb.VR_ft_s"})
    CHECK(a.signal(n) == b.signal(n));
  CHECK(a.signal("rb.q_rad_s") != 0.0);
  CHECK_THROWS_WITH(with(", geodetic_outputs: maybe"), Catch::Contains("geodetic_outputs"));
}

TEST_CASE("rigid_body_6dof earth_file: the earth model read from a YAML file", "[physics][blocks]") {
  // A file naming the round NESC Earth flies the free body exactly as the preset does; a
  // file adding J2 gives the gravitation of the textbook J2 expansion in polar form (an
  // independent form of the block's Cartesian one); a missing file, or a YAML mistake in
  // one, is a load error naming the block and the file.
  const auto dir = std::filesystem::temp_directory_path() / "arfds_earth_file_test";
  std::filesystem::create_directories(dir);
  auto write = [&](const char* name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const double j2 = 1.0826e-3;
  const std::string same = write("same.yaml", "preset: nesc_round_nonrotating\n");
  const std::string with_j2 = write("j2.yaml", "preset: nesc_round_nonrotating\nj2: 1.0826e-3\n");
  const std::string broken = write("broken.yaml", "preset: nesc_round_nonrotating\nj2: [1.0]]\n");
  auto body = [](const std::string& earth_params) {  // earth_params replaces `earth: EARTH`
    std::string y = kFreeBody;
    y.replace(y.find("earth: EARTH"), 12, earth_params);
    return Diagram::load_string(y, "free_body");
  };
  auto fly = [&](const std::string& earth_params, double t_end) {
    Simulation sim(body(earth_params));
    sim.options().steps_per_second = 50.0;
    sim.set_param("rb.ic_lat_gd_deg", 30.0);
    sim.set_param("rb.ic_height_ft", 300000.0);
    sim.set_param("rb.ic_ve_ft_s", 20000.0);
    sim.start();
    if (t_end > 0) sim.run_until(t_end);
    sim.evaluate();
    return std::array<double, 3>{sim.signal("rb.altitude_ft"), sim.signal("rb.lat_gc_deg"),
                                 sim.signal("rb.gravity_ft_s2")};
  };
  CHECK(fly("earth_file: " + same, 20.0) == fly("earth: nesc_round_nonrotating", 20.0));
  // At the start: r = R + h, geocentric latitude 30 deg (the sphere's geodetic latitude).
  const double mu = 1.407644175720511e16, re = 20902254.5305, r = re + 300000.0;
  const double s = 0.5, c = std::sqrt(0.75), k = j2 * (re / r) * (re / r);
  const double g_r = mu / (r * r) * (1.0 - 1.5 * k * (3.0 * s * s - 1.0));
  const double g_lat = 3.0 * mu / (r * r) * k * s * c;
  CHECK(fly("earth: nesc_round_nonrotating", 0.0)[2] == Approx(mu / (r * r)).epsilon(1e-12));
  CHECK(fly("earth_file: " + with_j2, 0.0)[2] == Approx(std::hypot(g_r, g_lat)).epsilon(1e-12));
  CHECK_THROWS_WITH(body("earth_file: " + broken),
                    Catch::Contains("block 'rb'") && Catch::Contains("broken.yaml:2:"));
  CHECK_THROWS_WITH(body("earth_file: " + (dir / "none.yaml").string()),
                    Catch::Contains("block 'rb'") && Catch::Contains("none.yaml"));
  std::filesystem::remove_all(dir);
}
