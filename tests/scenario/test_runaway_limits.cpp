// Runaways that must end on the limits (issue 28, findings 3-4; docs/hardening.md
// "Guarantees"): Lua finalizers, loops inside C library functions, every(1e-300), an
// absurd step rate, go() with no end, a Monte Carlo case that never ends, unbounded
// output and runs whose C++ memory Lua did not see. Cases that could hang run through
// the `arfds` binary under coreutils `timeout -s KILL`, so a regression fails one case.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "engine/host/montecarlo/driver.hpp"
#include "montecarlo_test_util.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

struct Cli {
  int rc;  // 124 = killed by timeout
  std::string out, err;
  double seconds;
};

Cli arfds_cli(const Workspace& w, const std::string& args, int limit_s) {
  const auto out = w.dir / "stdout.txt", err = w.dir / "stderr.txt";
  const std::string cmd = "cd '" + (w.dir / "scen").string() + "' && timeout -s KILL " + std::to_string(limit_s) +
                          " '" ARFDS_BINARY "' " + args + " < /dev/null > '" + out.string() + "' 2> '" +
                          err.string() + "'";
  const auto t0 = std::chrono::steady_clock::now();
  const int st = std::system(("bash -c \"" + cmd + "\"").c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  if (rc == 137) rc = 124;
  return {rc, slurp(out), slurp(err), s};
}

const char* kModel = "diagram: m\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\n"
                     "  - {name: i, type: integrator, inputs: {u: c}, params: {k: 1, initial: 0}}\n"
                     "outputs:\n  y: i.y\n";

}  // namespace

TEST_CASE("a __gc finalizer is refused in run, check and params", "[limits][lua]") {
  // Lua runs finalizers with its hooks off: an endless loop in one was outside every limit.
  Workspace w;
  w.write("gc.lua", "setmetatable({}, {__gc = function() while true do end end})\ncollectgarbage()\nreturn 1\n");
  for (const std::string cmd : {"run gc.lua --out ../out/gc", "check gc.lua", "params gc.lua"}) {
    INFO(cmd);
    const auto c = arfds_cli(w, cmd, 30);
    CHECK(c.rc != 124);
    CHECK(c.rc != 0);
    CHECK_THAT(c.err, Contains("gc.lua:1:") && Contains("__gc finalizers are not available"));
  }
  // A metatable without __gc is unaffected, and its other metamethods work.
  const auto ok = w.run("mt.lua", "local t = setmetatable({}, {__index = function() return 7 end})\nreturn t.x\n");
  CHECK(ok.exit_code == 0);
  CHECK(ok.results_json == "7");
}

TEST_CASE("loops inside C library functions are bounded", "[limits][lua]") {
  Workspace w;
  // table.move of 2^50 elements: charged to the instruction budget before it starts.
  w.write("move.lua", "local t = {}\ntable.move(t, 1, 2^50, 2)\nreturn 1\n");
  auto c = arfds_cli(w, "run move.lua --out ../out/move", 30);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("move.lua:2:") && Contains("instruction budget"));
  CHECK(c.seconds < 20);
  // table.move within the budget still moves.
  auto r = w.run("move_ok.lua", "local t = {1, 2, 3}\ntable.move(t, 1, 3, 2)\nreturn t[4] * 100 + t[2]\n");
  CHECK(r.results_json == "301");
  // string.rep of an empty string 2^50 times is "" at once (Lua's loop ran 2^50 times).
  r = w.run("rep.lua", "return #string.rep('', 2^50) + #(''):rep(2^50, '') + #string.rep('ab', 3, ',')\n");
  CHECK(r.exit_code == 0);
  CHECK(r.results_json == "8");  // "ab,ab,ab"
}

