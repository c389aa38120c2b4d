// The F-16 built from NASA's DAVE-ML files (models/f16): trimmed for wings-level flight at
// 500 ft/s, 10,000 ft (Newton on the diagram's own forces at t = 0: body-axis force
// balance with the weight, zero pitching moment, for alpha = pitch, elevator, power), it
// then flies 10 s as an equilibrium of the 6-DOF: alpha, airspeed, height and pitch rate
// stay put; the same flight with the elevator 1 deg off trim departs from it (so the check
// can fail). scenarios/f16.lua flies the trim it finds. With NASA's control laws in (FCS = 1:
// F16_gnc.dml with its course guidance off, which is F16_control.dml bit for bit) the
// autopilot takes the airplane to a commanded altitude and holds it, the airspeed and the
// course; held at trim instead, the same start misses the command by far. With the guidance
// on (FCS = 2) it flies the file's 3 nmi circles.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "daveml_test_util.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/host/scenario_host.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;
namespace fs = std::filesystem;

namespace {
const fs::path kModel = fs::path(ARFDS_SOURCE_DIR) / "models/f16/f16.yaml";
constexpr double kV = 500.0, kH = 10000.0, kD2r = M_PI / 180.0;

// u = alpha (deg), el (deg), power (%); wings level northward at V (ft/s), height H (ft).
void set_state(Simulation& s, const std::array<double, 3>& u, double V = kV, double H = kH) {
  s.set_param("body.ic_height_ft", H);
  s.set_param("body.ic_vn_ft_s", V);
  s.set_param("body.ic_pitch_deg", u[0]);  // level flight: pitch = alpha, velocity along north
  s.set_param("body.ic_yaw_deg", 0.0);
  s.set_param("EL_DEG", u[1]);
  s.set_param("PWR_PCT", u[2]);
}
std::array<double, 3> residual(const std::shared_ptr<const Diagram>& d, const std::array<double, 3>& u, double V = kV,
                               double H = kH) {
  Simulation s(d);
  set_state(s, u, V, H);
  s.start();
  s.evaluate();
  const double W = s.signal("inertia.XMASS") * s.signal("body.gravity_ft_s2");
  const double th = s.signal("body.pitch_ned_deg") * kD2r;
  return {(s.signal("fx") - W * std::sin(th)) / W, (s.signal("fz") + W * std::cos(th)) / W,
          s.signal("cg_moments.M_ftlbf") / 1e5};
}
std::array<double, 3> trim(const std::shared_ptr<const Diagram>& d, double V = kV, double H = kH) {
  std::array<double, 3> u{3.0, -2.0, 20.0};
  const double step[3] = {1e-4, 1e-4, 1e-3};
  for (int it = 0; it < 30; ++it) {
    const auto r0 = residual(d, u, V, H);
    if (std::fabs(r0[0]) + std::fabs(r0[1]) + std::fabs(r0[2]) < 1e-11) break;
    double J[3][3];
    for (int j = 0; j < 3; ++j) {
      auto v = u;
      v[j] += step[j];
      const auto r = residual(d, v, V, H);
      for (int i = 0; i < 3; ++i) J[i][j] = (r[i] - r0[i]) / step[j];
    }
    // Solve J du = -r0 (Cramer).
    auto det3 = [](double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double D = det3(J);
    REQUIRE(std::fabs(D) > 0);
    for (int j = 0; j < 3; ++j) {
      double M[3][3];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) M[a][b] = b == j ? -r0[a] : J[a][b];
      u[j] += det3(M) / D;
    }
  }
  return u;
}
struct Drift {
  double alpha, v, h, q;
};
Drift fly(const std::shared_ptr<const Diagram>& d, std::array<double, 3> u, double t_end) {
  Simulation s(d);
  set_state(s, u);
  s.options().scheme = Scheme::RK4;
  s.options().steps_per_second = 100;
  Drift w{0, 0, 0, 0};
  s.set_observer([&](const Simulation& x) {
    w.alpha = std::max(w.alpha, std::fabs(x.signal("body.alpha_deg") - u[0]));
    w.v = std::max(w.v, std::fabs(x.signal("body.V_ft_s") - kV));
    w.h = std::max(w.h, std::fabs(x.signal("body.height_gd_ft") - kH));
    w.q = std::max(w.q, std::fabs(x.signal("frames.q_n_rad_s")));
  });
  s.start();
  s.run_until(t_end);
  return w;
}
}  // namespace

