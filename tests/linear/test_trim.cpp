// Pitch trim of the orbiter diagram along the nominal alpha schedule against the reference
// ../shared/reference/orbiter-aero/check_trim.py (its own schedules and bisection, run with
// Debian's python3): the elevon DELE that zeroes aero.Cm with the body flap at -11.7 deg, the
// viscous interaction bypassed (LOGIC1 = 1) and q = 0, as the reference sums
// CM + CME + CMSB + CMBF. And the messages of a trim that cannot be done.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "linear/trim.hpp"

using namespace arfds;
using namespace arfds::linear;

namespace {

std::string shared_dir() {
  if (std::filesystem::exists(ARFDS_SHARED_DIR "/reference/orbiter-aero/check_trim.py")) return ARFDS_SHARED_DIR;
  if (const char* e = std::getenv("ARFDS_SHARED"); e && std::filesystem::exists(std::string(e) + "/reference/orbiter-aero/check_trim.py"))
    return e;
  return "";
}

struct RefPoint {
  double v, mach, alpha, dsb, dele;
};

// The reference's trim at its list of speeds, printed at full precision.
std::vector<RefPoint> reference_points(const std::string& dir) {
  const std::string py =
      "import sys; sys.path.insert(0, sys.argv[1]); import check_trim as c\n"
      "tb = c.load_all(sys.argv[1])\n"
      "for v in [26000, 20000, 14000, 12500, 11000, 10000, 9500, 9000, 8000, 7000, 6000, 5000, 4500, 4250, 4000, 3500, 3000, 2500, 2000, 1500]:\n"
      "    m = c.mach_of(v); a = c.alpha_schedule(v); sb = c.speed_brake_schedule(v)\n"
      "    de, f = c.trim(tb, m, a, sb, c.BODY_FLAP)\n"
      "    print('%.17g %.17g %.17g %.17g %.17g' % (v, m, a, sb, de))\n";
  const std::string script = std::filesystem::temp_directory_path() / "arfds_linear_trim_ref.py";
  FILE* f = std::fopen(script.c_str(), "w");
  REQUIRE(f);
  std::fputs(py.c_str(), f);
  std::fclose(f);
  const std::string cmd = "/usr/bin/python3 " + script + " " + dir + "/reference/orbiter-aero";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::vector<RefPoint> out;
  RefPoint r{};
  while (std::fscanf(p, "%lf %lf %lf %lf %lf", &r.v, &r.mach, &r.alpha, &r.dsb, &r.dele) == 5) out.push_back(r);
  REQUIRE(pclose(p) == 0);
  return out;
}

const std::string kOrbiter = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml";

}  // namespace

TEST_CASE("pitch trim along the alpha schedule matches check_trim.py", "[linear][trim]") {
  const std::string dir = shared_dir();
  if (dir.empty()) {
    WARN("check_trim.py not found (set ARFDS_SHARED to the shared folder): skipped");
    return;
  }
  const auto ref = reference_points(dir);
  REQUIRE(ref.size() == 20);
  OperatingPointSpec s;
  s.params = {{"LOGIC1", 1.0}};
  OperatingPoint op(Diagram::load(kOrbiter), s);
  double worst = 0;
  for (const auto& r : ref) {
    TrimSpec t;
    t.free = {{"autopilot.dele_deg", -35, 20, 0}};
    t.equations = {{"aero.Cm", 0.0, 1e-12}};
    t.force = {{"air.mach", r.mach}, {"body.alpha_deg", r.alpha}, {"autopilot.delsb_deg", r.dsb},
               {"autopilot.delbf_deg", -11.7}, {"body.q_rad_s", 0.0}};
    const TrimResult res = trim(op, t);
    INFO("V = " << r.v << " ft/s, Mach " << r.mach << ", alpha " << r.alpha << ": " << res.message);
    REQUIRE(res.converged);
    CHECK(res.values[0] == Approx(r.dele).margin(1e-6));
    CHECK(std::fabs(res.residuals[0]) <= 1e-12);
    CHECK(res.iterations <= 10);
    CHECK(std::isfinite(res.condition));
    worst = std::max(worst, std::fabs(res.values[0] - r.dele));
  }
  WARN("largest |DELE - check_trim.py| over the 20 points: " << worst << " deg");
}

