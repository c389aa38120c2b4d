// The example vehicles built from NASA's DAVE-ML files (models/cannonball, models/brick),
// flown by their scenarios and judged by the NESC tool against the NASA simulations of the
// matching check cases: every compared quantity within the spread of the NASA tools' own
// answers (compare.py's default, all-sim spread) over the whole 30 s.
#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "daveml_test_util.hpp"
#include "engine/host/scenario_host.hpp"

namespace fs = std::filesystem;

namespace {
void fly_and_judge(const std::string& scenario, const std::string& run_name, const std::string& reference) {
  const fs::path out = fs::temp_directory_path() / ("arfds_vehicle_" + std::to_string(::getpid())) / scenario;
  fs::remove_all(out);
  arfds::ScenarioOptions o;
  o.out_dir = out;
  o.quiet = true;
  const auto r = arfds::run_scenario(fs::path(ARFDS_SOURCE_DIR) / "scenarios" / (scenario + ".lua"), o);
  INFO(r.error);
  REQUIRE(r.exit_code == 0);
  const fs::path cand = out / run_name / "record.csv";
  REQUIRE(fs::exists(cand));
  const std::string nesc = fs::path(arfds::test::daveml_dir()).parent_path().string() + "/nesc";
  const std::string cmd = "/usr/bin/python3 " + nesc + "/compare.py " + nesc + "/" + reference + " " + cand.string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string report;
  std::array<char, 512> line{};
  while (fgets(line.data(), line.size(), p)) report += line.data();
  const int status = pclose(p);
  INFO(report);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(report.find(" FAIL ") == std::string::npos);
  CHECK(report.find("0 FAIL") != std::string::npos);
  fs::remove_all(out.parent_path());
}
}  // namespace

TEST_CASE("cannonball from DAVE-ML reproduces NESC Atmos_06 (drag sphere, WGS-84)", "[daveml][vehicles]") {
  fly_and_judge("cannonball", "cannonball_drop", "Atmos_06_DroppedSphereEllipsoidalNoWind/Atmos_06_sim_05.csv");
}

TEST_CASE("brick from DAVE-ML reproduces NESC Atmos_02 (torque-free tumbling brick)", "[daveml][vehicles]") {
  fly_and_judge("brick", "brick_tumble", "Atmos_02_TumblingBrickNoDamping/Atmos_02_sim_05.csv");
}
