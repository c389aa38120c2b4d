// The report generator on small synthetic run folders written here: the page
// carries every channel's data exactly as the CSV had it (read back with the
// tests' own JSON reader), channels not recorded are named, events are
// classed, labels name what differs between runs, gnuplot images are real
// PNG/SVG files of the requested size, and bad input gives file:line and no
// report.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/report/report_test_util.hpp"
#include "tests/scenario/json_read.hpp"
#include "report/src/layout.hpp"
#include "report/src/report.hpp"

namespace fs = std::filesystem;
using namespace arfds;
namespace tj = arfds::test_json;

namespace {

using report_test::slurp;
fs::path fresh_dir(const std::string& name) { return report_test::fresh_dir("arfds_test_report", name); }

// Channel k's value at time t: a different, exactly printable function each.
double value(std::size_t k, double t) { return static_cast<double>(k) * 100.0 + std::sin(0.3 * t + k) * 7.25; }

// The orbiter's report as scenarios/nominal_entry.lua chooses it (run:report{}): the
// 16 DAC channels in the listing's order (006017-006056) and the cross-plots.
const report::Layout& orbiter_layout() {
  static const report::Layout l = [] {
    report::Layout l;
    l.strip = {{"h_ft", "altitude"}, {"V_fps", "velocity"}, {"aero.ACCEL", "acceleration"},
               {"body.alpha_deg", "alpha"}, {"autopilot.elevator.erralp.y", "alpha error"},
               {"body.phi_deg", "bank"}, {"autopilot.errphi.y", "bank error"}, {"range_nmi", "range to go"},
               {"autopilot.dela_deg", "aileron"}, {"autopilot.dele_deg", "elevator"},
               {"autopilot.delr_deg", "rudder"}, {"body.p_deg_s", "roll rate p"}, {"body.q_deg_s", "pitch rate q"},
               {"body.r_deg_s", "yaw rate r"}, {"body.beta_deg", "sideslip beta"},
               {"body.gamma_deg", "flight path gamma"}};
    l.panels = {
        {"h_v", "Altitude against velocity", "V_fps", "V_fps", {"h_ft"}, "h_ft", false, 0, 0, ""},
        {"drag_v", "Drag acceleration against velocity, with the guidance reference", "V_fps", "V_fps",
         {"guidance.drag_fps2", "guidance.drag_ref_fps2"}, "drag", false, 0, 0, ""},
        {"track", "Ground track to the runway", "body.lon_deg", "body.lon_deg", {"body.lat_gc_deg"},
         "body.lat_gc_deg", true, -120.5338, 34.55577617, "runway"},
        {"jets", "RCS jets firing", "t", "time",
         {"autopilot.rolp", "autopilot.roln", "autopilot.pitp", "autopilot.pitn", "autopilot.yawp", "autopilot.yawn"},
         "jets", false, 0, 0, ""},
        {"fuel", "RCS fuel used", "t", "time", {"rcs.FUELUSE"}, "rcs.FUELUSE", false, 0, 0, ""},
    };
    return l;
  }();
  return l;
}

// The manifest's "report" member for a layout (what ScenarioRun::set_report_layout writes).
std::string layout_json(const report::Layout& l) {
  std::string o = "{\"strip\": [";
  for (std::size_t i = 0; i < l.strip.size(); ++i)
    o += std::string(i ? ", " : "") + "{\"signal\": \"" + l.strip[i].signal + "\", \"label\": \"" + l.strip[i].label + "\"}";
  o += "], \"xy\": [";
  for (std::size_t i = 0; i < l.panels.size(); ++i) {
    const auto& p = l.panels[i];
    o += std::string(i ? ", " : "") + "{\"id\": \"" + p.id + "\", \"title\": \"" + p.title + "\", \"x\": \"" + p.x + "\", \"ys\": [";
    for (std::size_t k = 0; k < p.ys.size(); ++k) o += std::string(k ? ", " : "") + "\"" + p.ys[k] + "\"";
    o += "]";
    if (p.has_point) {
      char b[96];
      std::snprintf(b, sizeof b, ", \"point\": {\"x\": %.17g, \"y\": %.17g, \"label\": \"", p.point_x, p.point_y);
      o += b + p.point_label + "\"}";
    }
    o += "}";
  }
  return o + "]}";
}

// A run folder: the layout's signals minus `omit`, rows t = 0, 0.5, ... 10 s.
void write_run(const fs::path& dir, const std::string& name, const std::string& scheme, double gcnb,
               const std::set<std::string>& omit, std::vector<std::string>* written = nullptr) {
  const auto sigs = orbiter_layout().signals();
  std::ofstream csv(dir / "record.csv");
  csv << "t [s]";
  std::vector<std::size_t> cols;
  for (std::size_t k = 0; k < sigs.size(); ++k) {
    if (omit.count(sigs[k])) continue;
    cols.push_back(k);
    csv << "," << sigs[k] << " [u" << k << "]";
    if (written) written->push_back(sigs[k]);
  }
  csv << "\n";
  char buf[64];
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.5 * i;
    std::snprintf(buf, sizeof buf, "%.17g", t);
    csv << buf;
    for (std::size_t k : cols) {
      std::snprintf(buf, sizeof buf, "%.17g", value(k, t));
      csv << "," << buf;
    }
    csv << "\n";
  }
  std::ofstream ev(dir / "events.jsonl");
  ev << "{\"t\":0,\"kind\":\"reset\",\"text\":\"initial conditions computed\",\"values\":{}}\n"
        "{\"t\":0,\"kind\":\"script\",\"text\":\"guidance phase 0 (constant attitude)\",\"values\":{}}\n"
        "{\"t\":2.5,\"kind\":\"script\",\"text\":\"RCS rolp 2 jets\",\"values\":{\"jets\":2}}\n"
        "{\"t\":3,\"kind\":\"script\",\"text\":\"RCS rolp 0 jets\",\"values\":{\"jets\":0}}\n"
        "{\"t\":4,\"kind\":\"script\",\"text\":\"guidance phase 1 (constant heat rate)\",\"values\":{}}\n"
        "{\"t\":6,\"kind\":\"script\",\"text\":\"RCS yawn 1 jets\",\"values\":{\"jets\":1}}\n"
        "{\"t\":9,\"kind\":\"script\",\"text\":\"LDISO 111: h < 70,000 ft </script>\",\"values\":{}}\n"
        "{\"t\":10,\"kind\":\"stop\",\"text\":\"interface\",\"values\":{}}\n";
  std::ofstream m(dir / "manifest.json");
  m << "{\n  \"run_name\": \"" << name << "\",\n  \"scenario_file\": \"synthetic.lua\",\n"
    << "  \"options\": {\"steps_per_second\": 25, \"scheme\": \"" << scheme << "\"},\n"
    << "  \"parameters\": [\n"
    << "    {\"name\": \"GCNB\", \"value\": " << gcnb << ", \"unit\": \"1\", \"changed\": " << (gcnb != 1 ? "true" : "false")
    << ", \"meaning\": \"gain\"},\n"
    << "    {\"name\": \"HAIC\", \"value\": 400000, \"unit\": \"ft\", \"changed\": false, \"meaning\": \"h0\"}\n  ],\n"
    << "  \"report\": " << layout_json(orbiter_layout()) << "\n}\n";
}