TEST_CASE("every(dt) with a dt far below the step is an error, not a spin", "[limits][lua]") {
  Workspace w;
  w.write("m.yaml", kModel);
  w.write("every.lua", "local r = arfds.load('m.yaml'):run{}\nr:every(1e-300, function() end)\nreturn r:go(1)\n");
  const auto c = arfds_cli(w, "run every.lua --out ../out/every", 30);
  CHECK(c.rc == 1);  // refused when go() starts: a run failure
  CHECK_THAT(c.err, Contains("every(dt): dt = 1e-300 s is too short"));
  // A dt shorter than the step, but countable, fires once a step (as before); a dt of
  // 3 steps fires every third step.
  const auto r = w.run("every_ok.lua",
                       "local r = arfds.load('m.yaml'):run{steps_per_second = 10}\n"
                       "local n, k = 0, 0\n"
                       "r:every(0.001, function() n = n + 1 end)\n"
                       "r:every(0.3, function() k = k + 1 end)\n"
                       "r:go(1)\nreturn {n = n, k = k}\n");
  REQUIRE(r.exit_code == 0);
  CHECK(r.results_json == "{\"k\": 4, \"n\": 11}");  // t = 0..1 s: 11 steps; 0, 0.3, 0.6, 0.9
}

TEST_CASE("steps_per_second above 1e6 is refused when the run is made", "[limits][lua]") {
  Workspace w;
  w.write("m.yaml", kModel);
  const auto r = w.run("fast.lua", "local r = arfds.load('m.yaml'):run{steps_per_second = 1e300}\nreturn r:go(1)\n");
  CHECK(r.exit_code != 0);
  CHECK_THAT(r.error, Contains("fast.lua:1:") && Contains("above the limit of 1e6"));
}

TEST_CASE("go() with no t_max and no stop condition is an error", "[limits][lua]") {
  Workspace w;
  w.write("m.yaml", kModel);
  auto r = w.run("go.lua", "local r = arfds.load('m.yaml'):run{}\nreturn r:go()\n");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("go.lua:2:") && Contains("no t_max and no stop condition"));
  // With a stop condition, go() runs to it.
  r = w.run("go_stop.lua",
            "local r = arfds.load('m.yaml'):run{steps_per_second = 10}\n"
            "r:stop_when('y1', {signal = 'y', above = 1})\nreturn r:go().stop_reason\n");
  CHECK(r.exit_code == 0);
  CHECK(r.results_json == "\"y1\"");
}

TEST_CASE("the default limits are finite and reported when hit", "[limits][lua]") {
  // Defaults (docs/hardening.md "Limits"): 3600 s wall clock per script, 600 s per Monte
  // Carlo case, 2 GiB of output, 1 GiB of memory (Lua state and runs), 1e9 instructions.
  CHECK(ScenarioOptions{}.time_limit_s == 3600.0);
  CHECK(mc::StudyOptions{}.case_time_limit_s == 600.0);
  CHECK(SandboxLimits{}.output_bytes == (std::uint64_t{2} << 30));
  CHECK(SandboxLimits{}.memory_bytes == (std::size_t{1} << 30));
  Workspace w;
  w.write("m.yaml", kModel);
  // Output: a script writing its own file, and a record, past a 1 MB limit.
  ScenarioOptions o;
  o.limits.output_bytes = 1 << 20;
  auto r = w.run("write.lua",
                 "local f = io.open('big.txt', 'w')\nfor i = 1, 100000 do f:write(string.rep('x', 100)) end\n"
                 "f:close()\nreturn 1\n",
                 o);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("write.lua:2:") && Contains("output limit of 1 MB reached"));
  CHECK_FALSE(fs::exists(w.out()));
  r = w.run("record.lua",
            "local r = arfds.load('m.yaml'):run{steps_per_second = 1000}\nr:record{signals = {'y'}}\n"
            "return r:go(1000).t\n",
            o);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("record.lua:3:") && Contains("output limit of 1 MB reached"));
  CHECK_FALSE(fs::exists(w.out()));
  // Within the limit: the same record for 10 s.
  r = w.run("record_ok.lua",
            "local r = arfds.load('m.yaml'):run{steps_per_second = 1000}\nr:record{signals = {'y'}}\n"
            "return r:go(10).t\n",
            o);
  CHECK(r.exit_code == 0);
}

