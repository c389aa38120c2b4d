// NESC atmospheric check cases 1, 2, 4, 6 reproduced with the physics core and a
// test-local RK4 driver, written in the NASA CSV layout and judged by the NESC tool
// (/work/shared/reference/nesc/compare.py): every compared quantity must stay within the
// spread of the NASA tools over the whole run.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "models/physics/atmosphere.hpp"
#include "models/physics/initial_conditions.hpp"
#include "rk4_driver.hpp"

using namespace arfds::physics;
namespace fs = std::filesystem;

namespace {

constexpr double kRtd = 180.0 / std::numbers::pi;

struct Case {
  std::string name, reference;
  EarthModel earth;
  MassProperties mass;
  double area_ft2 = 0, cd = 0;
  GeodeticInitialConditions ic;
  double duration_s = 0, step_s = 0, log_every_s = 0;
};

Case load_case(const std::string& file) {
  const YAML::Node n = YAML::LoadFile(file);
  Case c;
  c.name = n["case"].as<std::string>();
  c.reference = std::string(ARFDS_SHARED_DIR) + "/reference/" +
                n["reference_dir"].as<std::string>() + "/" + n["reference"].as<std::string>();
  c.earth = earth_from_yaml(n["earth"], file);
  const YAML::Node v = n["vehicle"], in = v["inertia_slug_ft2"];
  c.mass = MassProperties::from(v["mass_slug"].as<double>(), in["ixx"].as<double>(),
                                in["iyy"].as<double>(), in["izz"].as<double>(),
                                in["ixy"].as<double>(), in["ixz"].as<double>(),
                                in["iyz"].as<double>());
  c.area_ft2 = v["reference_area_ft2"].as<double>();
  c.cd = v["drag_coefficient"].as<double>();
  const YAML::Node i = n["initial"];
  c.ic.lat_gd_deg = i["lat_gd_deg"].as<double>();
  c.ic.lon_deg = i["lon_deg"].as<double>();
  c.ic.height_ft = i["height_ft"].as<double>();
  const auto vned = i["v_ned_ft_s"].as<std::vector<double>>();
  c.ic.v_ned_ft_s = {vned.at(0), vned.at(1), vned.at(2)};
  c.ic.roll_deg = i["roll_deg"].as<double>();
  c.ic.pitch_deg = i["pitch_deg"].as<double>();
  c.ic.yaw_deg = i["yaw_deg"].as<double>();
  c.ic.p_deg_s = i["p_deg_s"].as<double>();
  c.ic.q_deg_s = i["q_deg_s"].as<double>();
  c.ic.r_deg_s = i["r_deg_s"].as<double>();
  const YAML::Node r = n["run"];
  c.duration_s = r["duration_s"].as<double>();
  c.step_s = r["step_s"].as<double>();
  c.log_every_s = r["log_every_s"].as<double>();
  return c;
}

// Drag-only sphere/brick aerodynamics at the geodetic height (the NESC tools' altitude).
struct Aero {
  AtmosphereEnglish atm;
  double qbar = 0;
  BodyLoads loads;
};
Aero aero(const Case& c, const RigidBodyState& x, double t, const Kinematics& k) {
  Aero a;
  const GeodeticOutputs g = compute_geodetic(c.earth, x, t, k);
  a.atm = us1962_english(g.height_ft);
  const double v = k.airspeed_ft_s;
  a.qbar = 0.5 * a.atm.density_slug_ft3 * v * v;
  if (v > 0 && c.cd != 0) {
    const double d = a.qbar * c.area_ft2 * c.cd / v;
    a.loads.fx_lbf = -d * k.v_air_body_ft_s.x;
    a.loads.fy_lbf = -d * k.v_air_body_ft_s.y;
    a.loads.fz_lbf = -d * k.v_air_body_ft_s.z;
  }
  return a;
}

std::string run_case(const Case& c, const fs::path& out) {
  arfds::test::Rk4Model m{c.earth, c.mass, {}, nullptr,
                          [&c](double t, const RigidBodyState& x, const Kinematics& k) {
                            return aero(c, x, t, k).loads;
                          }};
  RigidBodyState x = state_from_geodetic_ic(c.earth, c.ic);
  std::ofstream f(out);
  f << "time,eiPosition_ft_X,eiPosition_ft_Y,eiPosition_ft_Z,gePosition_ft_X,gePosition_ft_Y,"
       "gePosition_ft_Z,eiVelocity_ft_s_X,eiVelocity_ft_s_Y,eiVelocity_ft_s_Z,"
       "feVelocity_ft_s_X,feVelocity_ft_s_Y,feVelocity_ft_s_Z,altitudeMsl_ft,longitude_deg,"
       "latitude_deg,localGravity_ft_s2,eulerAngle_deg_Yaw,eulerAngle_deg_Pitch,"
       "eulerAngle_deg_Roll,bodyAngularRateWrtEi_deg_s_Roll,bodyAngularRateWrtEi_deg_s_Pitch,"
       "bodyAngularRateWrtEi_deg_s_Yaw,altitudeRateWrtMsl_ft_min,speedOfSound_ft_s,"
       "airDensity_slug_ft3,ambientPressure_lbf_ft2,ambientTemperature_dgR,"
       "aero_bodyForce_lbf_X,aero_bodyForce_lbf_Y,aero_bodyForce_lbf_Z,"
       "aero_bodyMoment_ftlbf_L,aero_bodyMoment_ftlbf_M,aero_bodyMoment_ftlbf_N,mach,"
       "dynamicPressure_lbf_ft2,trueAirspeed_nmi_h\n";
  const long n = std::lround(c.duration_s / c.step_s);
  const long every = std::lround(c.log_every_s / c.step_s);
  char buf[2048];
  for (long i = 0; i <= n; ++i) {
    const double t = i * c.step_s;
    if (i % every == 0) {
      Kinematics k;
      compute_kinematics(c.earth, x, t, {}, nullptr, k);
      const GeodeticOutputs g = compute_geodetic(c.earth, x, t, k);
      const Aero a = aero(c, x, t, k);
      std::snprintf(buf, sizeof buf,
                    "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                    "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                    "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,0,0,0,%.17g,%.17g,%.17g\n",
                    t, x[kX], x[kY], x[kZ], g.ecef_ft.x, g.ecef_ft.y, g.ecef_ft.z, x[kVx], x[kVy],
                    x[kVz], g.v_ned_ft_s.x, g.v_ned_ft_s.y, g.v_ned_ft_s.z, g.height_ft,
                    g.lon_rad * kRtd, g.lat_gd_rad * kRtd, g.gravity_magnitude_ft_s2,
                    g.yaw_rad * kRtd, g.pitch_rad * kRtd, g.roll_rad * kRtd, x[kP] * kRtd,
                    x[kQ] * kRtd, x[kR] * kRtd, -g.v_ned_ft_s.z * 60.0,
                    a.atm.speed_of_sound_ft_s, a.atm.density_slug_ft3, a.atm.pressure_lbf_ft2,
                    a.atm.temperature_R, a.loads.fx_lbf, a.loads.fy_lbf, a.loads.fz_lbf,
                    k.airspeed_ft_s / a.atm.speed_of_sound_ft_s, a.qbar,
                    k.airspeed_ft_s * 0.3048 * 3600.0 / 1852.0);
      f << buf;
    }
    if (i < n) m.step(t, c.step_s, x);
  }
  return out.string();
}

int compare(const Case& c, const std::string& cand, const std::string& mode, std::string& report) {
  const std::string cmd = "python3 " + std::string(ARFDS_SHARED_DIR) +
                          "/reference/nesc/compare.py " + c.reference + " " + cand + " " + mode +
                          " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 512> line{};
  report.clear();
  while (fgets(line.data(), line.size(), p)) report += line.data();
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void check_case(const std::string& yaml) {
  const Case c = load_case(std::string(ARFDS_SOURCE_DIR) + "/scenarios/nesc/" + yaml);
  const fs::path dir = fs::temp_directory_path() / "arfds_nesc";
  fs::create_directories(dir);
  const std::string cand = run_case(c, dir / (c.name + "_arfds.csv"));
  std::string all, loo;
  const int rc_all = compare(c, cand, "", all);
  const int rc_loo = compare(c, cand, "--tol-mode loo", loo);
  std::printf("==== %s (all-sim spread) rc=%d\n%s", c.name.c_str(), rc_all, all.c_str());
  std::printf("==== %s (one-left-out spread) rc=%d\n%s", c.name.c_str(), rc_loo, loo.c_str());
  INFO(all);
  CHECK(rc_all == 0);
}

}  // namespace

TEST_CASE("NESC Atmos_01 dropped sphere, WGS-84 rotating", "[physics][nesc]") { check_case("atmos_01.yaml"); }
TEST_CASE("NESC Atmos_02 tumbling brick", "[physics][nesc]") { check_case("atmos_02.yaml"); }
TEST_CASE("NESC Atmos_04 round non-rotating Earth", "[physics][nesc]") { check_case("atmos_04.yaml"); }
TEST_CASE("NESC Atmos_06 ellipsoidal Earth, drag, no wind", "[physics][nesc]") { check_case("atmos_06.yaml"); }
