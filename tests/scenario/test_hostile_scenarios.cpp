// Hostile scenarios (issue 8, docs/hardening.md): numerical faults, runaway
// scripts and memory bombs, run through the `arfds` binary under a wall-clock
// limit (coreutils `timeout`) so a hang fails the test instead of blocking CI;
// and determinism: the nominal entry twice, byte for byte.
//
// The four cases once tagged [.pending] (runaway loop, no-end run and pattern
// match, memory cap, files kept on a NaN) pass since the limits and fault
// handling of docs/hardening.md; they run by default.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

struct Cli {
  int rc;  // 124 = killed by timeout
  std::string out, err;
  double seconds;
};

// `arfds ARGS` in the workspace's scen folder, killed after `limit_s`;
// `ulimit_kb` > 0 caps its virtual memory (not under ASan, which reserves terabytes).
Cli arfds_cli(const Workspace& w, const std::string& args, int limit_s, long ulimit_kb = 0) {
  const auto out = w.dir / "stdout.txt", err = w.dir / "stderr.txt";
  std::string cmd = "cd '" + (w.dir / "scen").string() + "' && ";
  if (ulimit_kb > 0 && !kAsan) cmd += "ulimit -v " + std::to_string(ulimit_kb) + " && ";
  cmd += "timeout -s KILL " + std::to_string(limit_s) + " '" ARFDS_BINARY "' " + args + " < /dev/null > '" +
         out.string() + "' 2> '" + err.string() + "'";
  const auto t0 = std::chrono::steady_clock::now();
  const int st = std::system(("bash -c \"" + cmd + "\"").c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  if (rc == 137) rc = 124;  // timeout -s KILL reports 128+9
  return {rc, slurp(out), slurp(err), s};
}

// Real block types only (the binary has no test blocks): y = H0 - t, then sqrt(y),
// which turns NaN once y < 0.
const char* kSqrtModel = R"YAML(diagram: sqrt_fall
parameters:
  H0: {value: 1.05, unit: ft, doc: initial height}
  IDELT: {value: 10, unit: 1/s, doc: steps per second}
run_options: {steps_per_second: IDELT}
blocks:
  - {name: sink, type: constant, params: {value: -1}}
  - {name: h, type: integrator, inputs: {u: sink}, params: {k: 1, initial: H0}}
  - {name: root, type: expression, inputs: {a: h}, params: {expr: "sqrt(a)"}}
outputs:
  h_ft: h.y
  r: root.y
)YAML";

bool any_partial(const fs::path& dir) {
  if (!fs::exists(dir)) return false;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".partial-") != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("a NaN ends the run with the signal, block and time, and keeps the files up to it",
          "[hostile][nan]") {
  Workspace w;
  w.write("sqrt.yaml", kSqrtModel);
  const auto r = w.run("nan.lua", R"(
    local run = arfds.load("sqrt.yaml"):run{name = "fall", steps_per_second = 10}
    run:record{signals = {"h_ft", "r"}}
    return run:go(5)
  )");
  // h = 1.05 - t is first negative at t = 1.1 s (step 11 at 10 steps/s).
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("root.y") && Contains("block 'root'") && Contains("expression"));
  CHECK_THAT(r.error, Contains("t = 1.1 s"));
  // The script did not catch the fault: the output is kept all the same
  // (docs/hardening.md), complete files only, marked as a failure.
  CHECK(r.partial_output);
  const auto rows = lines(slurp(w.out() / "fall" / "record.csv"));
  REQUIRE(rows.size() == 12);  // header, t = 0.0 .. 1.0
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto c = split(rows[i], ',');
    REQUIRE(c.size() == 3);
    CHECK(std::stod(c[0]) == Approx(0.1 * static_cast<double>(i - 1)));
    CHECK(std::stod(c[1]) == Approx(1.05 - 0.1 * static_cast<double>(i - 1)).margin(1e-9));
    CHECK(std::isfinite(std::stod(c[2])));
  }
  const std::string manifest = slurp(w.out() / "fall" / "manifest.json");
  CHECK_THAT(manifest, Contains("\"stop_reason\": \"fault\"") && Contains("\"fault\": \"t = 1.1 s"));
  const std::string events = slurp(w.out() / "fall" / "events.jsonl");
  CHECK_THAT(events, Contains("\"kind\":\"fault\""));
  CHECK_THAT(slurp(w.out() / "results.json"), Contains("\"error\"") && Contains("root.y"));
  CHECK_FALSE(any_partial(w.out().parent_path()));
  CHECK_FALSE(any_partial(w.out()));
  CHECK_FALSE(fs::exists(w.out() / "fall" / "record.csv.partial"));

  // Any other failure still leaves nothing: here the script fails after the fault was caught.
  Workspace w2;
  w2.write("sqrt.yaml", kSqrtModel);
  const auto r2 = w2.run("nan2.lua", R"(
    local run = arfds.load("sqrt.yaml"):run{name = "fall", steps_per_second = 10}
    pcall(run.go, run, 5)
    error("something else")
  )");
  CHECK(r2.exit_code == 1);
  CHECK_FALSE(r2.partial_output);
  CHECK_THAT(r2.error, Contains("something else"));
  CHECK_FALSE(fs::exists(w2.out()));
}

