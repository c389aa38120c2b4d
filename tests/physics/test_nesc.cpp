// NESC atmospheric check cases 1, 2, 4, 6 (NASA/TM-2015-218675; catalogue
// /work/shared/reference/nesc/CASES.md) run as engine scenarios: each
// scenarios/nesc/atmos_0N.lua runs through the scenario host (the `arfds run` path, in
// process), writes its record.csv in the NESC column layout, and the NESC tool
// (/work/shared/reference/nesc/compare.py) judges it against sim_05: every compared quantity
// must stay within the spread of the NASA tools' own solutions over the whole run
// (all-sim spread, the tool's default). The stricter one-left-out result is printed, not
// asserted (docs/verification.md discusses it).
#include <catch2/catch.hpp>
#include <unistd.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/host/scenario_host.hpp"

namespace fs = std::filesystem;

namespace {

// Runs python3 compare.py REF CAND [mode]; returns its exit code (0 = all PASS), the report.
int compare(const std::string& ref, const std::string& cand, const std::string& mode,
            std::string& report) {
  const std::string cmd = "python3 " + std::string(ARFDS_SHARED_DIR) +
                          "/reference/nesc/compare.py " + ref + " " + cand + " " + mode + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::array<char, 512> line{};
  report.clear();
  while (fgets(line.data(), line.size(), p)) report += line.data();
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// scenario: scenarios/nesc/<scenario>.lua; case_dir: the NASA folder (and the run's name);
// reference: the NASA sim the tool compares against (sim_05: every column at 100 Hz).
void check_case(const std::string& scenario, const std::string& case_dir, const std::string& reference) {
  const fs::path script = fs::path(ARFDS_SOURCE_DIR) / "scenarios/nesc" / (scenario + ".lua");
  const fs::path out = fs::temp_directory_path() /
                       ("arfds_nesc_" + std::to_string(::getpid())) / scenario;
  fs::remove_all(out);
  arfds::ScenarioOptions o;
  o.out_dir = out;
  o.quiet = true;
  const arfds::ScenarioOutcome r = arfds::run_scenario(script, o);
  INFO(r.error);
  REQUIRE(r.exit_code == 0);
  const fs::path cand = out / case_dir / "record.csv";
  REQUIRE(fs::exists(cand));
  const std::string ref = std::string(ARFDS_SHARED_DIR) + "/reference/nesc/" + case_dir + "/" + reference;
  std::string all, loo;
  const int rc_all = compare(ref, cand.string(), "", all);
  const int rc_loo = compare(ref, cand.string(), "--tol-mode loo", loo);
  std::printf("==== %s (all-sim spread) rc=%d\n%s", case_dir.c_str(), rc_all, all.c_str());
  std::printf("==== %s (one-left-out spread, not asserted) rc=%d\n%s", case_dir.c_str(), rc_loo, loo.c_str());
  INFO(all);
  CHECK(rc_all == 0);
  // Every quantity the reference has must have been compared (none missing in our CSV).
  CHECK(all.find("in reference, not in candidate") == std::string::npos);
  CHECK(all.find("candidate columns not recognised") == std::string::npos);
  fs::remove_all(out);
}

}  // namespace

TEST_CASE("NESC Atmos_01 dropped sphere, WGS-84 rotating (engine scenario)", "[physics][nesc]") {
  check_case("atmos_01", "Atmos_01_DroppedSphere", "Atmos_01_sim_05.csv");
}
TEST_CASE("NESC Atmos_02 tumbling brick (engine scenario)", "[physics][nesc]") {
  check_case("atmos_02", "Atmos_02_TumblingBrickNoDamping", "Atmos_02_sim_05.csv");
}
TEST_CASE("NESC Atmos_04 round non-rotating Earth (engine scenario)", "[physics][nesc]") {
  check_case("atmos_04", "Atmos_04_DroppedSphereRoundNonRotation", "Atmos_04_sim_05.csv");
}
TEST_CASE("NESC Atmos_06 ellipsoidal Earth, drag, no wind (engine scenario)", "[physics][nesc]") {
  check_case("atmos_06", "Atmos_06_DroppedSphereEllipsoidalNoWind", "Atmos_06_sim_05.csv");
}
