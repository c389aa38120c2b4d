// The report's channels and their sampling: the every-step record (steps.f64) beside
// the print list (record.csv), peaks taken from every step, a scenario's own
// run:report{} choice, a model without one (a NESC check case) still charted, and an
// unknown report channel refused before anything runs.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "report/src/report.hpp"
#include "tests/report/report_test_util.hpp"
#include "tests/scenario/json_read.hpp"

namespace fs = std::filesystem;
using namespace arfds;
namespace tj = arfds::test_json;

namespace {

using report_test::slurp;
fs::path fresh_dir(const std::string& name) { return report_test::fresh_dir("arfds_test_report_channels", name); }

tj::Value page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"arfds-data\">";
  const auto a = html.find(open);
  REQUIRE(a != std::string::npos);
  const auto b = html.find("</script>", a + open.size());
  REQUIRE(b != std::string::npos);
  return tj::parse(html.substr(a + open.size(), b - a - open.size()));
}

int sh(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::vector<double> read_f64(const fs::path& p) {
  const std::string b = slurp(p);
  std::vector<double> v(b.size() / sizeof(double));
  std::memcpy(v.data(), b.data(), v.size() * sizeof(double));
  return v;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

}  // namespace

TEST_CASE("report channels: a pulse between print-list samples is in the chart and is the peak") {
  // steps.f64 at 0.01 s (5,000 rows: more than the page keeps per chart) with one pulse
  // at row 1237 (t = 12.37 s); record.csv holds the same signal every 0.5 s, which misses it.
  const fs::path dir = fresh_dir("pulse");
  const std::size_t n = 5000, pulse = 1237;
  auto wave = [](std::size_t i) { return std::sin(0.001 * static_cast<double>(i)); };
  {
    std::vector<double> rows;
    for (std::size_t i = 0; i < n; ++i) {
      rows.push_back(0.01 * static_cast<double>(i));
      rows.push_back(i == pulse ? 5.57 : wave(i));
    }
    std::ofstream f(dir / "steps.f64", std::ios::binary);
    f.write(reinterpret_cast<const char*>(rows.data()), static_cast<std::streamsize>(rows.size() * sizeof(double)));
    std::ofstream csv(dir / "record.csv");
    csv << "t [s],rudder [deg]\n";
    for (std::size_t i = 0; i < n; i += 50) {
      char b[80];
      std::snprintf(b, sizeof b, "%.17g,%.17g\n", 0.01 * static_cast<double>(i), wave(i));
      csv << b;
    }
    std::ofstream m(dir / "manifest.json");
    m << "{\"run_name\": \"pulse\", \"step_record\": {\"file\": \"steps.f64\", \"signals\": [\"rudder\"], "
         "\"units\": [\"deg\"]}, \"report\": {\"strip\": [{\"signal\": \"rudder\", \"label\": \"rudder\"}], \"xy\": []}}\n";
  }
  report::ReportOptions opt;
  opt.images = false;
  opt.quiet = true;
  report::write_report({dir}, opt);
  const tj::Value d = page_data(slurp(dir / "report.html"));
  const tj::Value& c = d["runs"][0]["cols"]["rudder"];
  CHECK(c["every_step"].b);
  CHECK(c["interval"].str == "every step (0.01 s)");
  // The page keeps fewer points than steps, but the pulse is one of them.
  CHECK(c["v"].arr.size() < n);
  bool has_pulse = false;
  for (std::size_t i = 0; i < c["v"].arr.size(); ++i)
    if (c["v"][i].num == 5.57) has_pulse = c["t"][i].num == 0.01 * static_cast<double>(pulse);
  CHECK(has_pulse);
  // The peak comes from every step, not from the print list's samples.
  const tj::Value& pk = d["runs"][0]["peaks"][0];
  CHECK(pk["max"].num == 5.57);
  CHECK(pk["t_max"].num == 0.01 * static_cast<double>(pulse));
  CHECK(pk["samples"].num == static_cast<double>(n));
}

TEST_CASE("report channels: the nominal records its DAC channels every step, the print list on its schedule") {
  const fs::path out = fresh_dir("nominal");
  REQUIRE(sh(std::string(ARFDS_BINARY) + " run " + ARFDS_SOURCE_DIR + "/scenarios/nominal_entry.lua -q --out " +
             out.string()) == 0);
  const fs::path run = out / "nominal";
  const std::string manifest = slurp(run / "manifest.json");
  const tj::Value m = tj::parse(manifest);
  const tj::Value& sr = m["step_record"];
  const std::size_t w = sr["signals"].arr.size() + 1;
  const std::vector<double> steps = read_f64(run / "steps.f64");
  REQUIRE(steps.size() % w == 0);
  const std::size_t rows = steps.size() / w;
  // One row per step from t0, and the interface crossing (interpolated) last.
  CHECK(static_cast<double>(rows) == m["result"]["steps"].num + 1);
  CHECK(steps[(rows - 1) * w] == m["result"]["t"].num);
  CHECK(sr["rows"].num == static_cast<double>(rows));
  std::size_t rud = 0;
  for (std::size_t k = 0; k < sr["signals"].arr.size(); ++k)
    if (sr["signals"][k].str == "autopilot.delr_deg") rud = k + 1;
  REQUIRE(rud > 0);
  CHECK(sr["units"][rud - 1].str == "deg");
  // record.csv: the print list every step to CNGRATE, then every OFTEN = 5 s; at its
  // times the every-step record has the same values, bit for bit.
  std::ifstream csv(run / "record.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> head = scenario_test::split(line, ',');
  std::size_t rc = 0;
  for (std::size_t k = 0; k < head.size(); ++k)
    if (head[k] == "autopilot.delr_deg [deg]") rc = k;
  REQUIRE(rc > 0);
  double print_max = -1e300;
  std::size_t matched = 0, print_rows = 0, j = 0;
  while (std::getline(csv, line)) {
    const auto cells = scenario_test::split(line, ',');
    const double t = num(cells[0]), v = num(cells[rc]);
    ++print_rows;
    print_max = std::max(print_max, std::abs(v));
    while (j < rows && steps[j * w] < t) ++j;
    if (j < rows && steps[j * w] == t) {
      CHECK(steps[j * w + rud] == v);
      ++matched;
    }
  }
  CHECK(matched == print_rows);
  CHECK(print_rows < rows / 10);
  double step_max = -1e300;
  for (std::size_t i = 0; i < rows; ++i) step_max = std::max(step_max, std::abs(steps[i * w + rud]));
  // The print list misses the rudder's peak (issue 27: 1.13 deg against 5.57 deg).
  CHECK(step_max > 2.0 * print_max);
  // The report's peak is the every-step one, and its charts say how they were sampled.
  const tj::Value d = page_data(slurp(run / "report.html"));
  const tj::Value& run0 = d["runs"][0];
  bool found = false;
  for (const auto& p : run0["peaks"].arr)
    if (p["sig"].str == "autopilot.delr_deg") {
      found = true;
      CHECK(std::max(std::abs(p["min"].num), std::abs(p["max"].num)) == step_max);
    }
  CHECK(found);
  CHECK(run0["cols"]["autopilot.delr_deg"]["interval"].str.rfind("every step (0.04 s", 0) == 0);
  CHECK(d["layout"]["strip"].arr.size() == 16);
  CHECK(d["layout"]["strip"][10]["label"].str == "rudder");
  CHECK(run0["missing"].arr.empty());
  // `arfds run` draws no gnuplot images unless asked (--images): the page has its own charts.
  CHECK_FALSE(fs::exists(run / "plots"));
}

TEST_CASE("report channels: a NESC check case without run:report{} charts what it recorded; no empty images") {
  const fs::path out = fresh_dir("nesc");
  REQUIRE(sh(std::string(ARFDS_BINARY) + " run " + ARFDS_SOURCE_DIR + "/scenarios/nesc/atmos_01.lua -q --images --out " +
             out.string() + " > /dev/null 2>&1") == 0);
  fs::path run;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory()) run = e.path();
  REQUIRE(!run.empty());
  const tj::Value d = page_data(slurp(run / "report.html"));
  std::ifstream csv(run / "record.csv");
  std::string line;
  std::getline(csv, line);
  const std::size_t recorded = scenario_test::split(line, ',').size() - 1;
  CHECK(recorded > 5);
  CHECK(d["layout"]["strip"].arr.size() == recorded);
  CHECK(d["layout"]["panels"].arr.empty());
  CHECK(d["runs"][0]["missing"].arr.empty());
  // The strip chart image and nothing else: no cross-plot with nothing to draw.
  if (std::system("gnuplot --version > /dev/null 2>&1") == 0) {
    std::vector<std::string> images;
    for (const auto& e : fs::directory_iterator(run / "plots")) images.push_back(e.path().filename().string());
    std::sort(images.begin(), images.end());
    CHECK(images == std::vector<std::string>{"strip.png", "strip.svg"});
  }
}

TEST_CASE("report channels: an unknown name in run:report{} stops the script before the run") {
  const fs::path dir = fresh_dir("unknown");
  const fs::path lua = dir / "bad_report.lua";
  {
    std::ofstream f(lua);
    f << "local model = arfds.load(\"" << ARFDS_SOURCE_DIR << "/models/orbiter/orbiter.yaml\")\n"
      << "local run = model:run{name = \"bad\"}\n"
      << "run:report{strip = {\"h_ft\", {\"no_such_signal\", \"x\"}}}\n"
      << "return run:go(1)\n";
  }
  const fs::path err = dir / "stderr.txt";
  CHECK(sh(std::string(ARFDS_BINARY) + " run " + lua.string() + " -q --out " + (dir / "out").string() + " 2> " +
           err.string()) != 0);
  const std::string msg = slurp(err);
  CHECK(msg.find("bad_report.lua:3") != std::string::npos);
  CHECK(msg.find("unknown signal 'no_such_signal'") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out" / "bad" / "steps.f64"));
  // A panel needs an x and a y.
  {
    std::ofstream f(lua);
    f << "local model = arfds.load(\"" << ARFDS_SOURCE_DIR << "/models/orbiter/orbiter.yaml\")\n"
      << "local run = model:run{name = \"bad\"}\n"
      << "run:report{xy = {{\"V_fps\"}}}\n"
      << "return run:go(1)\n";
  }
  CHECK(sh(std::string(ARFDS_BINARY) + " run " + lua.string() + " -q --out " + (dir / "out").string() + " 2> " +
           err.string()) != 0);
  CHECK(slurp(err).find("report xy[1] must name x and at least one y") != std::string::npos);
}