TEST_CASE("arfds run prints the fault and where the kept output is", "[hostile][nan]") {
  Workspace w;
  w.write("sqrt.yaml", kSqrtModel);
  w.write("nan.lua", "local run = arfds.load('sqrt.yaml'):run{name = 'fall', steps_per_second = 10}\n"
                     "run:record{signals = {'h_ft'}, every = 0.4}\nreturn run:go(5)\n");
  const auto c = arfds_cli(w, "run nan.lua --out ../out/nan --no-plot", 60);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("block 'root'") && Contains("output (incomplete"));
  // Recorded every 0.4 s: rows at 0, 0.4, 0.8, and the last finite state, 1.0
  // (written as for any stop).
  const auto rows = lines(slurp(w.dir / "out" / "nan" / "fall" / "record.csv"));
  REQUIRE(rows.size() == 5);
  CHECK(std::stod(split(rows.back(), ',')[0]) == Approx(1.0));
  CHECK(std::stod(split(rows.back(), ',')[1]) == Approx(0.05).margin(1e-9));
  // A kept output is an arfds output: the next run replaces it.
  w.write("ok.lua", "return 1\n");
  CHECK(arfds_cli(w, "run ok.lua --out ../out/nan --no-plot", 60).rc == 0);
  CHECK_FALSE(fs::exists(w.dir / "out" / "nan" / "fall"));
}

TEST_CASE("a run stopped by a NaN keeps its files up to the last finite state", "[hostile][nan]") {
  Workspace w;
  w.write("sqrt.yaml", kSqrtModel);
  const auto r = w.run("nan.lua", R"(
    local run = arfds.load("sqrt.yaml"):run{name = "fall", steps_per_second = 10}
    run:record{signals = {"h_ft", "r"}}
    local ok, err = pcall(run.go, run, 5)
    return {ok = ok, err = tostring(err)}
  )");
  REQUIRE(r.exit_code == 0);
  const auto rows = lines(slurp(w.out() / "fall" / "record.csv"));
  REQUIRE(rows.size() >= 3);
  const auto last = split(rows.back(), ',');
  // The last recorded state is t = 1.0 s, h = 0.05 ft, sqrt = 0.2236: the last finite one.
  CHECK(std::stod(last[0]) == Approx(1.0));
  CHECK(std::stod(last[1]) == Approx(0.05).margin(1e-9));
  CHECK(std::stod(last[2]) == Approx(std::sqrt(0.05)).epsilon(1e-6));
  CHECK_THAT(slurp(w.out() / "fall" / "manifest.json"), Contains("\"fault\"") && Contains("root.y"));
}

TEST_CASE("deep Lua recursion and impossible allocations are clean errors", "[hostile][lua]") {
  Workspace w;
  w.write("recurse.lua", "local function f(n) return 1 + f(n + 1) end\nreturn f(1)\n");
  auto c = arfds_cli(w, "run recurse.lua --out ../out/recurse", 60);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("stack overflow"));
  CHECK_FALSE(fs::exists(w.dir / "out" / "recurse"));

  // A single string is capped by Lua (string.rep: "resulting string too large").
  w.write("huge.lua", "return #string.rep('x', 1 << 40)\n");
  c = arfds_cli(w, "run huge.lua --out ../out/huge", 60);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("too large"));
  // 1000 strings of 32 MiB, more than the 400 MB the process is allowed here:
  // the allocation fails inside Lua and the script ends with Lua's error.
  // Under ASan a cap on virtual memory cannot be used, so only the plain build checks it.
  if (!kAsan) {
    w.write("rep.lua", "local t = {}\nfor i = 1, 1000 do t[i] = string.rep('x', 1 << 25) .. i end\nreturn #t\n");
    c = arfds_cli(w, "run rep.lua --out ../out/rep", 120, 400000);
    CHECK(c.rc == 1);
    CHECK_THAT(c.err, Contains("not enough memory"));
    CHECK_FALSE(fs::exists(w.dir / "out" / "rep"));
  }
}