TEST_CASE("F-16 from DAVE-ML: a trim is an equilibrium of the 6-DOF", "[daveml][f16]") {
  const auto d = Diagram::load(kModel);
  const auto u = trim(d);
  const auto r = residual(d, u);
  std::printf("F-16 trim at %.0f ft/s, %.0f ft: alpha %.4f deg, elevator %.4f deg, power %.3f %%; residuals %.2g %.2g %.2g\n",
              kV, kH, u[0], u[1], u[2], r[0], r[1], r[2]);
  CHECK(std::fabs(r[0]) + std::fabs(r[1]) + std::fabs(r[2]) < 1e-9);
  CHECK(u[0] > 0.0);
  CHECK(u[0] < 15.0);
  CHECK(u[2] > 0.0);
  CHECK(u[2] < 50.0);
  const Drift w = fly(d, u, 10.0);
  std::printf("trimmed, 10 s: |d alpha| %.3g deg, |dV| %.3g ft/s, |dh| %.3g ft, |q| %.3g rad/s\n", w.alpha, w.v, w.h, w.q);
  CHECK(w.alpha < 0.2);  // the airframe is unstable at 35 % MAC: an exact equilibrium drifts slowly
  CHECK(w.v < 1.0);
  CHECK(w.h < 10.0);
  CHECK(w.q < 2e-3);
  auto off = u;
  off[1] += 1.0;
  const Drift x = fly(d, off, 10.0);
  std::printf("elevator +1 deg off trim, 10 s: |d alpha| %.3g deg, |dh| %.3g ft\n", x.alpha, x.h);
  CHECK(x.alpha > 10 * w.alpha);
  CHECK(x.h > 10 * w.h);
}

TEST_CASE("F-16 scenario: an elevator doublet from trim (open loop)", "[daveml][f16]") {
  const fs::path out = fs::temp_directory_path() / ("arfds_f16_" + std::to_string(::getpid()));
  fs::remove_all(out);
  ScenarioOptions o;
  o.out_dir = out;
  o.quiet = true;
  const auto r = run_scenario(fs::path(ARFDS_SOURCE_DIR) / "scenarios/f16.lua", o);
  INFO(r.error);
  REQUIRE(r.exit_code == 0);
  // The trim the scenario starts from is this test's (to the 4 decimals it writes).
  const auto u = trim(Diagram::load(kModel));
  CHECK(u[0] == Approx(3.4136).margin(1e-4));
  CHECK(u[1] == Approx(-0.6524).margin(1e-4));
  CHECK(u[2] == Approx(10.899).margin(1e-3));
  fs::remove_all(out);
}

namespace {
// The design point of the control laws' gains: 10,013 ft, 565.7 ft/s (Mach 0.525).
constexpr double kVd = 565.7, kHd = 10013.0;
struct Hold {
  double h, keas, course, roll, q;  // at the end: altitude, equivalent airspeed, course, bank, |q|
  double h_min, h_max;              // over the flight
};
// The equivalent airspeed of the trim u at the design point.
double trim_keas(const std::shared_ptr<const Diagram>& d, const std::array<double, 3>& u) {
  Simulation s(d);
  set_state(s, u, kVd, kHd);
  s.start();
  s.evaluate();
  return s.signal("keas");
}
// The laws set up for a flight from the trim u at the design point (FCS = fcs, RK4 at 100 Hz):
// the autopilot on, holding the trim's airspeed. Their trim references are this simulation's
// own trim: F16_gnc.dml makes the trimmed stick and throttle inputs for this reason; the
// design alpha, pitch and airspeed are its constants, set the same way.
void set_laws(Simulation& s, const std::array<double, 3>& u, double keas_trim, double fcs) {
  set_state(s, u, kVd, kHd);
  s.set_param("FCS", fcs);
  s.set_param("AP_ON", 1.0);
  s.set_param("KEAS_CMD_KT", keas_trim);
  s.set_param("LONG_STK_TRIM", -u[1] / 25.0);
  s.set_param("THROTTLE_TRIM", u[2] / 100.0);
  s.set_param("DESIGN_ALPHA_DEG", u[0]);
  s.set_param("DESIGN_THETA_DEG", u[0]);
  s.set_param("DESIGN_KEAS_KT", keas_trim);
  s.options().scheme = Scheme::RK4;
  s.options().steps_per_second = 100;
}
// Flies the F-16 from its trim at the design point (pitched d_pitch deg off it) for t_end s
// with the control laws on (or off), the autopilot commanded to hold alt_cmd and the trim's
// equivalent airspeed and course.
Hold fly_fcs(const std::shared_ptr<const Diagram>& d, const std::array<double, 3>& u, double keas_trim, bool fcs,
             double alt_cmd, double d_pitch, double t_end) {
  Simulation s(d);
  set_laws(s, u, keas_trim, fcs ? 1.0 : 0.0);
  s.set_param("body.ic_pitch_deg", u[0] + d_pitch);
  s.set_param("ALT_CMD_FT", alt_cmd);
  s.set_param("COURSE_CMD_DEG", 0.0);
  Hold w{0, 0, 0, 0, 0, 1e300, -1e300};
  s.set_observer([&](const Simulation& x) {
    const double h = x.signal("body.height_gd_ft");
    w.h_min = std::min(w.h_min, h);
    w.h_max = std::max(w.h_max, h);
  });
  s.start();
  s.run_until(t_end);
  w.h = s.signal("body.height_gd_ft");
  w.keas = s.signal("keas");
  w.course = s.signal("frames.chi_gd_deg");
  w.roll = s.signal("body.roll_ned_deg");
  w.q = std::fabs(s.signal("frames.q_n_rad_s"));
  return w;
}
}  // namespace

