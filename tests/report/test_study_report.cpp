// The dispersion study report on a study folder written here with known data
// (Anscombe's quartet): the page's correlation coefficients against the
// published values and an independent one-pass computation, the scatter
// picks against an independent ranking, the histogram counts and the columns
// against the test's own reading of runs.csv, failed runs left out of the
// statistics and listed with their reasons, gnuplot images, and a bad
// runs.csv line named by file:line with no report written.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/report/report_test_util.hpp"
#include "tests/scenario/json_read.hpp"
#include "report/src/study_report.hpp"

namespace fs = std::filesystem;
using namespace arfds;
namespace tj = arfds::test_json;

namespace {

using report_test::slurp;
fs::path fresh_dir(const std::string& name) { return report_test::fresh_dir("arfds_test_study_report", name); }

// Anscombe's quartet (F. J. Anscombe, "Graphs in Statistical Analysis", The
// American Statistician 27 (1973) 17-21): four (x, y) sets with the same
// correlation, 0.816 to three decimals.
const std::vector<double> kX = {10, 8, 13, 9, 11, 14, 6, 4, 12, 7, 5};
const std::vector<double> kX4 = {8, 8, 8, 8, 8, 8, 8, 19, 8, 8, 8};
const std::vector<std::vector<double>> kY = {
    {8.04, 6.95, 7.58, 8.81, 8.33, 9.96, 7.24, 4.26, 10.84, 4.82, 5.68},
    {9.14, 8.14, 8.74, 8.77, 9.26, 8.10, 6.13, 3.10, 9.13, 7.26, 4.74},
    {7.46, 6.77, 12.74, 7.11, 7.81, 8.84, 6.08, 5.39, 8.15, 6.42, 5.73},
    {6.58, 5.76, 7.71, 8.84, 8.47, 7.04, 5.25, 12.50, 5.56, 7.91, 6.89}};
const char* kFailReason = "error: x < y, \"quoted\"\nsecond line </script>";

// A study folder: inputs c (constant), x, x4; metrics y1..y4; runs 0..10 the
// quartet, run 11 a failure with wild values that must not count.
void write_anscombe(const fs::path& d) {
  std::ofstream(d / "study.columns") << "7\t12\nc\tx\tx4\ny1\ty2\ty3\ty4\n";
  std::ofstream(d / "study.json") << "{\"scenario\": \"/studies/anscombe.lua\", \"seed\": 7, \"runs\": 12}\n";
  std::ofstream csv(d / "runs.csv");
  csv << "run,status,reason,c,x,x4,y1,y2,y3,y4\n";
  for (std::size_t i = 0; i < kX.size(); ++i)
    csv << i << ",ok,interface,1," << kX[i] << "," << kX4[i] << "," << kY[0][i] << "," << kY[1][i] << ","
        << kY[2][i] << "," << kY[3][i] << "\n";
  csv << "11,fail,\"error: x < y, \"\"quoted\"\"\nsecond line </script>\",1,100,-50,1000000,nan,-3000,nan\n";
}

// One-pass Pearson r in long double: a different formula from the report's.
double pearson_ref(const std::vector<double>& x, const std::vector<double>& y) {
  long double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    n += 1;
    sx += x[i];
    sy += y[i];
    sxx += static_cast<long double>(x[i]) * x[i];
    syy += static_cast<long double>(y[i]) * y[i];
    sxy += static_cast<long double>(x[i]) * y[i];
  }
  const long double den = std::sqrt((n * sxx - sx * sx) * (n * syy - sy * sy));
  return den > 0 ? static_cast<double>((n * sxy - sx * sy) / den) : std::nan("");
}

tj::Value page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"arfds-data\">";
  const auto a = html.find(open);
  REQUIRE(a != std::string::npos);
  const auto b = html.find("</script>", a);
  REQUIRE(b != std::string::npos);
  return tj::parse(html.substr(a + open.size(), b - a - open.size()));
}

double num(const tj::Value& v) { return v.kind == tj::Value::Null ? std::nan("") : v.num; }

