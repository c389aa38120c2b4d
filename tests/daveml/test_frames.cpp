// local_frame_kinematics on the tumbling brick over the rotating WGS-84 Earth (the brick
// vehicle's scenario, NESC Atmos_02): the body rates relative to the local geodetic frame
// that the block forms from the inertial rates (minus the Earth's rotation and the local
// frame's transport rate) equal the rates implied by NASA's own Euler-angle history
// (Atmos_02 sim_05, central differences of roll, pitch, yaw through the 3-2-1 kinematic
// equations); the body rates relative to the Earth differ from the inertial ones by the
// Earth's rate in body axes; the geodetic flight-path angle is asin(hdot / |v|) of NASA's
// altitude rate and velocity.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "../physics/csv_reader.hpp"
#include "daveml_test_util.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/host/scenario_host.hpp"
#include "engine/kernel/simulation.hpp"

namespace fs = std::filesystem;

TEST_CASE("Earth-relative and local-frame body rates against NASA's Euler-angle rates (Atmos_02)", "[daveml][frames]") {
  const fs::path out = fs::temp_directory_path() / ("arfds_frames_" + std::to_string(::getpid()));
  fs::remove_all(out);
  arfds::ScenarioOptions o;
  o.out_dir = out;
  o.quiet = true;
  const auto r = arfds::run_scenario(fs::path(ARFDS_SOURCE_DIR) / "scenarios/brick.lua", o);
  INFO(r.error);
  REQUIRE(r.exit_code == 0);
  const auto ours = arfds::test::read_csv((out / "brick_tumble/record.csv").string());
  const std::string nesc = fs::path(arfds::test::daveml_dir()).parent_path().string() + "/nesc";
  const auto ref = arfds::test::read_csv(nesc + "/Atmos_02_TumblingBrickNoDamping/Atmos_02_sim_05.csv");
  const int cr = ref.column("eulerAngle_deg_Roll"), cp = ref.column("eulerAngle_deg_Pitch"), cy = ref.column("eulerAngle_deg_Yaw");
  const int ct = ref.column("time"), chd = ref.column("altitudeRateWrtMsl_ft_min");
  const int cvn = ref.column("feVelocity_ft_s_X"), cve = ref.column("feVelocity_ft_s_Y"), cvd = ref.column("feVelocity_ft_s_Z");
  const int op = ours.column("p_n_rad_s"), oq = ours.column("q_n_rad_s"), orr = ours.column("r_n_rad_s");
  const int ope = ours.column("p_e_rad_s"), oqe = ours.column("q_e_rad_s"), ore = ours.column("r_e_rad_s");
  const int oi = ours.column("bodyAngularRateWrtEi_deg_s_Roll"), og = ours.column("gamma_gd_deg");
  const int oroll = ours.column("eulerAngle_deg_Roll"), opitch = ours.column("eulerAngle_deg_Pitch");
  const int oyaw = ours.column("eulerAngle_deg_Yaw"), olat = ours.column("latitude_deg");
  REQUIRE(ref.rows.size() > 2900);
  REQUIRE(ours.rows.size() >= ref.rows.size());
  const double d2r = M_PI / 180.0;
  auto unwrap = [](double d) { return d > 180 ? d - 360 : d < -180 ? d + 360 : d; };
  double worst_n = 0, worst_i = 0, worst_e = 0, worst_g = 0;
  int compared = 0;
  for (std::size_t i = 2; i + 2 < ref.rows.size(); ++i) {
    const auto &a2 = ref.rows[i - 2], &a = ref.rows[i - 1], &b = ref.rows[i], &c = ref.rows[i + 1], &c2 = ref.rows[i + 2];
    const double h = (c2[ct] - a2[ct]) / 4.0;
    const double th = b[cp] * d2r, ph = b[cr] * d2r;
    if (std::cos(th) < 0.5) continue;  // near the Euler singularity the differences are ill-conditioned
    // Fourth-order central difference (the 2-point one's error, ~h^2 w^3 / 6, is as large as
    // the Earth's rate here).
    auto rate = [&](int col) {
      return (-unwrap(c2[col] - b[col]) + 8 * unwrap(c[col] - b[col]) - 8 * unwrap(a[col] - b[col]) + unwrap(a2[col] - b[col])) *
             d2r / (12 * h);
    };
    const double phd = rate(cr), thd = rate(cp), psd = rate(cy);
    const double p = phd - psd * std::sin(th);
    const double q = thd * std::cos(ph) + psd * std::sin(ph) * std::cos(th);
    const double rr = -thd * std::sin(ph) + psd * std::cos(ph) * std::cos(th);
    const auto& u = ours.rows[i];
    worst_n = std::max({worst_n, std::fabs(u[op] - p), std::fabs(u[oq] - q), std::fabs(u[orr] - rr)});
    worst_i = std::max(worst_i, std::fabs(u[oi] * d2r - p));  // the inertial rate, nothing subtracted
    // Earth-relative = inertial - C_bn (Omega cos lat, 0, -Omega sin lat): first row of C_bn.
    const double W = 7.292115e-5, lat = u[olat] * d2r;
    const double t2 = u[opitch] * d2r, p2 = u[oroll] * d2r, s2 = u[oyaw] * d2r;
    const double c11 = std::cos(t2) * std::cos(s2), c13 = -std::sin(t2);
    const double pe = u[oi] * d2r - (c11 * W * std::cos(lat) + c13 * (-W * std::sin(lat)));
    (void)p2;
    worst_e = std::max(worst_e, std::fabs(u[ope] - pe));
    const double v = std::sqrt(b[cvn] * b[cvn] + b[cve] * b[cve] + b[cvd] * b[cvd]);
    if (v > 50.0) worst_g = std::max(worst_g, std::fabs(u[og] - std::asin(b[chd] / 60.0 / v) / d2r));
    CHECK(std::isfinite(u[oqe] + u[ore]));
    ++compared;
  }
  std::printf("frames: %d rows; worst |w_b/n - Euler-rate w_b/n| = %.3g rad/s, |p_e - (p - C_bn w_ei)| = %.3g rad/s, "
              "|gamma - asin(hdot/v)| = %.3g deg; inertial p against it: %.3g rad/s\n", compared, worst_n, worst_e, worst_g, worst_i);
  // Geocentric flight-path angle: the angle of the Earth-relative velocity (here from fourth-
  // order differences of our own ECEF positions) above the plane normal to the radius.
  const int gx = ours.column("gePosition_ft_X"), gy = ours.column("gePosition_ft_Y"), gz = ours.column("gePosition_ft_Z");
  const int ogc = ours.column("gamma_gc_deg");
  double worst_gc = 0;
  for (std::size_t i = 2; i + 2 < ours.rows.size(); ++i) {
    const auto &a2 = ours.rows[i - 2], &a = ours.rows[i - 1], &b = ours.rows[i], &c = ours.rows[i + 1], &c2 = ours.rows[i + 2];
    const double h = 0.01;
    double v[3], rr[3];
    const int cols[3] = {gx, gy, gz};
    for (int k = 0; k < 3; ++k) {
      v[k] = (-c2[cols[k]] + 8 * c[cols[k]] - 8 * a[cols[k]] + a2[cols[k]]) / (12 * h);
      rr[k] = b[cols[k]];
    }
    const double rn = std::sqrt(rr[0] * rr[0] + rr[1] * rr[1] + rr[2] * rr[2]);
    const double radial = (v[0] * rr[0] + v[1] * rr[1] + v[2] * rr[2]) / rn;
    double hz[3];
    for (int k = 0; k < 3; ++k) hz[k] = v[k] - radial * rr[k] / rn;
    const double speed_h = std::sqrt(hz[0] * hz[0] + hz[1] * hz[1] + hz[2] * hz[2]);
    if (std::sqrt(radial * radial + speed_h * speed_h) < 50.0) continue;
    worst_gc = std::max(worst_gc, std::fabs(b[ogc] - std::atan2(radial, speed_h) / d2r));
  }
  std::printf("frames: |gamma_gc - angle of d(ECEF)/dt above the local horizontal| = %.3g deg\n", worst_gc);
  CHECK(worst_gc < 1e-4);
  CHECK(compared > 1000);
  // The rates are ~0.6 rad/s; the Earth's rate, 7.3e-5 rad/s, is what separates w_b/n from
  // w_b/i here: the inertial rate misses by about that, the block's by a fifth of it.
  CHECK(worst_n < 3e-5);
  CHECK(worst_i > 5e-5);
  CHECK(worst_e < 1e-12);
  CHECK(worst_g < 1e-3);
  fs::remove_all(out);
}

