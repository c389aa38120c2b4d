// The arfds command line: exit codes, help on every command, output files,
// single-step from standard input, diagram rendering, blocks and params.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>

#include "engine/kernel/registry.hpp"
#include "engine/host/scenario_dot.hpp"
#include "json_read.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;

namespace {
struct Cli {
  int rc;
  std::string out, err;
};
Cli cli(const Workspace& w, const std::string& args, const std::string& stdin_text = "") {
  const auto in = w.dir / "stdin.txt", out = w.dir / "stdout.txt", err = w.dir / "stderr.txt";
  std::ofstream(in) << stdin_text;
  const std::string cmd = "cd '" + (w.dir / "scen").string() + "' && '" ARFDS_BINARY "' " + args + " < '" +
                          in.string() + "' > '" + out.string() + "' 2> '" + err.string() + "'";
  const int st = std::system(cmd.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(out), slurp(err)};
}
}  // namespace

TEST_CASE("exit codes and help", "[cli]") {
  Workspace w;
  CHECK(cli(w, "").rc == 2);
  CHECK(cli(w, "frobnicate").rc == 2);
  const auto h = cli(w, "--help");
  CHECK(h.rc == 0);
  CHECK_THAT(h.out, Contains("run SCENARIO.lua") && Contains("check FILE"));
  for (const char* c : {"run", "check", "diagram", "blocks", "params"}) {
    const auto r = cli(w, std::string(c) + " --help");
    INFO(c);
    CHECK(r.rc == 0);
    CHECK_THAT(r.out, Contains(std::string("usage: arfds ") + c));
  }
  CHECK(cli(w, "run").rc == 2);
  CHECK(cli(w, "run a.lua b.lua").rc == 2);
  CHECK(cli(w, "run --bogus cli_ok.lua").rc == 2);
  CHECK(cli(w, "diagram cli_model.yaml --format png").rc == 2);
  const auto missing = cli(w, "run nothere.lua");
  CHECK(missing.rc == 3);
  CHECK_THAT(missing.err, Contains("cannot open the scenario file: no such file"));
}

TEST_CASE("arfds run writes the output folder; a failing script leaves none", "[cli]") {
  Workspace w;
  const auto r = cli(w, "run cli_ok.lua --out " + w.out().string());
  REQUIRE(r.rc == 0);
  CHECK_THAT(r.out, Contains("run1: cmd_high"));
  for (const char* f : {"results.json", "run1/record.csv", "run1/events.jsonl", "run1/manifest.json"})
    CHECK(std::filesystem::exists(w.out() / f));
  // cmd steps 0 -> 5 between the checks at 1.0 and 1.1 s: the crossing of 4 at 1.08 s.
  CHECK(test_json::parse(slurp(w.out() / "results.json"))["t"].num == Approx(1.08).epsilon(1e-12));
  // stdout is a file here, so no progress line (no carriage returns).
  CHECK(r.out.find('\r') == std::string::npos);
  // Running again replaces an earlier arfds output ...
  CHECK(cli(w, "run cli_ok.lua --quiet --out " + w.out().string()).rc == 0);
  // ... but never a folder that is not one.
  std::filesystem::create_directories(w.dir / "precious");
  std::ofstream(w.dir / "precious/data.txt") << "x";
  CHECK(cli(w, "run cli_ok.lua --out " + (w.dir / "precious").string()).rc == 3);
  CHECK(slurp(w.dir / "precious/data.txt") == "x");

  const auto f = cli(w, "run cli_fail.lua --out " + (w.dir / "failed").string());
  CHECK(f.rc == 1);
  CHECK_THAT(f.err, Contains("cli_fail.lua:5: deliberate failure") && Contains("stack traceback"));
  CHECK_FALSE(std::filesystem::exists(w.dir / "failed"));
}

