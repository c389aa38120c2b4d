// The report page in a real browser (headless Debian chromium): flies the
// nominal entry, writes its report, loads it and reads back the DOM the page
// script leaves (every chart drawn, no script error), then a run folder with a
// channel removed (shown "not recorded", not an error), and takes screenshots.
// Exit 77 (CTest: skipped, printed as such) when chromium is not installed.
//
//   report_browser_check WORK_DIR
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "browser_util.hpp"

namespace fs = std::filesystem;
using namespace browser_check;

namespace {

const char* kStrip[] = {"h_ft", "V_fps", "aero.ACCEL", "body.alpha_deg", "autopilot.elevator.erralp.y",
                        "body.phi_deg", "autopilot.errphi.y", "range_nmi", "autopilot.dela_deg",
                        "autopilot.dele_deg", "autopilot.delr_deg", "body.p_deg_s", "body.q_deg_s",
                        "body.r_deg_s", "body.beta_deg", "body.gamma_deg"};
const char* kPanels[] = {"h_v", "drag_v", "track", "jets", "fuel"};

}  // namespace

int main(int argc, char** argv) {
  std::string chromium;
  fs::path work;
  if (const int rc = start(argc, argv, "report_browser_check", "report page", chromium, work); rc >= 0) return rc;
  const std::string arfds = ARFDS_BINARY;

  // The nominal entry and its report.
  const fs::path out = work / "nominal";
  check(sh(arfds + " run " + ARFDS_SOURCE_DIR "/scenarios/nominal_entry.lua --quiet --out " + out.string()) == 0,
        "arfds run nominal_entry.lua");
  const fs::path run = out / "nominal";
  check(sh(arfds + " plot --quiet " + run.string()) == 0, "arfds plot on the nominal run");
  const Page p = load(chromium, work, run / "report.html", "nominal");
  const std::string st = tag_with_id(p.dom, "status");
  check(attr(st, "data-state") == "ok", "page status ok (status element: " + st + ")");
  check(attr(st, "data-charts") == "21", "21 charts drawn (16 strip channels + 5 cross-plots), page says " +
                                             attr(st, "data-charts"));
  check(attr(st, "data-not-recorded").empty(), "every channel recorded in the nominal run");
  for (int i = 0; i < 16; ++i) {
    const std::string t = tag_with_id(p.dom, "strip-" + std::to_string(i));
    check(attr(t, "data-sig") == kStrip[i] && attr(t, "data-state") == "drawn" &&
              std::atoi(attr(t, "data-points").c_str()) > 100,
          std::string("strip channel ") + kStrip[i] + " drawn with " + attr(t, "data-points") + " points");
  }
  for (const char* id : kPanels) {
    const std::string t = tag_with_id(p.dom, std::string("panel-") + id);
    check(attr(t, "data-state") == "drawn" && std::atoi(attr(t, "data-points").c_str()) > 10,
          std::string("cross-plot ") + id + " drawn with " + attr(t, "data-points") + " points");
  }
  // dygraphs draws on canvases: one set per chart.
  std::size_t canvases = 0;
  for (std::size_t k = p.dom.find("<canvas"); k != std::string::npos; k = p.dom.find("<canvas", k + 1)) ++canvases;
  check(canvases >= 21, std::to_string(canvases) + " canvases in the page");
  const auto errs = page_errors(p.log);
  check(errs.empty(), "no script errors in chromium's console" + (errs.empty() ? std::string() : ": " + errs[0]));

  // The same run with the aileron channel cut from the CSV, and without its every-step
  // record (the manifest's step_record line dropped, steps.f64 not copied), so the
  // charts come from the print list: "not recorded".
  const fs::path cut = work / "cut";
  fs::create_directories(cut);
  fs::copy_file(run / "events.jsonl", cut / "events.jsonl");
  {
    std::ifstream in(run / "manifest.json");
    std::ofstream o(cut / "manifest.json");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("  \"step_record\":", 0) != 0) o << line << "\n";
  }
  {
    std::ifstream in(run / "record.csv");
    std::ofstream o(cut / "record.csv");
    std::size_t drop = 0, lineno = 0;
    for (std::string line; std::getline(in, line); ++lineno) {
      std::vector<std::string> cells;
      std::stringstream ls(line);
      for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
      if (lineno == 0)
        for (std::size_t i = 0; i < cells.size(); ++i)
          if (cells[i].rfind("autopilot.dela_deg [", 0) == 0) drop = i;
      std::string row;
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (i != drop || drop == 0) row += (row.empty() ? "" : ",") + cells[i];
      o << row << "\n";
    }
    check(drop > 0, "aileron column found and cut");
  }
  check(sh(arfds + " plot --quiet --no-images " + cut.string()) == 0, "arfds plot on the cut run");
  const Page c = load(chromium, work, cut / "report.html", "cut");
  const std::string cst = tag_with_id(c.dom, "status");
  check(attr(cst, "data-state") == "ok", "cut run: page status ok");
  check(attr(cst, "data-not-recorded") == "autopilot.dela_deg", "cut run: aileron listed as not recorded");
  check(attr(tag_with_id(c.dom, "strip-8"), "data-state") == "not-recorded", "cut run: aileron chart says not recorded");
  check(attr(cst, "data-charts") == "20", "cut run: the other 20 charts drawn");

  // Two runs overlaid: the nominal and the cut one.
  check(sh(arfds + " plot --quiet --no-images " + cut.string() + " " + run.string() + " --out " + (work / "two").string()) == 0,
        "arfds plot on two runs");
  const Page two = load(chromium, work, work / "two" / "report.html", "two");
  check(attr(tag_with_id(two.dom, "status"), "data-state") == "ok", "two runs: page status ok");
  check(attr(tag_with_id(two.dom, "strip-8"), "data-state") == "drawn", "two runs: aileron drawn from the run that has it");

  // Screenshots (docs/report.md uses these).
  check(screenshot(chromium, work, run / "report.html", "", work / "report_top.png", 1400, 1300),
        "screenshot of the strip chart (report_top.png, 1400x1300)");
  check(screenshot(chromium, work, run / "report.html", "?only=cross", work / "report_cross.png", 1400, 1100),
        "screenshot of the cross-plots (report_cross.png, 1400x1100)");
  std::printf("screenshots in %s\n", work.c_str());
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed ? 1 : 0;
}
