// model:trim{...} and model:linearize{...} in a Lua scenario (linear/lua_linear.cpp): the
// scenario tests/linear/lua_linear.lua checks its results against hand solutions and fails
// (error) on a mismatch; a misspelt option is refused by name.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../common/command.hpp"

namespace {
using Out = arfds::test::CommandOutput;
Out run(const std::string& args) { return arfds::test::run_command(std::string(ARFDS_BINARY) + " " + args); }
}  // namespace

TEST_CASE("model:trim and model:linearize from a scenario", "[linear][lua]") {
  const auto dir = std::filesystem::temp_directory_path() / "arfds_linear_lua";
  std::filesystem::remove_all(dir);
  const Out o = run("run " ARFDS_SOURCE_DIR "/tests/linear/lua_linear.lua --out " + dir.string());
  INFO(o.text);
  CHECK(o.rc == 0);
  CHECK_THAT(o.text, Catch::Contains("trim: de "));
  CHECK_THAT(o.text, Catch::Contains("poles -0.4 +- 1.959592j found"));
  const Out bad = run("run " ARFDS_SOURCE_DIR "/tests/linear/lua_linear_bad.lua --out " + dir.string() + "_bad");
  INFO(bad.text);
  CHECK(bad.rc != 0);
  CHECK_THAT(bad.text, Catch::Contains("model:trim: unknown option 'forse'"));
}

TEST_CASE("run:report{margins} puts the margins chart in report.html", "[linear][lua][report]") {
  const auto dir = std::filesystem::temp_directory_path() / "arfds_linear_lua_report";
  std::filesystem::remove_all(dir);
  const Out o = run("run " ARFDS_SOURCE_DIR "/tests/linear/lua_margins_report.lua --out " + dir.string());
  INFO(o.text);
  REQUIRE(o.rc == 0);
  // The CSV has the three points of the pitch loop, with margins the command gives too.
  std::ifstream csv(dir / "entry" / "margins.csv");
  REQUIRE(csv);
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  while (std::getline(csv, line))
    if (line.find("autopilot.elevator.dlec.y") != std::string::npos) ++rows;
  CHECK(rows == 3);
  const Out cmd = run("margins " ARFDS_SOURCE_DIR "/models/orbiter/orbiter.yaml --stop 'h_ft<70000' --stop 'V_fps<1500' "
                      "--hold guidance.alpha_cmd_deg --hold guidance.bank_cmd_deg --break autopilot.elevator.dlec.y --at 1530 --out " +
                      (dir / "cmd").string());
  REQUIRE(cmd.rc == 0);
  std::ifstream a(dir / "entry" / "margins.csv"), b(dir / "cmd" / "margins.csv");
  std::string la, lb, mid;
  std::getline(a, la);
  std::getline(a, la);
  std::getline(a, mid);  // t = 1530
  std::getline(b, lb);
  std::getline(b, lb);
  CHECK(mid == lb);
  // report.html: the section and the chart's SVG inline, once.
  std::ifstream html(dir / "entry" / "report.html");
  REQUIRE(html);
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  const auto at = page.find("<h2 id=\"margins\">Loop margins: entry</h2>");
  REQUIRE(at != std::string::npos);
  const auto svg = page.find("<figure class=\"margins\"><svg", at);
  CHECK(svg != std::string::npos);
  const auto end = page.find("</figure>", svg);
  REQUIRE(end != std::string::npos);
  CHECK(page.find("</svg>", svg) < end);
  CHECK(page.find("autopilot.elevator.dlec.y", svg) < end);
  CHECK(page.find("@@MARGINS@@") == std::string::npos);
  // The Bode and Nichols charts at 1530 s, the same file the command writes with --bode.
  CHECK(std::filesystem::exists(dir / "entry" / "bode_autopilot_elevator_dlec_y_1530.00.svg"));
  const auto bode = page.find("<figure class=\"bode\"><svg", end);
  REQUIRE(bode != std::string::npos);
  CHECK(page.find("t = 1530.00 s: Bode and Nichols", bode) != std::string::npos);
}