TEST_CASE("a scenario that loops forever is stopped with a clear error", "[hostile][lua]") {
  Workspace w;
  w.write("loop.lua", "while true do end\n");
  const auto c = arfds_cli(w, "run loop.lua --out ../out/loop", 20);
  INFO(c.err);
  CHECK(c.rc == 1);  // not 124: the timeout killed it
  CHECK_THAT(c.err, Contains("instruction"));
  CHECK_FALSE(fs::exists(w.dir / "out" / "loop"));
}

TEST_CASE("a run with no end and a runaway pattern match are stopped", "[hostile][lua]") {
  // Neither is Lua code the instruction hook sees: run:go(inf) loops in the
  // engine, string.find backtracks in C (O(n^4) here). Only a wall-clock limit
  // (docs/hardening.md) ends them; the limit is given on the command line.
  Workspace w;
  w.write("model.yaml", "diagram: m\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\n");
  w.write("forever.lua", "local r = arfds.load('model.yaml'):run{}\nreturn r:go(1/0)\n");
  auto c = arfds_cli(w, "run forever.lua --time-limit 2 --out ../out/forever", 20);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("time limit"));
  CHECK_FALSE(fs::exists(w.dir / "out" / "forever"));
  w.write("pattern.lua", "return string.find(string.rep('a', 30000), '.-.-.-.-b')\n");
  c = arfds_cli(w, "run pattern.lua --time-limit 2 --out ../out/pattern", 20);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("time limit"));
  // The watchdog ended it (C code never returned to Lua): it removed the staging folder first.
  CHECK_THAT(c.err, Contains("process ended"));
  CHECK(c.seconds >= 2.0 + kWatchdogGraceSeconds - 0.5);
  CHECK_FALSE(fs::exists(w.dir / "out" / "pattern"));
  CHECK_FALSE(any_partial(w.dir / "out"));
}

TEST_CASE("a scenario's memory is capped below the machine's", "[hostile][lua]") {
  Workspace w;
  // 1 GiB in four strings: what the machine can give, far above any scenario's need.
  w.write("bomb.lua", "local t = {}\nfor i = 1, 4 do t[i] = string.rep('x', 1 << 28) .. i end\nreturn #t\n");
  const auto c = arfds_cli(w, "run bomb.lua --out ../out/bomb", 60, 8000000);
  INFO(c.err);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("not enough memory"));
}

TEST_CASE("the instruction budget is exact to the hook interval, configurable, and not swallowed by pcall",
          "[hostile][lua]") {
  Workspace w;
  // A numeric for loop costs at least one VM instruction (FORLOOP) per iteration.
  ScenarioOptions o;
  o.limits.instructions = 1'000'000;
  auto r = w.run("small.lua", "local n = 0\nfor i = 1, 100000 do n = n + 1 end\nreturn n\n", o);
  CHECK(r.exit_code == 0);
  CHECK(r.results_json == "100000");
  r = w.run("big.lua", "local n = 0\nfor i = 1, 2000000 do n = n + 1 end\nreturn n\n", o);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("instruction budget of 1000000 instructions") && Contains("big.lua:2"));
  CHECK(slurp(w.out() / "results.json") == "100000\n");  // the failed script replaced nothing
  // Caught and retried forever: once tripped, the budget error repeats at every instruction.
  r = w.run("retry.lua", "while true do pcall(function() while true do end end) end\n", o);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("instruction budget"));
  // 0 = no budget.
  o.limits.instructions = 0;
  r = w.run("big0.lua", "local n = 0\nfor i = 1, 2000000 do n = n + 1 end\nreturn n\n", o);
  CHECK(r.exit_code == 0);
  // The command line option; a bad value is a usage error.
  w.write("cli.lua", "local n = 0\nfor i = 1, 2000000 do n = n + 1 end\nreturn n\n");
  auto c = arfds_cli(w, "run cli.lua --instruction-limit 100000 --out ../out/cli --no-plot", 60);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("instruction budget of 100000"));
  CHECK(arfds_cli(w, "run cli.lua --instruction-limit 1e9 --out ../out/cli --no-plot", 60).rc == 0);
  CHECK(arfds_cli(w, "run cli.lua --instruction-limit -5 --out ../out/cli", 60).rc == 2);
  CHECK(arfds_cli(w, "run cli.lua --time-limit -1 --out ../out/cli", 60).rc == 2);
  CHECK(arfds_cli(w, "run cli.lua --time-limit 0 --out ../out/cli --no-plot", 60).rc == 0);  // 0 = none
  CHECK(arfds_cli(w, "run cli.lua --time-limit abc --out ../out/cli", 60).rc == 2);
  CHECK(arfds_cli(w, "run cli.lua --memory-limit 1.5 --out ../out/cli", 60).rc == 2);
  // The real scenarios stay far below the default budget (each < 5e7 instructions,
  // docs/hardening.md); the regression suite runs them with the default.
  CHECK(SandboxLimits::kDefaultInstructions >= 20 * 50'000'000ull);
}

