// Hostile scenarios (issue 8, docs/hardening.md): numerical faults, runaway
// scripts and memory bombs, run through the `arfds` binary under a wall-clock
// limit (coreutils `timeout`) so a hang fails the test instead of blocking CI;
// and determinism: the nominal entry twice, byte for byte.
//
// Cases tagged [.pending] state the behaviour the engine should have once the
// change described in docs/hardening.md is made; they fail today and are
// hidden from the default run (run them with `test_scenario "[pending]"`).
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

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

TEST_CASE("a NaN ends the run with the signal, block and time, and leaves no half-written output",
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
  CHECK_FALSE(fs::exists(w.out() / "fall" / "record.csv"));  // all or nothing: no output at all
  CHECK_FALSE(any_partial(w.out().parent_path()));
}

TEST_CASE("a run stopped by a NaN keeps its files up to the last finite state", "[hostile][nan][.pending]") {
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

TEST_CASE("a scenario that loops forever is stopped with a clear error", "[hostile][lua][.pending]") {
  Workspace w;
  w.write("loop.lua", "while true do end\n");
  const auto c = arfds_cli(w, "run loop.lua --out ../out/loop", 20);
  INFO(c.err);
  CHECK(c.rc == 1);  // not 124: the timeout killed it
  CHECK_THAT(c.err, Contains("instruction"));
  CHECK_FALSE(fs::exists(w.dir / "out" / "loop"));
}

TEST_CASE("a run with no end and a runaway pattern match are stopped", "[hostile][lua][.pending]") {
  // Neither is Lua code the instruction hook sees: run:go(inf) loops in the
  // engine, string.find backtracks in C (O(n^4) here). Only a wall-clock limit
  // (docs/hardening.md) ends them; the limit is given on the command line.
  Workspace w;
  w.write("model.yaml", "diagram: m\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\n");
  w.write("forever.lua", "local r = arfds.load('model.yaml'):run{}\nreturn r:go(1/0)\n");
  auto c = arfds_cli(w, "run forever.lua --time-limit 2 --out ../out/forever", 20);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("time limit"));
  w.write("pattern.lua", "return string.find(string.rep('a', 30000), '.-.-.-.-b')\n");
  c = arfds_cli(w, "run pattern.lua --time-limit 2 --out ../out/pattern", 20);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("time limit"));
}

TEST_CASE("a scenario's memory is capped below the machine's", "[hostile][lua][.pending]") {
  Workspace w;
  // 1 GiB in four strings: what the machine can give, far above any scenario's need.
  w.write("bomb.lua", "local t = {}\nfor i = 1, 4 do t[i] = string.rep('x', 1 << 28) .. i end\nreturn #t\n");
  const auto c = arfds_cli(w, "run bomb.lua --out ../out/bomb", 60, 8000000);
  INFO(c.err);
  CHECK(c.rc == 1);
  CHECK_THAT(c.err, Contains("not enough memory"));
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