TEST_CASE("F-16 with its control laws (F16_control.dml): the autopilot holds a commanded altitude and airspeed",
          "[daveml][f16]") {
  const auto d = Diagram::load(kModel);
  const auto u = trim(d, kVd, kHd);
  const auto r = residual(d, u, kVd, kHd);
  REQUIRE(std::fabs(r[0]) + std::fabs(r[1]) + std::fabs(r[2]) < 1e-9);
  const double keas_trim = trim_keas(d, u);
  std::printf("F-16 trim at the control laws' design point (%.1f ft/s, %.0f ft, %.2f KEAS): alpha %.4f deg, "
              "elevator %.4f deg, power %.3f %%\n", kVd, kHd, keas_trim, u[0], u[1], u[2]);
  // Commanded 200 ft above the trim, started 2 deg nose-up of it: after 60 s the altitude,
  // airspeed and course are the commanded ones and the motion has settled.
  const double cmd = kHd + 200.0;
  const Hold c = fly_fcs(d, u, keas_trim, true, cmd, 2.0, 60.0);
  std::printf("closed loop, 60 s: h - cmd %.3g ft, KEAS - cmd %.3g kt, course %.3g deg, bank %.3g deg, |q| %.3g rad/s; "
              "h from %.1f to %.1f ft\n", c.h - cmd, c.keas - keas_trim, c.course, c.roll, c.q, c.h_min, c.h_max);
  CHECK(std::fabs(c.h - cmd) < 2.0);
  CHECK(std::fabs(c.keas - keas_trim) < 0.5);
  CHECK(std::fabs(c.course) < 0.1);
  CHECK(std::fabs(c.roll) < 0.1);
  CHECK(c.q < 1e-4);
  CHECK(c.h_max < cmd + 50.0);  // overshoot under a quarter of the step
  // The same start with the surfaces held at trim (FCS = 0): nothing brings it to the command.
  const Hold o = fly_fcs(d, u, keas_trim, false, cmd, 2.0, 60.0);
  std::printf("open loop, 60 s: h - cmd %.3g ft, KEAS - cmd %.3g kt\n", o.h - cmd, o.keas - keas_trim);
  CHECK(std::fabs(o.h - cmd) > 10 * std::fabs(c.h - cmd) + 50.0);
}

TEST_CASE("F-16 scenario: the autopilot climbs 200 ft and holds it", "[daveml][f16]") {
  const fs::path out = fs::temp_directory_path() / ("arfds_f16ap_" + std::to_string(::getpid()));
  fs::remove_all(out);
  ScenarioOptions o;
  o.out_dir = out;
  o.quiet = true;
  const auto r = run_scenario(fs::path(ARFDS_SOURCE_DIR) / "scenarios/f16_autopilot.lua", o);
  INFO(r.error);
  REQUIRE(r.exit_code == 0);  // the script fails unless the altitude is within 5 ft of the command
  // The trim the scenario starts from is this test's (to the decimals it writes).
  const auto u = trim(Diagram::load(kModel), kVd, kHd);
  CHECK(u[0] == Approx(2.3533).margin(1e-4));
  CHECK(u[1] == Approx(-0.7393).margin(1e-4));
  CHECK(u[2] == Approx(12.234).margin(1e-3));
  fs::remove_all(out);
}