TEST_CASE("--single-step waits for Enter before each step and q stops", "[cli]") {
  Workspace w;
  const auto r = cli(w, "run cli_ok.lua --single-step --out " + w.out().string(), "\n\n\nq\n");
  REQUIRE(r.rc == 0);
  const auto res = test_json::parse(slurp(w.out() / "results.json"));
  CHECK(res["stop_reason"].str == "user");
  CHECK(res["steps"].num == 3);  // three Enters, then q
  CHECK_THAT(r.out, Contains("t = 0 s") && Contains("cmd = 0"));
  // FS3 (function switch 3) is set in the run's parameters.
  const auto m = test_json::parse(slurp(w.out() / "run1/manifest.json"));
  for (const auto& p : m["parameters"].arr)
    if (p["name"].str == "FS3") CHECK(p["value"].num == 1);
  CHECK(m["options"]["single_step"].b);
}

// q ends the whole scenario: nothing the script does after the quit run happens (no
// second run, no print, a pcall around go() does not keep it going); the output so far is
// kept and the exit is 0.
TEST_CASE("q at the --single-step prompt ends the whole scenario", "[cli]") {
  Workspace w;
  w.write("two_runs.lua",
          "local m = arfds.load('cli_model.yaml')\n"
          "local r = m:run{name = 'first'}\n"
          "local ok = pcall(r.go, r, 3)\n"
          "print('after the first run', ok)\n"
          "local r2 = m:run{name = 'second'}\n"
          "r2:go(3)\n"
          "print('after the second run')\n"
          "return {done = true}\n");
  const auto r = cli(w, "run two_runs.lua --single-step --no-plot --out " + w.out().string(), "\n\nq\n");
  INFO(r.out + r.err);
  CHECK(r.rc == 0);
  CHECK(r.out.find("after the") == std::string::npos);
  CHECK(r.out.find("[second]") == std::string::npos);
  CHECK_THAT(r.err, Contains("q at the single-step prompt ended the scenario"));
  const auto res = test_json::parse(slurp(w.out() / "results.json"));
  CHECK(res["stop_reason"].str == "user");
  CHECK(res["run"].str == "first");
  CHECK(res["steps"].num == 2);  // two Enters, then q
  CHECK(std::filesystem::exists(w.out() / "first/manifest.json"));
  CHECK_FALSE(std::filesystem::exists(w.out() / "second"));
}

// A Monte Carlo study script checks: `montecarlo` is there in check mode too, and the
// study table it returns is read as `arfds montecarlo` reads it.
TEST_CASE("arfds check takes a Monte Carlo study script", "[cli][check]") {
  Workspace w;
  const auto ok = cli(w, "check " + std::string(ARFDS_SOURCE_DIR) + "/scenarios/dispersions/entry_dispersions.lua");
  INFO(ok.out + ok.err);
  CHECK(ok.rc == 0);
  CHECK_THAT(ok.out, Contains("entry_dispersions.lua: ok"));
  w.write("bad_study.lua",
          "local m = arfds.load('cli_model.yaml')\n"
          "return {dispersions = {K_GAIN = montecarlo.normal(1, 0.1)}, success = {},\n"
          "        case = function(c) return m:run{params = c.params}:go(1) end}\n");
  const auto bad = cli(w, "check bad_study.lua");
  CHECK(bad.rc == 3);
  CHECK_THAT(bad.err, Contains("bad_study.lua: error: study.success must list the stop reasons"));
}

TEST_CASE("--realtime paces the run at the step rate", "[cli]") {
  Workspace w;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = cli(w, "run cli_ok.lua --realtime --out " + w.out().string());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(r.rc == 0);
  // 11 steps of 0.1 s to the crossing: at least 1.1 s of wall time.
  CHECK(wall >= 1.1);
  CHECK_THAT(r.out, Contains("real-time overruns"));
}

TEST_CASE("arfds check lists every problem", "[cli][check]") {
  Workspace w;
  CHECK(cli(w, "check cli_model.yaml").rc == 0);
  CHECK(cli(w, "check cli_ok.lua").rc == 0);
  w.write("bad.yaml", "diagram: bad\nblocs: []\n");
  const auto b = cli(w, "check bad.yaml");
  CHECK(b.rc == 3);
  CHECK_THAT(b.err, Contains("bad.yaml:2:1") && Contains("unknown key 'blocs'"));
  w.write("two.lua", "local r = arfds.load('cli_model.yaml'):run{params = {NOPE = 1, ALSO = 2}}\nr:record{signals = {'zz'}}\nreturn r:go(1)\n");
  const auto t = cli(w, "check two.lua");
  CHECK(t.rc == 3);
  CHECK_THAT(t.err, Contains("NOPE") && Contains("ALSO") && Contains("two.lua:2:") && Contains("'zz'"));
}