TEST_CASE("geocentric against geodetic flight-path angle at 45 deg latitude", "[daveml][frames]") {
  // Straight up along the ellipsoid normal at 45 deg N, sea level: geodetic gamma 90 deg;
  // the radius is tilted from the normal by lat_gd - lat_gc, with tan(lat_gc) =
  // (1 - e^2) tan(lat_gd) at h = 0 (0.1924 deg, the textbook 11.5 arcmin), so the geocentric
  // gamma is 90 deg less that, heading north (the normal leans poleward of the radius).
  const auto d = arfds::Diagram::load_string(R"Y(diagram: t
blocks:
  - {name: z, type: constant, params: {value: 0}}
  - {name: lat, type: constant, params: {value: 45}}
  - {name: up, type: constant, params: {value: -100}}
  - {name: f, type: local_frame_kinematics, inputs: {p_rad_s: z, q_rad_s: z, r_rad_s: z, lat_gd_deg: lat, lon_deg: z,
     height_ft: z, vn_ft_s: z, ve_ft_s: z, vd_ft_s: up, roll_deg: z, pitch_deg: z, yaw_deg: z}}
)Y");
  arfds::Simulation s(d);
  s.evaluate();
  const double f = 1 / 298.257223563, e2 = f * (2 - f);
  const double delta = 45.0 - std::atan((1 - e2) * std::tan(M_PI / 4)) * 180 / M_PI;
  CHECK(delta == Approx(0.1924).margin(1e-4));
  CHECK(s.signal("f.gamma_gd_deg") == Approx(90.0).margin(1e-12));
  CHECK(s.signal("f.lat_gc_deg") == Approx(45.0 - delta).margin(1e-10));
  CHECK(s.signal("f.gamma_gc_deg") == Approx(90.0 - delta).margin(1e-10));
  CHECK(s.signal("f.chi_gc_deg") == Approx(0.0).margin(1e-10));
  // The local frame's rotation at rest is the Earth's: (Omega cos lat, 0, -Omega sin lat).
  CHECK(s.signal("f.wni_n_rad_s") == Approx(7.292115e-5 * std::cos(M_PI / 4)).epsilon(1e-12));
  CHECK(s.signal("f.wni_d_rad_s") == Approx(-7.292115e-5 * std::sin(M_PI / 4)).epsilon(1e-12));
}