std::uint32_t be32(const std::string& s, std::size_t o) {
  return (std::uint32_t(static_cast<unsigned char>(s[o])) << 24) | (std::uint32_t(static_cast<unsigned char>(s[o + 1])) << 16) |
         (std::uint32_t(static_cast<unsigned char>(s[o + 2])) << 8) | std::uint32_t(static_cast<unsigned char>(s[o + 3]));
}

}  // namespace

TEST_CASE("study report: correlations against Anscombe's quartet and an independent computation", "[study_report]") {
  const fs::path d = fresh_dir("anscombe");
  write_anscombe(d);
  report::StudyReportOptions o;
  o.images = false;
  o.quiet = true;
  report::write_study_report(d, o);
  const tj::Value D = page_data(slurp(d / "report.html"));
  const std::vector<std::string> inputs = {"c", "x", "x4"}, metrics = {"y1", "y2", "y3", "y4"};
  const std::vector<std::vector<double>> xs = {std::vector<double>(11, 1.0), kX, kX4};
  for (std::size_t m = 0; m < 4; ++m) {
    const auto& r = D["corr"][metrics[m]];
    REQUIRE(r.arr.size() == 3);
    CHECK(r[0].kind == tj::Value::Null);  // c is constant: r undefined
    for (std::size_t i = 1; i < 3; ++i) {
      const double ref = pearson_ref(xs[i], kY[m]);
      INFO(metrics[m] << " against " << inputs[i]);
      CHECK(num(r[i]) == Approx(ref).epsilon(1e-12));
    }
  }
  // The published value, 0.816, for each set against its own x.
  CHECK(std::fabs(num(D["corr"]["y1"][1]) - 0.816) < 5e-4);
  CHECK(std::fabs(num(D["corr"]["y2"][1]) - 0.816) < 5e-4);
  CHECK(std::fabs(num(D["corr"]["y3"][1]) - 0.816) < 5e-4);
  CHECK(std::fabs(num(D["corr"]["y4"][2]) - 0.816) < 1e-3);

  // Scatter plots: 3 inputs <= 4 per metric, so all pairs with a defined r,
  // each metric's by decreasing |r|.
  CHECK(D["scatter"]["all"].b);
  const auto& plots = D["scatter"]["plots"].arr;
  std::size_t k = 0;
  for (std::size_t m = 0; m < 4; ++m) {
    std::vector<std::pair<double, std::string>> want;
    for (std::size_t i = 1; i < 3; ++i) want.emplace_back(std::fabs(pearson_ref(xs[i], kY[m])), inputs[i]);
    std::sort(want.begin(), want.end(), [](auto& a, auto& b) { return a.first > b.first; });
    for (const auto& [absr, name] : want) {
      REQUIRE(k < plots.size());
      CHECK(plots[k]["y"].str == metrics[m]);
      CHECK(plots[k]["x"].str == name);
      CHECK(std::fabs(num(plots[k]["r"])) == Approx(absr).epsilon(1e-12));
      ++k;
    }
  }
  CHECK(k == plots.size());

  // One per metric: the input with the largest |r| alone.
  const report::StudyData s = report::load_study(d);
  const tj::Value D1 = page_data(report::render_study_html(s, {}, 1));
  CHECK_FALSE(D1["scatter"]["all"].b);
  REQUIRE(D1["scatter"]["plots"].arr.size() == 4);
  for (std::size_t m = 0; m < 4; ++m) {
    const bool x4_wins = std::fabs(pearson_ref(kX4, kY[m])) > std::fabs(pearson_ref(kX, kY[m]));
    CHECK(D1["scatter"]["plots"][m]["x"].str == (x4_wins ? "x4" : "x"));
  }
}

