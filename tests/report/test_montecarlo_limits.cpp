// Study pass/fail criteria on metrics (issue 27.4): success = {stop = {...}, limits =
// {metric = {min =, max =}}}. The same study run without and with a limit: exactly the
// runs whose metric is outside the limit fail, with the limit as their reason, and the
// summary counts them; a limit on a name that is not a metric is refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>

#include "tests/scenario/montecarlo_test_util.hpp"
#include "tests/scenario/scenario_test_util.hpp"

namespace fs = std::filesystem;
using namespace arfds;
using namespace arfds::scenario_test;
using namespace arfds::montecarlo_test;

namespace {

std::string limit_study(const std::string& success) {
  return "local mc = montecarlo\n"
         "local model = arfds.load('" + std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml')\n"
         "return {\n"
         "  dispersions = {GAMDGIC = mc.uniform(-1.0, -0.7), VIC = mc.normal(26046, 50)},\n"
         "  metrics = {final = {'h_ft'}, peak = {'qbar_psf'}},\n"
         "  success = " + success + ",\n"
         "  case = function(c)\n"
         "    local run = model:run{name = c.name, params = c.params}\n"
         "    run:report(c.report)\n"
         "    return run:go(20)\n"
         "  end,\n"
         "}\n";
}

}  // namespace

TEST_CASE("montecarlo: a limit on a metric fails exactly the runs outside it, by reason", "[montecarlo]") {
  Dir d;
  write(d.p / "free.lua", limit_study("{'t_max'}"));
  REQUIRE(sh(mc_cmd(d.p / "free.lua", "--runs 12 --seed 3 --quiet --out " + (d.p / "free").string())) == 0);
  const auto rows = lines(slurp(d.p / "free/runs.csv"));
  REQUIRE(rows.size() == 13);
  const auto head = split(rows[0], ',');
  const auto hcol = static_cast<std::size_t>(std::find(head.begin(), head.end(), "h_ft") - head.begin());
  REQUIRE(hcol < head.size());
  std::vector<double> h;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto c = split(rows[i], ',');
    CHECK(c[1] == "ok");
    h.push_back(std::strtod(c[hcol].c_str(), nullptr));
  }
  // The limit: the median altitude at 20 s, so that some runs are below it.
  std::vector<double> sorted = h;
  std::sort(sorted.begin(), sorted.end());
  char lim[64];
  std::snprintf(lim, sizeof lim, "%.17g", sorted[6]);
  write(d.p / "lim.lua", limit_study(std::string("{stop = {'t_max'}, limits = {h_ft = {min = ") + lim + "}}}"));
  REQUIRE(sh(mc_cmd(d.p / "lim.lua", "--runs 12 --seed 3 --quiet --out " + (d.p / "lim").string())) == 0);
  const auto lrows = lines(slurp(d.p / "lim/runs.csv"));
  REQUIRE(lrows.size() == 13);
  int failed = 0;
  for (std::size_t i = 1; i < lrows.size(); ++i) {
    const auto c = split(lrows[i], ',');
    const bool below = h[i - 1] < sorted[6];
    CHECK(c[1] == (below ? "fail" : "ok"));
    if (below) {
      CHECK(c[2] == std::string("limit: h_ft < ") + lim);
      ++failed;
    }
  }
  CHECK(failed == 6);
  const std::string summary = slurp(d.p / "lim/summary.json");
  CHECK(summary.find("\"failures\": 6") != std::string::npos);
  CHECK(summary.find(std::string("\"limit: h_ft < ") + lim + "\": 6") != std::string::npos);
  CHECK(slurp(d.p / "lim/study.json").find("\"limits\": {\"h_ft\": {\"min\": ") != std::string::npos);

  // A limit on a name that is not one of the study's metrics.
  std::string o;
  write(d.p / "bad.lua", limit_study("{stop = {'t_max'}, limits = {range_nmi = {max = 30}}}"));
  CHECK(sh(mc_cmd(d.p / "bad.lua", "--runs 2 --seed 1 --out " + (d.p / "bad").string()), &o) == 3);
  CHECK(o.find("study.success.limits.range_nmi: not a metric of the study") != std::string::npos);
}
