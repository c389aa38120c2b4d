// `arfds check` and `arfds run` on the same bad file give the same first error and the same
// exit code; the root cause comes first (a NaN in the orbiter's CL.csv, not the inputs it
// would have fed); errors Lua raises without a position ("not enough memory", "C stack
// overflow" inside a C function) get the script's file:line. docs/hardening.md.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

struct Cli {
  int rc;
  std::string err;
};

Cli cli(const fs::path& dir, const std::string& args) {
  const auto err = dir / "stderr.txt";
  const std::string cmd = "cd '" + dir.string() + "' && '" ARFDS_BINARY "' " + args + " < /dev/null > /dev/null 2> '" +
                          err.string() + "'";
  const int st = std::system(cmd.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(err)};
}

// The first line of stderr that is not a warning.
std::string first_error(const std::string& err) {
  for (const auto& l : lines(err))
    if (l.find(": warning: ") == std::string::npos) return l;
  return "";
}

const char* kModel =
    "diagram: m\nparameters:\n  V: {value: 1, unit: \"-\", doc: rate}\nblocks:\n"
    "  - {name: c, type: constant, params: {value: V}}\n"
    "  - {name: i, type: integrator, inputs: {u: c}, params: {k: 1, initial: 0}}\n"
    "  - {name: tab, type: lookup, inputs: [i.y], params: {file: t.csv}}\n"
    "  - {name: tf, type: transfer_function, inputs: {u: c}, params: {num: [1], den: [1, 2]}}\n"
    "outputs:\n  y: i.y\n";
const char* kTable = "x,value\n0,0\n1,1\n";