TEST_CASE("runs count against the memory limit, and unreachable runs are freed", "[limits][lua]") {
  // Each run's simulation lives in C++; 200,000 runs once reached 635 MB under a 64 MB limit.
  Workspace w;
  w.write("m.yaml", kModel);
  ScenarioOptions o;
  o.limits.memory_bytes = std::size_t{64} << 20;
  auto r = w.run("keep.lua",
                 "local m = arfds.load('m.yaml')\nlocal t = {}\n"
                 "for i = 1, 20000 do t[i] = m:run{} end\nreturn #t\n",
                 o);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("keep.lua:3:") && Contains("not enough memory"));
  r = w.run("drop.lua",
            "local m = arfds.load('m.yaml')\nfor i = 1, 20000 do local x = m:run{} end\nreturn 1\n", o);
  CHECK(r.exit_code == 0);
}

TEST_CASE("montecarlo: a case past its time limit is a failed row; the study finishes", "[limits][montecarlo]") {
  using namespace arfds::montecarlo_test;
  Dir d;
  write_limit_study(d.p, "if c.index == 1 then return run:go(1/0) end");
  std::string log;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = sh("timeout -s KILL 60 " + mc_cmd(d.p / "study.lua", "--runs 3 --seed 1 --jobs 1 --case-time-limit 1 "
                                                                      "--no-plot --quiet --out " + (d.p / "mc").string()),
                    &log);
  INFO(log);
  CHECK(rc == 0);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 50);
  const std::string csv = slurp(d.p / "mc" / "runs.csv");
  CHECK_THAT(csv, Contains("time limit of 1 s reached"));
  std::size_t ok_rows = 0;
  for (const auto& l : lines(csv)) ok_rows += l.find(",t_max") != std::string::npos;
  CHECK(ok_rows == 2);
}

// A case in C code that never returns to Lua (the Lua hook cannot fire there, and run:go
// is not running): the study's watchdog writes it as a failed row 1 s past a 1 s limit, a
// new worker flies the other cases, the result files and the journal are written, and the
// process exits 1 (the stuck thread cannot be stopped). A resume does not run it again.
TEST_CASE("montecarlo: a case stuck in C code is a failed row; the study is written and exits 1",
          "[limits][montecarlo]") {
  using namespace arfds::montecarlo_test;
  Dir d;
  write_limit_study(d.p, stuck_case(0));
  const std::string args = "--runs 3 --seed 1 --jobs 1 --case-time-limit 1 --no-plot --quiet --out " + (d.p / "mc").string();
  std::string log;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = sh("timeout -s KILL 60 " + mc_cmd(d.p / "study.lua", args), &log);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(log);
  CHECK(rc == 1);
  CHECK(wall < 30);  // 1 s limit + 1 s grace, then the two other cases
  CHECK_THAT(log, Contains("run000000") && Contains("process ends"));
  const std::string csv = slurp(d.p / "mc" / "runs.csv");
  INFO(csv);
  CHECK_THAT(csv, Contains("0,fail,\"error: time limit of 1 s reached: stuck in C code (string.find?)"));
  check_limit_study_written(d.p / "mc");
  // The journal holds the row: a resume runs nothing, exits 0, and keeps the same files.
  const int rc2 = sh(mc_cmd(d.p / "study.lua", args), &log);
  INFO(log);
  CHECK(rc2 == 0);
  CHECK_THAT(log, Contains("ran 0 now, 3 from the journal"));
  CHECK(slurp(d.p / "mc" / "runs.csv") == csv);
}

TEST_CASE("montecarlo: absurd run counts and repeated or out-of-range indices are usage errors", "[limits][montecarlo]") {
  using namespace arfds::montecarlo_test;
  Dir d;
  write(d.p / "s.lua", "return {}\n");
  std::string log;
  CHECK(sh(mc_cmd(d.p / "s.lua", "--runs 4294967297 --seed 1"), &log) == 2);
  CHECK_THAT(log, Contains("--runs takes a count from 1 to 10000000"));
  CHECK(sh(mc_cmd(d.p / "s.lua", "--runs 4 --seed 1 --only 1,1,1"), &log) == 2);
  CHECK_THAT(log, Contains("--only lists run 1 more than once"));
  CHECK(sh(mc_cmd(d.p / "s.lua", "--runs 4 --seed 1 --keep-history 99"), &log) == 2);
  CHECK_THAT(log, Contains("--keep-history 99: runs are 0..3"));
}
