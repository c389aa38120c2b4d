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
}