struct Bad {
  const char* what;
  std::string model, table, run_args;
  const char* expect;  // in the first error
  int rc;
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("check and run give the same first error and exit code for the same bad file", "[cli][check][errors]") {
  const std::string m = kModel;
  const std::vector<Bad> cases = {
      {"bad parameter value in the diagram", replace(m, "{value: V}", "{value: abc}"), kTable, "",
       "m.yaml:5:47: error: block 'c': parameter 'value': 'abc' is neither a number", 3},
      {"misspelt parameter", replace(m, "den: [1, 2]", "dem: [1, 2]"), kTable, "",
       "m.yaml:8:5: error: block 'tf': missing parameter 'den'", 3},
      {"unknown signal", replace(m, "inputs: {u: c}, params: {num", "inputs: {u: cc}, params: {num"), kTable, "",
       "unknown signal 'cc' (did you mean: c)", 3},
      {"bad CSV", m, "x,value\n0,0\n1,zz\n", "", "t.csv:3:3: error: field 2 ('zz') is not a finite number", 3},
      {"bad parameter value in the script", m, kTable, "params = {V = 'abc'}", "s.lua:2: params.V must be a number", 3},
      {"misspelt parameter in the script", m, kTable, "params = {VV = 1}",
       "s.lua:2: unknown parameter 'VV' in model 'm' (did you mean: V)", 3},
      {"non-finite parameter in the script", m, kTable, "params = {V = 0/0}", "s.lua:2: parameter 'V' must be finite", 3},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    Workspace w;
    const fs::path d = w.dir / "scen";
    w.write("m.yaml", c.model);
    w.write("t.csv", c.table);
    w.write("s.lua", "local m = arfds.load('m.yaml')\nreturn m:run{" + c.run_args + "}:go(0.1)\n");
    const auto chk = cli(d, "check s.lua");
    const auto run = cli(d, "run s.lua --no-plot --out ../out");
    INFO("check: " << chk.err << "\nrun: " << run.err);
    CHECK(chk.rc == c.rc);
    CHECK(run.rc == c.rc);
    CHECK_THAT(first_error(run.err), Contains(c.expect));
    CHECK(first_error(chk.err) == first_error(run.err));
    CHECK_FALSE(fs::exists(w.dir / "out"));
  }
  // A script's own error() is a run failure in both (exit 1), not an input error.
  Workspace w;
  w.write("own.lua", "local m = arfds.load('cli_model.yaml')\nerror('deliberate')\n");
  const auto chk = cli(w.dir / "scen", "check own.lua"), run = cli(w.dir / "scen", "run own.lua --out ../out");
  CHECK(chk.rc == 1);
  CHECK(run.rc == 1);
  CHECK(first_error(chk.err) == first_error(run.err));
  CHECK_THAT(first_error(run.err), Contains("own.lua:2: deliberate"));
}

TEST_CASE("a NaN in the orbiter's CL.csv is the first and only error, at file:line:column", "[cli][check][errors]") {
  // The orbiter's aero data-base block fails; the subsystem inputs and the '*' wildcard
  // that its outputs would have fed are that block's error, not more of them.
  Workspace w;
  const fs::path d = w.dir / "scen";
  fs::copy(fs::path(ARFDS_SOURCE_DIR) / "models", d / "models", fs::copy_options::recursive);
  const fs::path cl = d / "models/orbiter/data/aero/CL.csv";
  std::string text = slurp(cl);
  const std::string row = "\n1.1,-5,-0.35685\n";  // line 12
  const auto at = text.find(row);
  REQUIRE(at != std::string::npos);
  text.replace(at, row.size(), "\n1.1,-5,nan\n");
  std::ofstream(cl, std::ios::binary) << text;
  const char* expect = "models/orbiter/data/aero/CL.csv:12:8: error: field 3 ('nan') is not a finite number";
  const auto chk = cli(d, "check models/orbiter/orbiter.yaml");
  INFO(chk.err);
  CHECK(chk.rc == 3);
  CHECK_THAT(first_error(chk.err), Contains(expect));
  CHECK_THAT(chk.err, Contains("orbiter.yaml: 1 problem"));
  w.write("s.lua", "return arfds.load('models/orbiter/orbiter.yaml'):run{}:go(1)\n");
  const auto lc = cli(d, "check s.lua"), run = cli(d, "run s.lua --no-plot --out ../out");
  CHECK(lc.rc == 3);
  CHECK(run.rc == 3);
  CHECK_THAT(first_error(run.err), Contains(expect));
  CHECK(first_error(lc.err) == first_error(run.err));
}

TEST_CASE("an unstable transfer function is warned about once, in check and at run set-up", "[cli][check][warning]") {
  Workspace w;
  const fs::path d = w.dir / "scen";
  w.write("m.yaml", replace(kModel, "den: [1, 2]", "den: [1, -2]"));
  w.write("t.csv", kTable);
  w.write("s.lua", "local a = arfds.load('m.yaml')\nlocal b = arfds.load('m.yaml')\na:run{}:go(0.1)\n"
                   "return b:run{}:go(0.1)\n");
  const char* expect = "m.yaml:8:5: warning: block 'tf': unstable: den has the root 2 (positive real part)";
  const auto chk = cli(d, "check m.yaml");
  CHECK(chk.rc == 0);  // a warning is not a problem
  CHECK_THAT(chk.err, Contains(expect));
  for (const std::string args : {"check s.lua", "run s.lua --no-plot --out ../out"}) {
    INFO(args);
    const auto r = cli(d, args);
    CHECK(r.rc == 0);
    CHECK(lines(r.err).size() == 1);  // once, though the script loads the model twice
    CHECK_THAT(r.err, Contains(expect));
  }
}

TEST_CASE("not enough memory and C stack overflow name the script's file:line", "[errors][limits]") {
  Workspace w;
  ScenarioOptions small;
  small.limits.memory_bytes = std::size_t{32} << 20;
  const auto mem = w.run("mem.lua", "local t = {}\nlocal i = 0\nwhile true do\n  i = i + 1\n  t[i] = {i, i, i}\nend\n", small);
  CHECK(mem.exit_code == 1);
  CHECK_THAT(mem.error, Contains("mem.lua:5: not enough memory (the scenario's memory limit of 32 MB"));
  // Raised inside string.gsub (a C function), where Lua gives no position.
  const auto gsub = w.run("cso.lua", "local function f(s) return (string.gsub(s, '.', f)) end\nreturn f('ab')\n");
  CHECK(gsub.exit_code == 1);
  CHECK_THAT(gsub.error, Contains("cso.lua:1: C stack overflow"));
  // Raised in a Lua metamethod: Lua's own position, kept.
  const auto index = w.run("idx.lua", "local mt = {}\nmt.__index = function(t, k) return t[k] end\n"
                                      "return setmetatable({}, mt).x\n");
  CHECK_THAT(index.error, Contains("idx.lua:2: C stack overflow"));
  const auto rep = w.run("rep.lua", "local n = 2^40\nreturn #string.rep('x', n)\n");
  CHECK(rep.exit_code == 1);
  CHECK_THAT(rep.error, Contains("rep.lua:2: "));
}