namespace {
constexpr double kFtPerNmi = 6076.12, kFtPerDeg = 60.0 * kFtPerNmi;  // F16_gnc.dml's deg_to_ft
constexpr double kCircleFt = 3.0 * kFtPerNmi;                          // F16_gnc.dml circleRadius_ft
struct Circle {
  double r_min, r_max;        // distance from the centre after the first half circle, ft
  double swept_deg;           // angle swept round the centre, counterclockwise seen from above (+)
  double h_err, keas_err;     // largest altitude and airspeed errors after the first half circle
};
// Flies F16_gnc.dml's course guidance (FCS = 2; or, FCS = 1, the guidance off and the
// autopilot holding the course it starts on) for t_end s from the trim u at the design
// point, wings level on the circle: 3 nmi west of the equator/date-line point heading south
// (pole = false), or 3 nmi south of the North Pole heading east (pole = true). The distance
// from the centre is measured as the file's own navigation does, in degrees of 60 nmi: the
// geodetic latitude and the longitude scaled by cos(latitude), or 90 deg less the latitude
// round the pole.
Circle fly_circle(const std::shared_ptr<const Diagram>& d, const std::array<double, 3>& u, double keas_trim, bool pole,
                  double t_end, double fcs = 2.0) {
  Simulation s(d);
  set_laws(s, u, keas_trim, fcs);
  s.set_param("body.ic_lat_gd_deg", pole ? 90.0 - 0.05 : 0.0);
  s.set_param("body.ic_lon_deg", pole ? 0.0 : 180.0 - 0.05);
  s.set_param("body.ic_vn_ft_s", pole ? 0.0 : -kVd);
  s.set_param("body.ic_ve_ft_s", pole ? kVd : 0.0);
  s.set_param("body.ic_yaw_deg", pole ? 90.0 : 180.0);
  s.set_param("CIRCLE_POLE", pole ? 1.0 : 0.0);
  s.set_param("COURSE_CMD_DEG", pole ? 90.0 : 180.0);
  s.set_param("ALT_CMD_FT", kHd);
  Circle c{1e300, -1e300, 0, 0, 0};
  const double half_s = M_PI * kCircleFt / kVd;
  double last = std::nan("");
  s.set_observer([&](const Simulation& x) {
    const double lat = x.signal("body.lat_gd_deg"), lon = x.signal("body.lon_deg");
    double r, ang;
    if (pole) {
      r = (90.0 - lat) * kFtPerDeg;
      ang = lon;  // eastward round the North Pole is counterclockwise seen from above it
    } else {
      const double e = (lon > 0 ? lon - 180.0 : lon + 180.0) * kFtPerDeg * std::cos(lat * kD2r);
      const double n = lat * kFtPerDeg;
      r = std::hypot(e, n);
      ang = std::atan2(n, e) / kD2r;
    }
    if (!std::isnan(last)) c.swept_deg += std::remainder(ang - last, 360.0);
    last = ang;
    if (x.time() < half_s) return;
    c.r_min = std::min(c.r_min, r);
    c.r_max = std::max(c.r_max, r);
    c.h_err = std::max(c.h_err, std::fabs(x.signal("body.height_gd_ft") - kHd));
    c.keas_err = std::max(c.keas_err, std::fabs(x.signal("keas") - keas_trim));
  });
  s.start();
  s.run_until(t_end);
  return c;
}
}  // namespace

// F16_gnc.dml's course guidance steers onto its 3 nmi circle and follows it: a circle takes
// 2 pi 3 nmi / 565.7 ft/s = 202 s at 28.7 deg of bank (tan(bank) = V^2 / (g r)), under the
// laws' 30 deg bank limit. Over 300 s (one and a half circles) the airplane goes round the
// centre counterclockwise, the distance from it stays near 3 nmi, and the altitude and
// airspeed stay held. Without the guidance (FCS = 1 holding the southward course) it leaves
// the circle at once.
TEST_CASE("F-16 with F16_gnc.dml: the course guidance flies its 3 nmi circles round the equator/date-line point "
          "and the North Pole", "[daveml][f16]") {
  const auto d = Diagram::load(kModel);
  const auto u = trim(d, kVd, kHd);
  const double keas_trim = trim_keas(d, u);
  for (const bool pole : {false, true}) {
    const Circle c = fly_circle(d, u, keas_trim, pole, 300.0);
    std::printf("F16_gnc.dml round the %s, 300 s: swept %.1f deg; radius %.0f to %.0f ft (circle %.0f ft); "
                "|h - cmd| <= %.2f ft, |KEAS - cmd| <= %.3f kt\n",
                pole ? "North Pole" : "equator/date-line point", c.swept_deg, c.r_min, c.r_max, kCircleFt, c.h_err,
                c.keas_err);
    INFO((pole ? "pole" : "equator"));
    CHECK(c.swept_deg > 360.0 + 90.0);  // one and a half circles at V / r = 1.78 deg/s: 534 deg
    CHECK(c.swept_deg < 600.0);
    CHECK(c.r_min > 0.95 * kCircleFt);  // outside by the lateral offset that holds the bank
    CHECK(c.r_max < 1.05 * kCircleFt);
    CHECK(c.h_err < 50.0);
    CHECK(c.keas_err < 5.0);
  }
  const Circle straight = fly_circle(d, u, keas_trim, false, 300.0, 1.0);
  std::printf("FCS = 1 holding south instead, 300 s: swept %.1f deg; radius up to %.0f ft\n", straight.swept_deg,
              straight.r_max);
  CHECK(straight.swept_deg < 180.0);
  CHECK(straight.r_max > 5.0 * kCircleFt);
}

