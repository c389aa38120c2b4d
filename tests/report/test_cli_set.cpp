// `arfds run --set NAME=VALUE[UNIT]` (issue 27.5): a value with a unit of the
// parameter's kind is converted to the parameter's unit (12 in = 1 ft, exactly as the
// definitions of the units give it) and recorded in the manifest; a unit of another
// kind, an unknown parameter or a malformed value is refused with a message naming it;
// and `arfds signals` lists each signal with its unit and producing block.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/report/report_test_util.hpp"
#include "tests/scenario/json_read.hpp"

namespace fs = std::filesystem;
namespace tj = arfds::test_json;

namespace {

int sh(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

}  // namespace

TEST_CASE("cli: --set converts units of the parameter's kind, refuses others, and is in the manifest") {
  const fs::path dir = arfds::report_test::fresh_dir("arfds_test_cli_set", "set");
  const fs::path lua = dir / "short.lua";
  {
    std::ofstream f(lua);
    f << "local model = arfds.load(\"" << ARFDS_SOURCE_DIR << "/models/orbiter/orbiter.yaml\")\n"
      << "local run = model:run{name = \"short\", params = {XOFF = 0.5}}\n"
      << "return run:go(0.2)\n";
  }
  const std::string bin = ARFDS_BINARY;
  const fs::path err = dir / "err.txt";
  auto run = [&](const std::string& args, const std::string& out) {
    return sh(bin + " run " + lua.string() + " -q --no-plot --out " + (dir / out).string() + " " + args + " 2> " +
              err.string());
  };
  auto param = [&](const std::string& out, const std::string& name) {
    const tj::Value m = tj::parse(arfds::report_test::slurp(dir / out / "short/manifest.json"));
    for (const auto& p : m["parameters"].arr)
      if (p["name"].str == name) return p["value"].num;
    return -1e300;
  };
  // 12 in = 1 ft exactly (1 in = 0.0254 m, 1 ft = 0.3048 m); it wins over the script's 0.5.
  REQUIRE(run("--set XOFF=12in --set HAIC=121.92km", "a") == 0);
  CHECK(param("a", "XOFF") == 12 * (0.0254 / 0.3048));
  CHECK(std::abs(param("a", "XOFF") - 1.0) < 1e-15);
  CHECK(std::abs(param("a", "HAIC") - 400000.0) < 1e-9);
  const tj::Value m = tj::parse(arfds::report_test::slurp(dir / "a/short/manifest.json"));
  REQUIRE(m["command_line_set"].arr.size() == 2);
  CHECK(m["command_line_set"][0]["name"].str == "XOFF");
  CHECK(m["command_line_set"][0]["given"].str == "12in");
  CHECK(m["command_line_set"][0]["unit"].str == "ft");
  // No unit: the parameter's own.
  REQUIRE(run("--set XOFF=0.25", "b") == 0);
  CHECK(param("b", "XOFF") == 0.25);
  // Refused: a unit of another kind, an unknown parameter, a malformed value.
  CHECK(run("--set XOFF=12deg", "c") != 0);
  CHECK(arfds::report_test::slurp(err).find("--set XOFF=12deg: 'deg' cannot be converted to XOFF's unit 'ft'") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(dir / "c"));
  CHECK(run("--set NOSUCH=1", "d") != 0);
  CHECK(arfds::report_test::slurp(err).find("no parameter 'NOSUCH'") != std::string::npos);
  CHECK(run("--set XOFF=twelve", "e") == 2);
  CHECK(arfds::report_test::slurp(err).find("--set takes NAME=VALUE[UNIT]") != std::string::npos);
}

TEST_CASE("cli: arfds signals lists every signal with unit and producing block") {
  const fs::path dir = arfds::report_test::fresh_dir("arfds_test_cli_set", "signals");
  const fs::path out = dir / "signals.txt";
  REQUIRE(sh(std::string(ARFDS_BINARY) + " signals " + ARFDS_SOURCE_DIR + "/models/orbiter/orbiter.yaml > " +
             out.string()) == 0);
  const std::string s = arfds::report_test::slurp(out);
  // A signal produced by a block, with its unit.
  const auto at = s.find("\nautopilot.delr_deg ");
  REQUIRE(at != std::string::npos);
  const std::string line = s.substr(at + 1, s.find('\n', at + 1) - at - 1);
  CHECK(line.find(" deg ") != std::string::npos);
  CHECK(line.find("(") != std::string::npos);  // the producing block's type
  // Its count line agrees with the lines listed.
  const auto n = std::stoul(s.substr(s.find("): ") + 3));
  std::size_t lines = 0;
  for (char c : s) lines += c == '\n';
  CHECK(lines == n + 2);
  CHECK(sh(std::string(ARFDS_BINARY) + " signals /nonexistent.yaml 2> /dev/null") == 3);
}