TEST_CASE("study report: histograms, statistics and columns from runs.csv; failed runs kept apart", "[study_report]") {
  const fs::path d = fresh_dir("hist");
  write_anscombe(d);
  report::StudyReportOptions o;
  o.images = false;
  o.quiet = true;
  report::write_study_report(d, o);
  const tj::Value D = page_data(slurp(d / "report.html"));
  // Histograms over the 11 successful runs: 20 equal bins over [min, max], the last closed.
  for (std::size_t m = 0; m < 4; ++m) {
    const auto& v = kY[m];
    const double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
    std::vector<double> want(20, 0);
    for (double y : v) want[std::min<std::size_t>(19, static_cast<std::size_t>(std::floor((y - lo) / (hi - lo) * 20)))]++;
    const auto& h = D["histograms"]["y" + std::to_string(m + 1)];
    REQUIRE(h["count"].arr.size() == 20);
    for (std::size_t b = 0; b < 20; ++b) CHECK(h["count"][b].num == want[b]);
    CHECK(h["edges"][0].num == lo);
    CHECK(h["edges"][20].num == hi);
    // Mean and sd (n - 1) over the successful runs.
    double mean = 0;
    for (double y : v) mean += y / 11.0;
    double ss = 0;
    for (double y : v) ss += (y - mean) * (y - mean);
    const auto& st = D["stats"]["y" + std::to_string(m + 1)];
    CHECK(st["n"].num == 11);
    CHECK(st["mean"].num == Approx(mean).epsilon(1e-12));
    CHECK(st["sd"].num == Approx(std::sqrt(ss / 10)).epsilon(1e-12));
    CHECK(st["over"].str == "ok");
  }
  CHECK(std::fabs(D["stats"]["y1"]["mean"].num - 7.50) < 0.005);  // Anscombe: mean of y 7.50
  CHECK(D["stats"]["x"]["n"].num == 12);                          // inputs over every run
  // The columns are runs.csv's, exactly; the failed run's nan is null.
  CHECK(D["cols"]["x"].arr.size() == 12);
  for (std::size_t i = 0; i < 11; ++i) {
    CHECK(D["cols"]["x"][i].num == kX[i]);
    CHECK(D["cols"]["y3"][i].num == kY[2][i]);
  }
  CHECK(D["cols"]["y1"][11].num == 1000000);
  CHECK(D["cols"]["y2"][11].kind == tj::Value::Null);
  CHECK(D["ok"][11].num == 0);
  CHECK(D["ok"][0].num == 1);
  // The failure with its reason (commas, quotes, a newline, "</script>": read back whole).
  REQUIRE(D["failed"].arr.size() == 1);
  CHECK(D["failed"][0]["run"].num == 11);
  CHECK(D["failed"][0]["reason"].str == kFailReason);
  CHECK(D["failure_reasons"][0][0].str == kFailReason);
  CHECK(D["failure_reasons"][0][1].num == 1);
  CHECK(D["study"]["scenario"].str == "/studies/anscombe.lua");
  CHECK(D["history"].arr.empty());
  // The page is deterministic: written again, the same bytes.
  const std::string first = slurp(d / "report.html");
  report::write_study_report(d, o);
  CHECK(slurp(d / "report.html") == first);
}

TEST_CASE("study report: gnuplot images, and a bad runs.csv gives file:line and no report", "[study_report]") {
  const fs::path d = fresh_dir("images");
  write_anscombe(d);
  report::StudyReportOptions o;
  o.quiet = true;
  const auto files = report::write_study_report(d, o);
  if (!files.warnings.empty() && files.images.empty()) {
    WARN("SKIPPED: gnuplot is not installed (apt-get install gnuplot-nox): " << files.warnings[0]);
  } else {
    CHECK(files.images.size() == 16);  // hist_ and scatter_ of 4 metrics, PNG and SVG
    for (const char* m : {"y1", "y2", "y3", "y4"}) {
      const std::string png = slurp(d / "plots" / (std::string("hist_") + m + ".png"));
      REQUIRE(png.size() > 24);
      CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
      CHECK(be32(png, 16) == 640);
      CHECK(be32(png, 20) == 420);
      const std::string svg = slurp(d / "plots" / (std::string("scatter_") + m + ".svg"));
      CHECK(svg.find("<svg") != std::string::npos);
      CHECK(svg.find("<path") != std::string::npos);
    }
    CHECK(!fs::exists(d / "plots.partial"));
    CHECK(!fs::exists(d / "plots/runs.dat"));
  }

  const fs::path bad = fresh_dir("bad");
  write_anscombe(bad);
  { std::ofstream(bad / "runs.csv", std::ios::app) << "12,ok,interface,1,2,3\n"; }
  try {
    report::write_study_report(bad, o);
    FAIL("no error for a short runs.csv row");
  } catch (const report::ReportError& e) {
    // The quoted reason spans two lines, so the short row is line 15.
    CHECK(std::string(e.what()).find("runs.csv:15: error: 6 fields") != std::string::npos);
  }
  CHECK(!fs::exists(bad / "report.html"));
  CHECK(!fs::exists(bad / "plots"));
}