TEST_CASE("F-16 scenario: the course guidance circles the equator/date-line point", "[daveml][f16]") {
  const fs::path out = fs::temp_directory_path() / ("arfds_f16circle_" + std::to_string(::getpid()));
  fs::remove_all(out);
  ScenarioOptions o;
  o.out_dir = out;
  o.quiet = true;
  const auto r = run_scenario(fs::path(ARFDS_SOURCE_DIR) / "scenarios/f16_circle.lua", o);
  INFO(r.error);
  CHECK(r.exit_code == 0);  // the script fails unless it ends within 5 % of 3 nmi of the point
  CHECK(fs::exists(out / "f16_circle/record.csv"));
  fs::remove_all(out);
}

namespace {
// Every step's surfaces, power lever and state of a FCS = 1 flight from the design-point trim:
// 200 ft up and a 30 deg course change.
std::vector<double> fly_fcs1(const std::shared_ptr<const Diagram>& d, const std::array<double, 3>& u, double keas_trim) {
  Simulation s(d);
  set_laws(s, u, keas_trim, 1.0);
  s.set_param("ALT_CMD_FT", kHd + 200.0);
  s.set_param("COURSE_CMD_DEG", 30.0);
  std::vector<double> v;
  s.set_observer([&](const Simulation& x) {
    for (const char* n : {"el", "ail", "rdr", "pwr", "body.height_gd_ft", "body.roll_ned_deg", "frames.chi_gd_deg",
                          "body.V_ft_s"})
      v.push_back(x.signal(n));
  });
  s.start();
  s.run_until(60.0);
  return v;
}
}  // namespace

// FCS = 1 is F16_gnc.dml with its course guidance off (cross-track gain 0, the polar
// navigator's base course the command). NASA's F16_control.dml, the same laws without the
// guidance, in its place (a copy of the diagram taking the course command as its baseChiCmd)
// flies the same turn and climb bit for bit, to the commanded course.
TEST_CASE("F-16: F16_gnc.dml with its course guidance off flies as NASA's F16_control.dml, bit for bit",
          "[daveml][f16]") {
  const fs::path dir = fs::temp_directory_path() / ("arfds_f16control_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(kModel.parent_path()))
    if (e.path().extension() == ".dml") fs::copy_file(e.path(), dir / e.path().filename());
  fs::copy_file(fs::path(test::daveml_dir()) / "F16_control.dml", dir / "F16_control.dml");
  std::ostringstream text;
  text << std::ifstream(kModel).rdbuf();
  std::string y = text.str();
  auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = y.find(from);
    REQUIRE(at != std::string::npos);
    y.replace(at, from.size(), to);
  };
  swap("params: {file: F16_gnc.dml}", "params: {file: F16_control.dml}");
  swap("circlePoleSW: navigator, chiCmdYErrGain: cross_gain, baseChiCmdPolar: base_course,\n"
       "             ownshipN_deg: body.lat_gd_deg, ownshipE_deg: body.lon_deg,",
       "baseChiCmd: course_cmd,");
  std::ofstream(dir / "f16.yaml") << y;
  const auto gnc = Diagram::load(kModel);
  const auto control = Diagram::load(dir / "f16.yaml");
  const auto u = trim(gnc, kVd, kHd);
  const double keas_trim = trim_keas(gnc, u);
  const auto a = fly_fcs1(gnc, u, keas_trim), b = fly_fcs1(control, u, keas_trim);
  REQUIRE(a.size() == 6001 * 8);
  CHECK(a == b);
  std::printf("FCS = 1, 60 s: course %.4f deg (command 30), height %.2f ft (command %.0f), both files\n",
              a[a.size() - 2], a[a.size() - 4], kHd + 200.0);
  CHECK(std::fabs(a[a.size() - 2] - 30.0) < 0.1);
  fs::remove_all(dir);
}
