// The study report `arfds montecarlo` writes (docs/montecarlo.md), end to end
// on short orbiter cases with failures: the page's histogram counts equal
// counts computed here from runs.csv, its columns (the scatter data) equal
// runs.csv's, failed runs are marked, the kept time histories (also of a run
// that failed) have their own reports linked; the page is the same whichever
// way the study was spread (threads, shards merged); --no-plot / --no-images.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

#include "engine/kernel/diagram.hpp"
#include "json_read.hpp"
#include "failing_study.hpp"
#include "montecarlo_test_util.hpp"
#include "scenario_test_util.hpp"

namespace fs = std::filesystem;
using namespace arfds;
using namespace arfds::scenario_test;
using namespace arfds::montecarlo_test;
namespace tj = arfds::test_json;

namespace {


// RFC 4180 records of a CSV text (quoted fields may hold commas and newlines).
std::vector<std::vector<std::string>> csv(const std::string& t) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row(1);
  bool q = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (q && c == '"' && i + 1 < t.size() && t[i + 1] == '"') {
      row.back() += '"';
      ++i;
    } else if (c == '"') {
      q = !q;
    } else if (c == ',' && !q) {
      row.emplace_back();
    } else if (c == '\n' && !q) {
      rows.push_back(row);
      row.assign(1, "");
    } else {
      row.back() += c;
    }
  }
  return rows;
}

tj::Value page_data(const fs::path& html) {
  const std::string s = slurp(html);
  const std::string open = "<script type=\"application/json\" id=\"arfds-data\">";
  const auto a = s.find(open);
  REQUIRE(a != std::string::npos);
  const auto b = s.find("</script>", a);
  return tj::parse(s.substr(a + open.size(), b - a - open.size()));
}

}  // namespace