TEST_CASE("trim failures say which equation and by how much", "[linear][trim][errors]") {
  OperatingPointSpec s;
  s.params = {{"LOGIC1", 1.0}};
  OperatingPoint op(Diagram::load(kOrbiter), s);
  TrimSpec t;
  // At V = 26000 ft/s the trim is -4.15 deg: not inside [0, 1].
  t.free = {{"autopilot.dele_deg", 0, 1, 0.5}};
  t.equations = {{"aero.Cm", 0.0, 1e-12}};
  t.force = {{"air.mach", 26.0}, {"body.alpha_deg", 34.25}, {"autopilot.delsb_deg", 0.0}, {"body.q_rad_s", 0.0}};
  const TrimResult res = trim(op, t);
  CHECK_FALSE(res.converged);
  CHECK_THAT(res.message, Catch::Contains("equation 'aero.Cm' = 0 misses by"));
  CHECK_THAT(res.message, Catch::Contains("at its bound 0"));
  // A free signal that moves no equation: a singular Jacobian.
  TrimSpec sing = t;
  sing.free = {{"autopilot.delr_deg", -10, 10, 0}};
  CHECK_THROWS_WITH(trim(op, sing), Catch::Contains("singular: free signal 'autopilot.delr_deg' changes no equation"));
  TrimSpec bad = t;
  bad.free = {{"autopilot.dele_deg", 1, 0, 0}};
  CHECK_THROWS_WITH(trim(op, bad), Catch::Contains("lower <= upper"));
  bad.free = {{"no.such.signal", 0, 1, 0}};
  CHECK_THROWS_WITH(trim(op, bad), Catch::Contains("'no.such.signal' does not exist"));
  // A value free twice was a "singular Jacobian"; free and forced at once lost its force.
  bad.free = {{"autopilot.dele_deg", -30, 30, 0}, {"autopilot.dele_deg", -30, 30, 0}};
  CHECK_THROWS_WITH(trim(op, bad), Catch::Contains("free signal 'autopilot.dele_deg' is listed twice"));
  bad = t;
  bad.free = {{"autopilot.dele_deg", -30, 30, 0}};
  bad.force.push_back({"autopilot.dele_deg", 3.0});
  CHECK_THROWS_WITH(trim(op, bad), Catch::Contains("'autopilot.dele_deg' is both free and forced"));
  bad = t;
  bad.force.push_back({"air.mach", 20.0});
  CHECK_THROWS_WITH(trim(op, bad), Catch::Contains("forced signal 'air.mach' is listed twice"));
}

TEST_CASE("6-DOF trim of a small airframe against its hand solution", "[linear][trim][6dof]") {
  // tests/linear/three_axis.yaml: alpha = 10 deg, p = 0.2 and r = 0.5 deg/s held (a steady
  // rolling turn); free de, da, dr and the states q, beta; every state derivative zero.
  OperatingPoint op(Diagram::load(std::string(ARFDS_SOURCE_DIR) + "/tests/linear/three_axis.yaml"), {});
  TrimSpec t;
  t.free = {{"de", -30, 30, 0}, {"da", -30, 30, 0}, {"dr", -30, 30, 0}, {"q.x[0]", -10, 10, 0}, {"beta.x[0]", -20, 20, 0}};
  for (const char* s : {"alpha", "beta", "p", "q", "r"}) t.equations.push_back({std::string("d/dt:") + s + ".x[0]", 0.0, 1e-12});
  const double alpha = 10, p = 0.2, r = 0.5;
  t.force = {{"alpha.x[0]", alpha}, {"p.x[0]", p}, {"r.x[0]", r}};
  const TrimResult res = trim(op, t);
  INFO(res.message);
  REQUIRE(res.converged);
  // By hand, equation by equation (the coefficients of three_axis.yaml):
  const double q = -(-0.5 * alpha + 4.9);                          // alpha' = 0
  const double beta = (0.98 * r - 0.17 * p) / -0.1;                // beta' = 0
  const double de = -(0.6 - 0.9 * alpha - 0.7 * q + 0.05 * p * r) / -1.2;  // q' = 0
  const double bl = -(-2.0 * beta - 0.8 * p + 0.3 * r), bn = -(1.1 * beta - 0.05 * p - 0.35 * r);
  const double det = 1.5 * -0.9 - 0.4 * 0.1;                       // p' = r' = 0 (Cramer)
  const double da = (bl * -0.9 - 0.4 * bn) / det, dr = (1.5 * bn - 0.1 * bl) / det;
  CHECK(res.values[0] == Approx(de).margin(1e-9));
  CHECK(res.values[1] == Approx(da).margin(1e-9));
  CHECK(res.values[2] == Approx(dr).margin(1e-9));
  CHECK(res.values[3] == Approx(q).margin(1e-9));
  CHECK(res.values[4] == Approx(beta).margin(1e-9));
  for (double e : res.residuals) CHECK(std::fabs(e) <= 1e-12);
  CHECK(res.iterations <= 10);
  CHECK(std::isfinite(res.condition));
  // A derivative of something that is not a state, and a state that does not exist.
  TrimSpec bad = t;
  bad.equations[0].signal = "d/dt:alpha_dot";
  CHECK_THROWS_WITH(trim(op, bad), Catch::Contains("'alpha_dot' is not a continuous state"));
  bad = t;
  bad.free[3].signal = "q.x[1]";
  CHECK_THROWS_WITH(trim(op, bad), Catch::Contains("'q.x[1]' does not exist"));
}

