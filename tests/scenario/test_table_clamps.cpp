// The end-of-run summary of table lookups clamped at their breakpoints
// (Block::summarize, docs/hardening.md): manifest "table_clamps", one
// `table_clamped` event per table, and a line from `arfds run`.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "json_read.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {
// x(t) = 0.25 + t on breakpoints [0, 2]: above the table from t > 1.75 s, so
// at 10 steps/s the first clamped major pass is t = 1.8 s, and up to t = 3 s
// there are 13 of them (1.8, 1.9, ..., 3.0); the largest excess is
// x(3) - 2 = 1.25. The second axis (a free input m) stays inside when m = 5.
const char* kModel = R"YAML(diagram: clamp
parameters:
  IDELT: {value: 10, unit: 1/s, doc: steps per second}
run_options: {steps_per_second: IDELT}
inputs: [m]
blocks:
  - {name: one, type: constant, params: {value: 1}}
  - {name: x, type: integrator, inputs: {u: one}, params: {k: 1, initial: 0.25}}
  - {name: tab, type: lookup, inputs: [x, m], params: {breakpoints: [[0, 2], [0, 10]], values: [0, 1, 2, 3]}}
  - {name: inside, type: lookup, inputs: [m], params: {breakpoints: [[0, 10]], values: [0, 1]}}
outputs:
  y: tab.y
  n: tab.out_of_range
)YAML";
}  // namespace

TEST_CASE("clamped table lookups are summarized at the end of a run", "[scenario][clamps]") {
  Workspace w;
  w.write("clamp.yaml", kModel);
  const auto r = w.run("c.lua", R"(
    local run = arfds.load("clamp.yaml"):run{name = "c"}
    run:set("m", 5)
    run:report{signals = {"n"}}
    return run:go(3)
  )");
  REQUIRE(r.exit_code == 0);
  REQUIRE(r.runs.size() == 1);
  const auto& f = r.runs[0].result.table_clamps;
  REQUIRE(f.size() == 1);  // `inside` was never clamped: no finding
  CHECK(f[0].block == "tab");
  CHECK(f[0].count == 13);
  CHECK(f[0].first_t_s == Approx(1.8));
  REQUIRE(f[0].axes.size() == 2);
  CHECK(f[0].axes[0].below == 0.0);
  CHECK(f[0].axes[0].above == Approx(1.25));
  CHECK(f[0].axes[0].max == 2.0);
  CHECK(f[0].axes[1].below == 0.0);
  CHECK(f[0].axes[1].above == 0.0);
  // The block's own counter (the out_of_range output) agrees.
  const std::string manifest = slurp(w.out() / "c" / "manifest.json");
  CHECK_THAT(manifest, Contains("\"n\": 13"));
  CHECK_THAT(manifest, Contains("\"table_clamps\": [") && Contains("\"block\": \"tab\"") && Contains("\"count\": 13"));
  CHECK_THAT(manifest, Contains("\"above\": 1.25"));
  const auto events = lines(slurp(w.out() / "c" / "events.jsonl"));
  int clamped = 0;
  for (const auto& e : events)
    if (e.find("\"kind\":\"table_clamped\"") != std::string::npos) {
      ++clamped;
      CHECK_THAT(e, Contains("\"count\":13") && Contains("block 'tab'") && Contains("x0 above 2 by up to 1.25"));
    }
  CHECK(clamped == 1);
}

TEST_CASE("a run without clamped lookups reports none; arfds run prints one line per table", "[scenario][clamps]") {
  Workspace w;
  w.write("clamp.yaml", kModel);
  // Up to t = 1.7 s x stays inside [0, 2] (x(1.7) = 1.95).
  auto r = w.run("in.lua", "local run = arfds.load('clamp.yaml'):run{name = 'c'}\nrun:set('m', 5)\nreturn run:go(1.7)\n");
  REQUIRE(r.exit_code == 0);
  CHECK(r.runs[0].result.table_clamps.empty());
  CHECK_THAT(slurp(w.out() / "c" / "manifest.json"), !Contains("table_clamps"));
  CHECK_THAT(slurp(w.out() / "c" / "events.jsonl"), !Contains("table_clamped"));

  // m = -4 clamps both tables from t = 0 on, below their first breakpoint by 4.
  w.write("both.lua", "local run = arfds.load('clamp.yaml'):run{name = 'c'}\nrun:set('m', -4)\nreturn run:go(1)\n");
  const std::string cmd = "cd '" + (w.dir / "scen").string() + "' && '" ARFDS_BINARY "' run both.lua --out ../out/b --no-plot > '" +
                          (w.dir / "o.txt").string() + "' 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const auto out = lines(slurp(w.dir / "o.txt"));
  int n = 0;
  for (const auto& l : out)
    if (l.find("table clamped") != std::string::npos) {
      ++n;
      CHECK_THAT(l, Contains("11 lookups clamped, first at t = 0 s") && Contains("below 0 by up to 4"));
    }
  CHECK(n == 2);
}