TEST_CASE("montecarlo report: histograms and scatter data equal runs.csv; failures marked; histories linked",
          "[montecarlo][study_report]") {
  Dir d;
  write(d.p / "s.lua", failing_study_script());
  const fs::path out = d.p / "mc";
  // Every run keeps its time history (3 signals, 60 s: small).
  std::string keep = "0";
  for (int k = 1; k < 24; ++k) keep += "," + std::to_string(k);
  std::string o;
  REQUIRE(sh(mc_cmd(d.p / "s.lua", "--runs 24 --seed 1 --jobs 2 --quiet --keep-history " + keep + " --out " + out.string()), &o) == 0);
  INFO(o);
  REQUIRE(fs::exists(out / "report.html"));
  const auto rows = csv(slurp(out / "runs.csv"));
  REQUIRE(rows.size() == 25);
  const auto& head = rows[0];
  const tj::Value D = page_data(out / "report.html");
  const std::size_t ni = D["inputs"].arr.size(), nm = D["metrics"].arr.size();
  REQUIRE(head.size() == 3 + ni + nm);

  // Failed runs: of both kinds, marked in the page as in runs.csv.
  std::size_t failed = 0, diverged = 0;
  std::map<std::string, double> reasons;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    CHECK(D["run"][i - 1].num == std::stod(rows[i][0]));
    CHECK(D["ok"][i - 1].num == (rows[i][1] == "ok" ? 1 : 0));
    if (rows[i][1] == "fail") {
      ++failed;
      ++reasons[rows[i][2]];
      diverged += rows[i][2].find("nan") != std::string::npos;
    }
  }
  REQUIRE(failed > 0);
  REQUIRE(diverged > 0);
  REQUIRE(failed < 20);
  CHECK(D["failed"].arr.size() == failed);
  REQUIRE(D["failure_reasons"].arr.size() == reasons.size());
  for (const auto& fr : D["failure_reasons"].arr) CHECK(reasons[fr[0].str] == fr[1].num);

  // The scatter data: every column of the page is runs.csv's column, value for value.
  for (std::size_t c = 0; c < ni + nm; ++c) {
    const std::string& name = head[3 + c];
    CHECK((c < ni ? D["inputs"][c].str : D["metrics"][c - ni].str) == name);
    const auto& col = D["cols"][name];
    REQUIRE(col.arr.size() == 24);
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const std::string& t = rows[i][3 + c];
      if (t == "nan") CHECK(col[i - 1].kind == tj::Value::Null);
      else CHECK(col[i - 1].num == std::strtod(t.c_str(), nullptr));
    }
  }
  // Every scatter plot is an input against a metric of the study.
  REQUIRE(!D["scatter"]["plots"].arr.empty());
  for (const auto& p : D["scatter"]["plots"].arr) {
    CHECK(std::find(head.begin() + 3, head.begin() + 3 + static_cast<long>(ni), p["x"].str) != head.begin() + 3 + static_cast<long>(ni));
    CHECK(std::find(head.begin() + 3 + static_cast<long>(ni), head.end(), p["y"].str) != head.end());
  }

  // Histogram counts, computed here from runs.csv: 20 equal bins over [min, max]
  // of each metric over the successful runs (the last bin closed).
  for (std::size_t m = 0; m < nm; ++m) {
    const std::string& name = head[3 + ni + m];
    std::vector<double> v;
    for (std::size_t i = 1; i < rows.size(); ++i)
      if (rows[i][1] == "ok" && rows[i][3 + ni + m] != "nan") v.push_back(std::strtod(rows[i][3 + ni + m].c_str(), nullptr));
    REQUIRE(!v.empty());
    const double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
    const std::size_t nb = hi > lo ? 20 : 1;
    std::vector<double> want(nb, 0);
    for (double x : v) want[nb == 1 ? 0 : std::min<std::size_t>(nb - 1, static_cast<std::size_t>((x - lo) / (hi - lo) * 20))]++;
    const auto& h = D["histograms"][name];
    INFO(name);
    REQUIRE(h["count"].arr.size() == nb);
    for (std::size_t b = 0; b < nb; ++b) CHECK(h["count"][b].num == want[b]);
  }

  // Units: each column's is the unit the orbiter's diagram gives its parameter or
  // signal (a peak, a final value: the signal's; t_s and time_outside: s).
  {
    const auto g = Diagram::load(fs::path(ARFDS_SOURCE_DIR) / "models/orbiter/orbiter.yaml");
    auto sig_unit = [&](const std::string& n) {
      const auto id = g->find_signal(n);
      REQUIRE(id);
      return g->signals()[*id].unit;
    };
    for (std::size_t c = 0; c < ni; ++c) {
      const std::string& n = head[3 + c];
      const auto pid = g->find_param(n);
      const std::string want = pid ? g->params().info(*pid).unit : sig_unit(n);
      INFO(n);
      CHECK(D["units"][n].str == want);
    }
    CHECK(D["units"]["t_s"].str == "s");
    CHECK(D["units"]["steps"].str == "");
    CHECK(D["units"]["h_ft"].str == sig_unit("h_ft"));
    CHECK(D["units"]["peak:qbar_psf"].str == sig_unit("qbar_psf"));
    CHECK(D["units"]["peak_abs:body.beta_deg"].str == sig_unit("body.beta_deg"));
    CHECK(D["units"]["time_outside:alpha_hi_s"].str == "s");
    CHECK(sig_unit("h_ft") == "ft");  // the diagram's own unit, not an empty one
    CHECK(D["units"]["WEIGHT"].str == "lb");
    // summary.json and histograms.csv carry them too.
    const std::string sm = slurp(out / "summary.json");
    CHECK(sm.find("\"peak:qbar_psf\": {\"over\": \"ok\", \"unit\": \"" + sig_unit("qbar_psf") + "\"") != std::string::npos);
    const auto hist = csv(slurp(out / "histograms.csv"));
    REQUIRE(hist.size() > 1);
    CHECK(hist[0] == std::vector<std::string>{"column", "bin", "lo", "hi", "count", "unit"});
    for (std::size_t i = 1; i < hist.size(); ++i) CHECK(hist[i][5] == D["units"][hist[i][0]].str);
  }
  // Constant metrics: every successful run stops at t_max = 60 s after the same
  // number of steps; stated as constants, not drawn.
  {
    std::size_t ok = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) ok += rows[i][1] == "ok";
    CHECK(D["constants"]["t_s"]["value"].num == 60.0);
    CHECK(D["constants"]["t_s"]["runs"].num == static_cast<double>(ok));
    CHECK(D["constants"]["t_s"]["text"].str == "= 60 s in all " + std::to_string(ok) + " successful runs");
    CHECK(D["constants"]["steps"]["text"].str.find(" in all ") != std::string::npos);
    CHECK(!D["constants"].has("h_ft"));  // varies: a histogram
  }

  // The kept histories: each with its own run report, linked -- every successful
  // run's, and a failed run's whenever its folder was left (a run that failed
  // mid-flight, when the runner writes the files of a run that raised an error).
  std::map<double, std::string> linked;
  for (const auto& h : D["history"].arr) {
    CHECK(fs::exists(out / h["href"].str));
    linked[h["run"].num] = h["href"].str;
  }
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double k = std::stod(rows[i][0]);
    char name[32];
    std::snprintf(name, sizeof name, "run%06d", static_cast<int>(k));
    INFO("run " << rows[i][0] << " " << rows[i][2]);
    if (rows[i][1] == "ok") CHECK(linked.count(k) == 1);
    else CHECK(linked.count(k) == (fs::exists(out / "history" / name / "record.csv") ? 1u : 0u));
  }

  // gnuplot images, one histogram and one scatter figure per metric.
  if (o.find("not found (Debian package gnuplot-nox)") == std::string::npos) {
    CHECK(fs::exists(out / "plots/hist_h_ft.png"));
    CHECK(fs::exists(out / "plots/hist_peak_qbar_psf.svg"));
    CHECK(fs::exists(out / "plots/scatter_V_fps.png"));
    // Axes with units; the constant t_s is a sentence, not a bar.
    const std::string hv = slurp(out / "plots/hist_V_fps.svg");
    CHECK(hv.find("V_fps [ft/s]") != std::string::npos);
    const std::string ht = slurp(out / "plots/hist_t_s.svg");
    CHECK(ht.find("t_s = 60 s in all ") != std::string::npos);
    CHECK(ht.find("<polygon fill = 'rgb( 31,  78, 156)'") == std::string::npos);
  }
}

