// The commands' files and their refusals of bad input: exit 3 with one clear message,
// and no output file written.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../common/command.hpp"

namespace {
const std::string kArfds = ARFDS_BINARY;
const std::string kOrbiter = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml";
const std::string kEntry = " --stop 'h_ft<70000' --stop 'V_fps<1500' --hold guidance.alpha_cmd_deg --hold guidance.bank_cmd_deg ";

using Out = arfds::test::CommandOutput;
Out run(const std::string& args) { return arfds::test::run_command(kArfds + " " + args); }
std::string fresh_dir(const char* name) {
  const auto d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  return d.string();
}
}  // namespace

TEST_CASE("arfds margins writes CSV, JSON and SVG along the entry", "[linear][cli]") {
  const std::string dir = fresh_dir("arfds_linear_margins");
  const Out o = run("margins " + kOrbiter + kEntry + "--break autopilot.elevator.dlec.y --from 1500 --to 1560 --every 30 --bode --out " + dir);
  INFO(o.text);
  REQUIRE(o.rc == 0);
  std::ifstream f(dir + "/margins.csv");
  std::string header, row;
  std::getline(f, header);
  CHECK(header.rfind("t_s,mach,qbar_psf,loop,active,gain_margin_db", 0) == 0);
  int rows = 0;
  while (std::getline(f, row)) ++rows;
  CHECK(rows == 3);
  CHECK(std::filesystem::exists(dir + "/margins.json"));
  CHECK(std::filesystem::exists(dir + "/margins.svg"));
  CHECK(std::filesystem::exists(dir + "/bode_autopilot_elevator_dlec_y_1500.00.csv"));
  CHECK(std::filesystem::exists(dir + "/bode_autopilot_elevator_dlec_y_1500.00.svg"));
}

TEST_CASE("arfds linearize and margins refuse bad input clearly", "[linear][cli][errors]") {
  const std::string dir = fresh_dir("arfds_linear_bad");
  Out o = run("margins " + kOrbiter + kEntry + "--break autopilot.no_such_cmd --at 1500 --out " + dir);
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("break signal 'autopilot.no_such_cmd' does not exist"));
  o = run("margins " + kOrbiter + kEntry + "--break autopilot.elevator.qbar_lt_2 --at 1500 --out " + dir);
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("is not real"));
  o = run("margins " + std::string(ARFDS_SOURCE_DIR) + "/tests/linear/free_input.yaml --break u --at 0 --out " + dir);
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("is a free input"));
  o = run("linearize " + kOrbiter + kEntry + "--at 5000 --input autopilot.elevator.dlec.y --output body.q_deg_s --out " + dir);
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("past the end of the trajectory"));
  o = run("linearize " + kOrbiter + " --at 1e300 --output body.q_deg_s --out " + dir);
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("more than 1e9 steps"));
  o = run("trim " + kOrbiter + " --free autopilot.delr_deg:-5:5 --zero aero.Cm --out " + dir);
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("singular"));
  o = run("margins " + kOrbiter + " --break x --at nan");
  CHECK(o.rc == 2);
  CHECK_FALSE(std::filesystem::exists(dir + "/margins.csv"));
  CHECK_FALSE(std::filesystem::exists(dir + "/linear.json"));
  CHECK_FALSE(std::filesystem::exists(dir + "/trim.json"));
}