TEST_CASE("the memory cap is configurable and a pure-Lua loop obeys the time limit", "[hostile][lua]") {
  Workspace w;
  ScenarioOptions o;
  o.limits.memory_bytes = std::size_t{64} << 20;
  // 100 MB in one string: over a 64 MiB cap, far under the machine's memory.
  auto r = w.run("big.lua", "return #string.rep('x', 100000000)\n", o);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("not enough memory"));
  r = w.run("fits.lua", "return #string.rep('x', 10000000)\n", o);
  CHECK(r.exit_code == 0);
  CHECK(r.results_json == "10000000");
  w.write("m.lua", "return #string.rep('x', 100000000)\n");
  // Beside w.out(), not inside it: w.out() is replaced by the runs below, and an entry
  // its marker does not list would keep it from being replaced.
  CHECK_THAT(arfds_cli(w, "run m.lua --memory-limit 64 --out ../cli_out/m", 60).err, Contains("not enough memory"));
  CHECK(arfds_cli(w, "run m.lua --memory-limit 256 --out ../cli_out/m --no-plot", 60).rc == 0);

  // No instruction budget: only the wall clock stops this loop, through the Lua hook.
  ScenarioOptions t;
  t.limits.instructions = 0;
  t.time_limit_s = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  r = w.run("spin.lua", "while true do end\n", t);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("time limit of 1 s reached"));
  CHECK(s >= 1.0);
  CHECK(s < 4.0);  // the watchdog (limit + 5 s) did not have to act
}

TEST_CASE("a staging folder left by a killed arfds is removed by the next run", "[hostile]") {
  Workspace w;
  // A process that no longer exists: fork a child that exits at once and use its pid.
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  REQUIRE(dead > 0);
  ::waitpid(dead, nullptr, 0);
  const fs::path stale = w.dir / "out" / (".r.partial-" + std::to_string(dead) + "-1");
  const fs::path alive = w.dir / "out" / (".r.partial-" + std::to_string(::getppid()) + "-1");  // a live process
  fs::create_directories(stale / "run");
  fs::create_directories(alive);
  std::ofstream(stale / "run" / "record.csv.partial") << "t [s]\n0\n";
  w.write("r.lua", "return 1\n");
  const auto c = arfds_cli(w, "run r.lua --out ../out/r --no-plot", 60);
  CHECK(c.rc == 0);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(alive));  // another arfds may still be writing there
  CHECK(fs::exists(w.dir / "out" / "r" / "results.json"));
}

TEST_CASE("the nominal entry is bit-identical across runs", "[hostile][determinism]") {
  Workspace w;
  const fs::path scen = fs::path(ARFDS_SOURCE_DIR) / "scenarios" / "nominal_entry.lua";
  const int limit = kAsan ? 900 : 300;
  // --no-plot: the run report names the folder it is in; the data files are compared.
  const auto a = arfds_cli(w, "run '" + scen.string() + "' --out ../out/a --no-plot", limit);
  const auto b = arfds_cli(w, "run '" + scen.string() + "' --out ../out/b --no-plot", limit);
  REQUIRE(a.rc == 0);
  REQUIRE(b.rc == 0);
  auto no_out_line = [](const std::string& s) {  // "output: DIR" names each run's own folder
    std::string o;
    for (const auto& l : lines(s))
      if (l.rfind("output: ", 0) != 0) o += l + "\n";
    return o;
  };
  CHECK(no_out_line(a.out) == no_out_line(b.out));
  const fs::path da = w.dir / "out" / "a", db = w.dir / "out" / "b";
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(da)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), da);
    INFO(rel.string());
    REQUIRE(fs::exists(db / rel));
    std::string x = slurp(e.path()), y = slurp(db / rel);
    if (rel.filename() == "manifest.json") {  // the run date is the one field allowed to differ
      auto drop_date = [](std::string s) {
        std::string o;
        for (const auto& l : lines(s))
          if (l.find("\"date_utc\"") == std::string::npos) o += l + "\n";
        return o;
      };
      x = drop_date(x);
      y = drop_date(y);
    }
    CHECK(x.size() == y.size());
    CHECK(x == y);
    ++compared;
  }
  CHECK(compared >= 4);  // results.json, record.csv, events.jsonl, manifest.json
  CHECK(fs::exists(da / "nominal" / "record.csv"));
}