// The page's data block, parsed by the tests' JSON reader.
tj::Value page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"arfds-data\">";
  const auto a = html.find(open);
  REQUIRE(a != std::string::npos);
  const auto b = html.find("</script>", a + open.size());
  REQUIRE(b != std::string::npos);
  return tj::parse(html.substr(a + open.size(), b - a - open.size()));
}

struct Png {
  bool ok = false;
  unsigned w = 0, h = 0;
};
Png read_png(const fs::path& p) {
  const std::string s = slurp(p);
  Png r;
  if (s.size() < 24 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || s.compare(12, 4, "IHDR") != 0) return r;
  auto be = [&](std::size_t o) {
    return (unsigned(static_cast<unsigned char>(s[o])) << 24) | (unsigned(static_cast<unsigned char>(s[o + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(s[o + 2])) << 8) | unsigned(static_cast<unsigned char>(s[o + 3]));
  };
  r.ok = true;
  r.w = be(16);
  r.h = be(20);
  return r;
}

bool have_gnuplot() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("report: the page carries every channel's data as recorded, and names the missing ones") {
  const fs::path dir = fresh_dir("one");
  const std::set<std::string> omit{"body.beta_deg", "guidance.drag_ref_fps2"};
  std::vector<std::string> written;
  write_run(dir, "nominal", "RK2", 1.2, omit, &written);
  report::ReportOptions opt;
  opt.images = false;
  opt.quiet = true;
  const auto files = report::write_report({dir}, opt);
  REQUIRE(files.html == dir / "report.html");
  const std::string html = slurp(files.html);

  // Self-contained: the charting library and the page script are inlined, nothing is fetched.
  CHECK(html.find("Dygraph.synchronize = synchronize") != std::string::npos);
  CHECK(html.find("src=\"http") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);

  const tj::Value d = page_data(html);
  const tj::Value& run = d["runs"][0];
  // The layout: the 16 DAC channels in the listing's order.
  REQUIRE(d["layout"]["strip"].arr.size() == 16);
  CHECK(d["layout"]["strip"][0]["sig"].str == "h_ft");
  CHECK(d["layout"]["strip"][15]["sig"].str == "body.gamma_deg");
  // The ground track's marked point (the runway), as the scenario gave it.
  CHECK(d["layout"]["panels"][2]["id"].str == "track");
  CHECK(d["layout"]["panels"][2]["point"]["y"].num == 34.55577617);
  CHECK(d["layout"]["panels"][2]["point"]["x"].num == -120.5338);
  CHECK(d["layout"]["panels"][2]["point"]["label"].str == "runway");
  CHECK_FALSE(d["layout"]["panels"][0].has("point"));

  const auto sigs = orbiter_layout().signals();
  REQUIRE(run["t"].arr.size() == 21);
  for (int i = 0; i <= 20; ++i) CHECK(run["t"][i].num == 0.5 * i);
  for (std::size_t k = 0; k < sigs.size(); ++k) {
    INFO(sigs[k]);
    if (omit.count(sigs[k])) {
      CHECK_FALSE(run["cols"].has(sigs[k]));
      continue;
    }
    const tj::Value& c = run["cols"][sigs[k]];
    CHECK(c["unit"].str == "u" + std::to_string(k));
    REQUIRE(c["v"].arr.size() == 21);
    for (int i = 0; i <= 20; ++i) CHECK(c["v"][i].num == value(k, 0.5 * i));  // exact: round-trip printing
  }
  std::set<std::string> missing;
  for (const auto& m : run["missing"].arr) missing.insert(m.str);
  CHECK(missing == omit);

  // Events: classed for the markers; text that would close a <script> stays data.
  std::map<std::string, int> cls;
  for (const auto& e : run["events"].arr) ++cls[e["cls"].str];
  CHECK(cls["phase"] == 2);
  CHECK(cls["rcs"] == 3);
  CHECK(cls["interface"] == 2);
  CHECK(cls["other"] == 1);
  CHECK(run["events"][6]["text"].str == "LDISO 111: h < 70,000 ft </script>");
  // Jet steps from the event log: rolp on with 2 jets at 2.5 s, off at 3 s.
  const tj::Value& rolp = run["jets"]["autopilot.rolp"];
  REQUIRE(rolp.arr.size() == 2);
  CHECK(rolp[0][0].num == 2.5);
  CHECK(rolp[0][1].num == 2);
  CHECK(rolp[1][1].num == 0);
  CHECK_FALSE(run["jets"].has("autopilot.pitp"));
  // One run: its label names the parameters it changed from the defaults.
  CHECK(run["label"].str == "nominal (GCNB = 1.2)");
}

TEST_CASE("report: two runs overlay, labelled by what differs between them") {
  const fs::path a = fresh_dir("a"), b = fresh_dir("b");
  write_run(a, "nominal", "RK2", 1.0, {});
  write_run(b, "rk4_gcnb", "RK4", 1.2, {"h_ft"});
  report::ReportOptions opt;
  opt.images = false;
  opt.quiet = true;
  // An overlay goes into its own folder, never over a run's own report.
  CHECK_THROWS_WITH(report::write_report({a, b}, opt), Catch::Contains("needs its own folder (--out DIR)"));
  opt.out_dir = a;
  CHECK_THROWS_WITH(report::write_report({a, b}, opt), Catch::Contains("is one of the runs' folders"));
  opt.out_dir = a.parent_path() / "overlay_ab";
  report::write_report({a, b}, opt);
  CHECK_FALSE(fs::exists(a / "report.html"));
  CHECK_FALSE(fs::exists(b / "report.html"));
  const tj::Value d = page_data(slurp(opt.out_dir / "report.html"));
  REQUIRE(d["runs"].arr.size() == 2);
  CHECK(d["runs"][0]["label"].str == "nominal (scheme = RK2, GCNB = 1)");
  CHECK(d["runs"][1]["label"].str == "rk4_gcnb (scheme = RK4, GCNB = 1.2)");
  CHECK(d["runs"][0]["cols"].has("h_ft"));
  CHECK_FALSE(d["runs"][1]["cols"].has("h_ft"));
  CHECK(d["runs"][1]["missing"][0].str == "h_ft");
}

TEST_CASE("report: gnuplot draws PNG and SVG images of the requested size") {
  if (!have_gnuplot()) {
    WARN("gnuplot not installed (apt-get install gnuplot-nox): image test not run");
    FAIL("gnuplot is needed for the report images");
  }
  const fs::path dir = fresh_dir("img");
  write_run(dir, "nominal", "RK2", 1.0, {"body.beta_deg"});
  report::ReportOptions opt;
  opt.quiet = true;
  const auto files = report::write_report({dir}, opt);
  CHECK(files.warnings.empty());
  CHECK(files.images.size() == 2 * (1 + orbiter_layout().panels.size()));
  const Png strip = read_png(dir / "plots" / "strip.png");
  REQUIRE(strip.ok);
  CHECK(strip.w == 1000);
  CHECK(strip.h == 110 * 16 + 80);
  for (const auto& p : orbiter_layout().panels) {
    INFO(p.id);
    const Png png = read_png(dir / "plots" / (p.id + ".png"));
    CHECK(png.ok);
    CHECK(png.w == 900);
    CHECK(png.h == 560);
    const std::string svg = slurp(dir / "plots" / (p.id + ".svg"));
    CHECK(svg.find("<svg") != std::string::npos);
    CHECK(svg.find("<path") != std::string::npos);
  }
  // The strip chart's SVG says which channel was not recorded.
  CHECK(slurp(dir / "plots" / "strip.svg").find("not recorded") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "plots.partial"));
}

TEST_CASE("report: a failing gnuplot of the two leaves no images and says what it printed") {
  // write_images runs two gnuplot processes at once (the strip chart, the cross-plots).
  // A stand-in that fails on the cross-plots' script only: the error carries its output,
  // and neither the strip chart it drew nor a staging folder is left.
  const fs::path dir = fresh_dir("gpfail");
  write_run(dir, "nominal", "RK2", 1.0, {});
  const fs::path fake = dir.parent_path() / "fake_gnuplot_gpfail.sh";
  {
    std::ofstream f(fake);
    f << "#!/bin/sh\nif grep -q 'Altitude against velocity' \"$1\"; then echo 'cross-plots refused'; exit 1; fi\n"
         "exec gnuplot \"$@\"\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  report::ReportOptions opt;
  opt.quiet = true;
  opt.gnuplot = fake.string();
  try {
    report::write_report({dir}, opt);
    FAIL("no error");
  } catch (const report::ReportError& e) {
    CHECK_THAT(e.what(), Catch::Contains("gnuplot failed") && Catch::Contains("cross-plots refused"));
  }
  CHECK_FALSE(fs::exists(dir / "plots" / "strip.png"));
  CHECK_FALSE(fs::exists(dir / "plots.partial"));
  fs::remove(fake);

  // A program that is not there: the page is written, the images skipped with a note.
  opt.gnuplot = (dir / "no_such_gnuplot").string();
  const auto files = report::write_report({dir}, opt);
  CHECK(files.images.empty());
  REQUIRE(files.warnings.size() == 1);
  CHECK(fs::exists(files.html));
}

TEST_CASE("report: bad run files give file:line and write no report") {
  const fs::path dir = fresh_dir("bad");
  write_run(dir, "nominal", "RK2", 1.0, {});
  report::ReportOptions opt;
  opt.images = false;
  opt.quiet = true;
  {
    std::ofstream csv(dir / "record.csv", std::ios::app);
    csv << "10.5,oops\n";
  }
  try {
    report::write_report({dir}, opt);
    FAIL("no error");
  } catch (const report::ReportError& e) {
    CHECK(std::string(e.what()).find((dir / "record.csv").string() + ":23: ") == 0);
  }
  CHECK_FALSE(fs::exists(dir / "report.html"));

  write_run(dir, "nominal", "RK2", 1.0, {});
  {
    std::ofstream ev(dir / "events.jsonl", std::ios::app);
    ev << "{\"t\": 11, \"kind\": \"script\", \"text\": \"unterminated}\n";
  }
  try {
    report::write_report({dir}, opt);
    FAIL("no error");
  } catch (const report::ReportError& e) {
    CHECK(std::string(e.what()).find((dir / "events.jsonl").string() + ":9: ") == 0);
  }
  CHECK_FALSE(fs::exists(dir / "report.html"));

  try {
    report::write_report({dir / "nowhere"}, opt);
    FAIL("no error");
  } catch (const report::ReportError& e) {
    CHECK(std::string(e.what()).find("not a run folder") != std::string::npos);
  }
}

TEST_CASE("report: a run folder without events or manifest still plots, with notes") {
  const fs::path dir = fresh_dir("bare");
  write_run(dir, "x", "RK2", 1.0, {});
  fs::remove(dir / "events.jsonl");
  fs::remove(dir / "manifest.json");
  report::ReportOptions opt;
  opt.images = false;
  opt.quiet = true;
  report::write_report({dir}, opt);
  const tj::Value d = page_data(slurp(dir / "report.html"));
  CHECK(d["runs"][0]["name"].str == "bare");  // the folder's name
  CHECK(d["runs"][0]["notes"].arr.size() == 2);
  CHECK(d["runs"][0]["events"].arr.empty());
}

TEST_CASE("report: a record with the NESC time column plots; any other first column is refused") {
  const fs::path dir = fresh_dir("nesc_time");
  {
    std::ofstream csv(dir / "record.csv");
    csv << "time,altitudeMsl_ft\n0,30000\n0.5,29996\n1,29984\n";
  }
  report::ReportOptions opt;
  opt.images = false;
  opt.quiet = true;
  report::write_report({dir}, opt);
  const tj::Value d = page_data(slurp(dir / "report.html"));
  REQUIRE(d["runs"][0]["t"].arr.size() == 3);
  CHECK(d["runs"][0]["t"].arr[2].num == 1.0);
  fs::remove(dir / "report.html");
  {
    std::ofstream csv(dir / "record.csv");
    csv << "x,altitudeMsl_ft\n0,30000\n";
  }
  CHECK_THROWS_WITH(report::write_report({dir}, opt), Catch::Contains("expected 't [s]' or 'time'"));
  CHECK_FALSE(fs::exists(dir / "report.html"));
}

TEST_CASE("report: `arfds plot` exit codes") {
  const fs::path dir = fresh_dir("cli");
  write_run(dir, "nominal", "RK2", 1.0, {});
  auto run = [](const std::string& args) {
    const int st = std::system((std::string(ARFDS_BINARY) + " " + args + " > /dev/null 2>&1").c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  CHECK(run("plot") == 2);
  CHECK(run("plot --bogus " + dir.string()) == 2);
  CHECK(run("plot " + (dir / "nowhere").string()) == 3);
  CHECK(run("plot --no-images --quiet " + dir.string()) == 0);
  CHECK(fs::exists(dir / "report.html"));
}
