// `arfds montecarlo` on the edges of its input (docs/hardening.md): the peak metrics see the
// state at the stop, a case time limit far past any run is no limit, journal lines with run
// indices outside the study are not rows, and metric names that would break the folder's
// columns are refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "montecarlo_test_util.hpp"
#include "scenario_test_util.hpp"

namespace fs = std::filesystem;
using namespace arfds::scenario_test;
using namespace arfds::montecarlo_test;
using Catch::Contains;

namespace {
// y' = V, y(0) = 0, flown 1 s at 25 steps/s: y = V t, its final value V, its peak max(V, 0)
// (the start, y = 0, for V < 0) and its peak |y| |V|.
void write_ramp_study(const fs::path& dir, const std::string& metrics = "final = {'y'}, peak = {'y'}, peak_abs = {'y'}") {
  write(dir / "m.yaml",
        "diagram: m\nparameters:\n  V: {value: 1, unit: \"-\", doc: rate}\nblocks:\n"
        "  - {name: c, type: constant, params: {value: V}}\n"
        "  - {name: i, type: integrator, inputs: {u: c}, params: {k: 1, initial: 0}}\noutputs:\n  y: i.y\n");
  write(dir / "s.lua",
        "local model = arfds.load('m.yaml')\n"
        "return {dispersions = {V = montecarlo.uniform(-2, 2)}, metrics = {" + metrics + "},\n"
        "  success = {'t_max'},\n"
        "  case = function(c) local run = model:run{name = c.name, params = c.params}; run:report(c.report);"
        " return run:go(1) end}\n");
}

std::vector<std::vector<std::string>> rows_of(const fs::path& csv) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& l : lines(slurp(csv))) {
    std::vector<std::string> f(1);
    for (char ch : l) {
      if (ch == ',')
        f.emplace_back();
      else
        f.back().push_back(ch);
    }
    rows.push_back(f);
  }
  return rows;
}
}  // namespace

TEST_CASE("montecarlo: peaks include the state at the stop; a time limit of 1e300 s is no limit", "[montecarlo]") {
  Dir d;
  write_ramp_study(d.p);
  std::string o;
  // --case-time-limit 1e300 overflowed the deadline's nanosecond count: every case failed
  // at once with "time limit of 1e+300 s reached".
  REQUIRE(sh(mc_cmd(d.p / "s.lua", "--runs 12 --seed 3 --no-plot --case-time-limit 1e300 --out " + (d.p / "o").string()),
             &o) == 0);
  INFO(o);
  const auto rows = rows_of(d.p / "o" / "runs.csv");
  REQUIRE(rows.size() == 13);
  REQUIRE(rows[0] == std::vector<std::string>{"run", "status", "reason", "V", "t_s", "steps", "y", "peak:y", "peak_abs:y"});
  int negative = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    INFO("row " << i);
    CHECK(rows[i][1] == "ok");
    const double v = std::stod(rows[i][3]), y = std::stod(rows[i][6]);
    const double peak = std::stod(rows[i][7]), peak_abs = std::stod(rows[i][8]);
    CHECK(y == Approx(v).epsilon(1e-14));
    // The peaks were those of the step before the stop (0.96 V): below the final value.
    CHECK(peak == (v > 0 ? y : 0.0));
    CHECK(peak_abs == std::fabs(y));
    negative += v < 0;
  }
  CHECK(negative > 0);
  CHECK(negative < 12);
}

TEST_CASE("montecarlo: journal lines with run indices outside the study are not rows", "[montecarlo]") {
  Dir d;
  write_ramp_study(d.p);
  const std::string out = (d.p / "o").string();
  const std::string args = "--runs 5 --seed 1 --no-plot --out " + out;
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args)) == 0);
  const std::string before = slurp(d.p / "o" / "runs.csv");
  // Runs 3 and 4 renumbered 999 and -1: they became rows 999 and 18446744073709551615, and
  // the study said "7 rows".
  fs::path journal;
  for (const auto& e : fs::directory_iterator(d.p / "o" / "journal")) journal = e.path();
  std::string j = slurp(journal);
  const auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = j.find("R\t" + from + "\t");
    REQUIRE(at != std::string::npos);
    j.replace(at, from.size() + 3, "R\t" + to + "\t");
  };
  swap("3", "999");
  swap("4", "-1");
  write(journal, j);
  std::string o;
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args), &o) == 0);
  INFO(o);
  CHECK_THAT(o, Contains("5 rows (complete)") && Contains("ran 2 now, 3 from the journal"));
  CHECK(slurp(d.p / "o" / "runs.csv") == before);  // runs 3 and 4 flown again, as before
}

TEST_CASE("montecarlo: a metric name that would break the folder's columns is refused", "[montecarlo]") {
  Dir d;
  std::string o;
  // A tab in a time_outside label broke study.columns, and merge then dropped every row.
  write_ramp_study(d.p, "final = {'y'}, time_outside = {['a\\tb'] = {signal = 'y', min = 0, max = 1.5}}");
  CHECK(sh(mc_cmd(d.p / "s.lua", "--runs 2 --seed 1 --out " + (d.p / "t").string()), &o) == 3);
  CHECK_THAT(o, Contains("must be non-empty, without tabs, line breaks, commas or quotes"));
  CHECK_FALSE(fs::exists(d.p / "t" / "runs.csv"));
  write_ramp_study(d.p, "final = {'y', 'y'}");
  CHECK(sh(mc_cmd(d.p / "s.lua", "--runs 2 --seed 1 --out " + (d.p / "u").string()), &o) == 3);
  CHECK_THAT(o, Contains("'y' is listed twice in final"));
}

TEST_CASE("arfds run --time-limit 1e300 is as good as no limit", "[montecarlo][limits]") {
  // The same overflow in the script's deadline: "time limit of 1e+300 s reached" at once.
  Dir d;
  write_ramp_study(d.p);
  write(d.p / "r.lua", "local r = arfds.load('m.yaml'):run{name = 'r'}\nr:record{signals = {'y'}}\nr:go(1)\n");
  std::string o;
  CHECK(sh(std::string(ARFDS_BINARY) + " run " + (d.p / "r.lua").string() + " --no-plot --time-limit 1e300 --out " +
               (d.p / "out").string(),
           &o) == 0);
  INFO(o);
  CHECK(lines(slurp(d.p / "out" / "r" / "record.csv")).size() == 27);  // the header and t = 0 .. 1 s at 25 steps/s
}