TEST_CASE("montecarlo report: the same page for 1 or 2 threads and for merged shards; --no-plot, --no-images",
          "[montecarlo][study_report]") {
  Dir d;
  write(d.p / "s.lua", failing_study_script());
  const std::string args = "--runs 12 --seed 4 --quiet --out ";
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "j1").string() + " --jobs 1 --no-images")) == 0);
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "j2").string() + " --jobs 2 --no-images")) == 0);
  const std::string page = slurp(d.p / "j1/report.html");
  REQUIRE(!page.empty());
  CHECK(page == slurp(d.p / "j2/report.html"));
  CHECK(!fs::exists(d.p / "j1/plots"));  // --no-images: the page alone

  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "a").string() + " --shard 1/2 --no-plot")) == 0);
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "b").string() + " --shard 2/2 --no-plot")) == 0);
  CHECK(!fs::exists(d.p / "a/report.html"));  // --no-plot: no report
  CHECK(!fs::exists(d.p / "a/plots"));
  REQUIRE(sh(std::string(ARFDS_BINARY) + " montecarlo-merge " + (d.p / "a").string() + " " + (d.p / "b").string() +
             " --no-images --quiet --out " + (d.p / "m").string()) == 0);
  CHECK(slurp(d.p / "m/report.html") == page);
}