TEST_CASE("arfds blocks and params list what the registry and diagrams declare", "[cli]") {
  Workspace w;
  const auto b = cli(w, "blocks");
  REQUIRE(b.rc == 0);
  // Every type linked into the binary (the test-only scn_* types are not).
  for (const auto& [type, info] : BlockRegistry::instance().all()) {
    if (type.rfind("scn_", 0) == 0) continue;
    CHECK_THAT(b.out, Contains(type + "\n  " + info.summary));
  }
  CHECK(cli(w, "blocks no_such_type").rc == 3);
  const auto p = cli(w, "params cli_model.yaml");
  REQUIRE(p.rc == 0);
  CHECK_THAT(p.out, Contains("K_GAIN") && Contains("[-]") && Contains("a gain nobody uses") && Contains("[1/s]"));
  const auto ps = cli(w, "params cli_ok.lua");
  REQUIRE(ps.rc == 0);
  CHECK_THAT(ps.out, Contains("run run1 changes 1 parameters") && Contains("K_GAIN"));
}

TEST_CASE("arfds diagram draws DOT and SVG", "[cli][dot]") {
  Workspace w;
  // In-process (the toy blocks are linked into this test): nodes, edges, clusters.
  w.write("top.yaml", "diagram: top\ninputs: [cmd]\nsubsystems:\n  - {name: sub, file: fall.yaml}\n");
  const auto d = Diagram::load(w.dir / "scen/fall.yaml");
  const std::string dot = diagram_to_dot(*d);
  CHECK_THAT(dot, Contains("digraph \"fall\"") && Contains("scn_integrator") && Contains("accel.y"));
  // accel -> velocity: the integrator does not feed u straight through.
  CHECK_THAT(dot, Contains("style=dashed"));
  // Block-to-block edges, plus one from an input port per use and one to each output port.
  std::size_t arrows = 0, ids = 0;
  for (auto p = dot.find(" -> "); p != std::string::npos; p = dot.find(" -> ", p + 1)) ++arrows;
  for (auto p = dot.find("[id=\"edge:"); p != std::string::npos; p = dot.find("[id=\"edge:", p + 1)) ++ids;
  CHECK(arrows >= d->edges().size());
  CHECK(ids == arrows);
  const auto r = cli(w, "diagram cli_model.yaml --format dot");
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Contains("digraph \"cli_model\""));
  const auto s = cli(w, "diagram cli_model.yaml --format svg");
  CHECK(s.rc == 0);
  CHECK_THAT(s.out, Contains("<svg"));
  CHECK(cli(w, "diagram nothere.yaml").rc == 3);
}

TEST_CASE("the heap on huge pages changes no output: the nominal bit for bit with ARFDS_HEAP_PAGES=0", "[cli]") {
  // apps/heap_pages.cpp changes where and how malloc takes memory; a result that depended on
  // an address (an order by pointer) would show here.
  Workspace w;
  const std::string scen = std::string(ARFDS_SOURCE_DIR) + "/scenarios/nominal_entry.lua";
  REQUIRE(cli(w, "run " + scen + " --no-plot --quiet --out " + (w.dir / "huge").string()).rc == 0);
  ::setenv("ARFDS_HEAP_PAGES", "0", 1);
  const int rc = cli(w, "run " + scen + " --no-plot --quiet --out " + (w.dir / "small").string()).rc;
  ::unsetenv("ARFDS_HEAP_PAGES");
  REQUIRE(rc == 0);
  for (const char* f : {"record.csv", "steps.f64", "events.jsonl"}) {
    INFO(f);
    const std::string a = slurp(w.dir / "huge/nominal" / f), b = slurp(w.dir / "small/nominal" / f);
    CHECK(a.size() > 1000);
    CHECK(a == b);
  }
}