TEST_CASE("three-axis moment trim of the orbiter matches check_moment_trim.py", "[linear][trim][6dof]") {
  const std::string dir = shared_dir();
  if (dir.empty()) {
    WARN("check_trim.py not found (set ARFDS_SHARED to the shared folder): skipped");
    return;
  }
  const auto ref = reference_points(dir);
  REQUIRE(ref.size() == 20);
  // The c.g. at the moment reference point (YOFF = 0), no viscous interaction, as the check;
  // the condition at q-bar 150 psf with p = q = r = 0, the RCS moments zero, beta 1.5 deg.
  OperatingPointSpec s;
  s.params = {{"LOGIC1", 1.0}, {"YOFF", 0.0}};
  OperatingPoint op(Diagram::load(kOrbiter), s);
  double worst = 0;
  for (std::size_t k : {11u, 13u, 15u, 17u, 19u}) {  // V <= 5000 ft/s: the rudder acts (below Mach 5)
    const RefPoint& p = ref[k];
    const double beta = 1.5;  // deg: a steady sideslip
    char args[256];
    std::snprintf(args, sizeof args, " %.17g %.17g %.17g %.17g", p.mach, p.alpha, p.dsb, beta);
    const std::string cmd = "/usr/bin/python3 " ARFDS_SOURCE_DIR "/tests/linear/check_moment_trim.py " + dir +
                            "/reference/orbiter-aero" + args;
    FILE* pp = popen(cmd.c_str(), "r");
    REQUIRE(pp);
    double de = 0, da = 0, dr = 0;
    REQUIRE(std::fscanf(pp, "%lf %lf %lf", &de, &da, &dr) == 3);
    REQUIRE(pclose(pp) == 0);
    TrimSpec t;
    t.free = {{"autopilot.dele_deg", -35, 20, 0}, {"autopilot.dela_deg", -20, 20, 0}, {"autopilot.delr_deg", -30, 30, 0}};
    t.equations = {{"body_accel.p_dot_rad_s2", 0.0, 1e-12}, {"body_accel.q_dot_rad_s2", 0.0, 1e-12},
                   {"body_accel.r_dot_rad_s2", 0.0, 1e-12}};
    t.force = {{"air.mach", p.mach}, {"air.qbar_lbf_ft2", 150.0}, {"body.alpha_deg", p.alpha}, {"body.beta_rad", beta / 57.29577951308232},
               {"autopilot.delsb_deg", p.dsb}, {"autopilot.delbf_deg", -11.7}, {"body.p_rad_s", 0.0},
               {"body.q_rad_s", 0.0}, {"body.r_rad_s", 0.0}, {"rcs.EMX", 0.0}, {"rcs.EMY", 0.0}, {"rcs.EMZ", 0.0}};
    const TrimResult res = trim(op, t);
    INFO("V = " << p.v << " ft/s, Mach " << p.mach << ", alpha " << p.alpha << ": " << res.message);
    REQUIRE(res.converged);
    CHECK(std::fabs(res.values[0] - de) <= 1e-8);
    CHECK(std::fabs(res.values[1] - da) <= 1e-8);
    CHECK(std::fabs(res.values[2] - dr) <= 1e-8);
    for (double e : res.residuals) CHECK(std::fabs(e) <= 1e-12);
    CHECK(res.iterations <= 10);
    worst = std::max({worst, std::fabs(res.values[0] - de), std::fabs(res.values[1] - da), std::fabs(res.values[2] - dr)});
  }
  WARN("largest |control - check_moment_trim.py| over 5 points, 3 controls: " << worst << " deg");
}