TEST_CASE("study report: units from study.columns on every column; a constant metric is stated, not drawn",
          "[study_report]") {
  const fs::path d = fresh_dir("units");
  // Inputs x [ft], n [] ; metrics y [deg/s], yc [ft] (4.2 in every successful run; the
  // failed run's 9 does not count), u [] .
  std::ofstream(d / "study.columns") << "3\t5\nx\tn\ny\tyc\tu\nft\t\ndeg/s\tft\t\n";
  {
    std::ofstream csv(d / "runs.csv");
    csv << "run,status,reason,x,n,y,yc,u\n";
    for (int i = 0; i < 4; ++i) csv << i << ",ok,interface," << i << ",1," << i * i << ",4.2," << 7 - i << "\n";
    csv << "4,fail,impact,5,1,3,9,0\n";
  }
  report::StudyReportOptions o;
  o.quiet = true;
  o.images = false;
  report::write_study_report(d, o);
  const tj::Value D = page_data(slurp(d / "report.html"));
  CHECK(D["units"]["x"].str == "ft");
  CHECK(D["units"]["n"].str == "");
  CHECK(D["units"]["y"].str == "deg/s");
  CHECK(D["units"]["yc"].str == "ft");
  CHECK(D["units"]["u"].str == "");
  CHECK(D["constants"]["yc"]["text"].str == "= 4.2 ft in all 4 successful runs");
  CHECK(D["constants"]["yc"]["value"].num == 4.2);
  CHECK(D["constants"]["yc"]["runs"].num == 4);
  CHECK(!D["constants"].has("y"));
  CHECK(!D["constants"].has("u"));
  CHECK(report::constant_text(1e-300, "", 1) == "= 1e-300 in the 1 successful run");
  CHECK(report::constant_text(2, "-", 3) == "= 2 in all 3 successful runs");  // "-": no unit

  // The gnuplot images: axes labelled "name [unit]"; the constant metric's figure is
  // its sentence with no bar.
  o.images = true;
  const auto files = report::write_study_report(d, o);
  if (!files.warnings.empty() && files.images.empty()) {
    WARN("SKIPPED: gnuplot is not installed (apt-get install gnuplot-nox): " << files.warnings[0]);
  } else {
    const std::string hy = slurp(d / "plots/hist_y.svg");
    CHECK(hy.find("y [deg/s]") != std::string::npos);
    CHECK(hy.find("<polygon fill = 'rgb( 31,  78, 156)'") != std::string::npos);  // the bars
    const std::string hc = slurp(d / "plots/hist_yc.svg");
    CHECK(hc.find("yc = 4.2 ft in all 4 successful runs") != std::string::npos);
    CHECK(hc.find("<polygon fill = 'rgb( 31,  78, 156)'") == std::string::npos);  // no bar
    const std::string sc = slurp(d / "plots/scatter_y.svg");
    CHECK(sc.find("x [ft]") != std::string::npos);
    CHECK(sc.find("y [deg/s]") != std::string::npos);
  }

  // A units line that does not match the names is an error naming its line.
  std::ofstream(d / "study.columns") << "3\t5\nx\tn\ny\tyc\tu\nft\t\ndeg/s\tft\n";
  try {
    report::write_study_report(d, o);
    FAIL("no error for a short units line");
  } catch (const report::ReportError& e) {
    CHECK(std::string(e.what()).find("study.columns:5: error: 3 metric units expected") != std::string::npos);
  }
}
