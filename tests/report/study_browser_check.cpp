// The dispersion study report in a real browser (headless Debian chromium):
// runs a short study with failed runs and kept time histories, loads its
// report.html and reads back the DOM the page script leaves (every histogram
// and scatter plot drawn, failed runs marked, no script error), opens a linked
// run report, and takes a screenshot. Exit 77 (CTest: skipped) without chromium.
//
//   study_browser_check WORK_DIR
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
#include "../scenario/failing_study.hpp"

namespace fs = std::filesystem;
using namespace browser_check;

namespace {



using arfds::montecarlo_test::failing_study_script;

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t k = s.find(what); k != std::string::npos; k = s.find(what, k + 1)) ++n;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  std::string chromium;
  fs::path work;
  if (const int rc = start(argc, argv, "study_browser_check", "study report page", chromium, work); rc >= 0) return rc;
  const std::string arfds = ARFDS_BINARY;
  {
    std::ofstream o(work / "study.lua");
    o << failing_study_script();
  }
  const fs::path out = work / "mc";
  check(sh(arfds + " montecarlo " + (work / "study.lua").string() + " --runs 24 --seed 1 --jobs 2 --quiet" +
           " --keep-history 0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23 --no-images --out " + out.string() + " > " + (work / "mc.log").string() + " 2>&1") == 0,
        "arfds montecarlo: 24 runs with failures");
  std::size_t nfail = 0;
  std::string diverged;  // the first failed run whose time history was kept
  {
    std::ifstream in(out / "runs.csv");
    for (std::string l; std::getline(in, l);) {
      nfail += l.find(",fail,") != std::string::npos;
      if (l.find(",fail,") == std::string::npos) continue;
      char n[32];
      std::snprintf(n, sizeof n, "run%06d", std::atoi(l.substr(0, l.find(',')).c_str()));
      if (diverged.empty() && fs::exists(out / "history" / n / "record.csv")) diverged = l.substr(0, l.find(','));
    }
  }
  // A failed run's folder is there when the runner writes the files of a run that raised an error.
  if (diverged.empty()) {
    std::printf("note: no failed run left a time history; checking an ok run's report link instead\n");
    diverged = "0";
  }
  char name[32];
  std::snprintf(name, sizeof name, "run%06d", std::atoi(diverged.c_str()));
  check(nfail > 0, std::to_string(nfail) + " failed runs in runs.csv");
  const Page p = load(chromium, work, out / "report.html", "study");
  const std::string st = tag_with_id(p.dom, "status");
  check(attr(st, "data-state") == "ok", "page status ok (status element: " + st + ")");
  check(attr(st, "data-failed") == std::to_string(nfail), "the page counts " + attr(st, "data-failed") + " failed runs");
  // Every histogram and scatter plot the page made is drawn.
  const std::size_t hists = count(p.dom, "id=\"hist-"), scatters = count(p.dom, "id=\"scatter-");
  check(hists == 7, std::to_string(hists) + " histograms (one per outcome metric: t_s, steps and 5 declared)");
  check(scatters > 0, std::to_string(scatters) + " scatter plots");
  std::size_t drawn = 0, constant = 0;
  for (std::size_t i = 0; i < hists; ++i) {
    const std::string state = attr(tag_with_id(p.dom, "hist-" + std::to_string(i)), "data-state");
    drawn += state == "drawn";
    constant += state == "constant";  // one value in every successful run: stated, no chart
  }
  check(attr(st, "data-constants") == std::to_string(constant), "status says " + attr(st, "data-constants") + " constant metrics");
  for (std::size_t i = 0; i < scatters; ++i) {
    const std::string t = tag_with_id(p.dom, "scatter-" + std::to_string(i));
    drawn += attr(t, "data-state") == "drawn";
  }
  check(drawn + constant == hists + scatters,
        std::to_string(drawn) + " of " + std::to_string(hists + scatters - constant) + " charts drawn");
  check(attr(st, "data-charts") == std::to_string(drawn), "status says " + attr(st, "data-charts") + " charts");
  check(count(p.dom, "<canvas") >= drawn, std::to_string(count(p.dom, "<canvas")) + " canvases in the page");
  // Failed runs are marked: drawn red where they have a value, ticks where not.
  std::size_t red = 0, ticks = 0;
  for (std::size_t i = 0; i < scatters; ++i) {
    const std::string t = tag_with_id(p.dom, "scatter-" + std::to_string(i));
    red += std::atoi(attr(t, "data-failed-points").c_str());
    ticks += std::atoi(attr(t, "data-failed-ticks").c_str());
  }
  check(red > 0, std::to_string(red) + " failed-run points in the scatter plots");
  check(ticks > 0, std::to_string(ticks) + " failed-run ticks (runs without a value) in the scatter plots");
  check(tag_with_id(p.dom, "summary-table").size() > 0 && tag_with_id(p.dom, "corr-table").size() > 0 &&
            tag_with_id(p.dom, "failure-reasons").size() > 0,
        "summary, correlation and failure tables present");
  check(p.dom.find("href=\"history/" + std::string(name) + "/report.html\"") != std::string::npos,
        "run " + diverged + "'s own report linked");
  const auto errs = page_errors(p.log);
  check(errs.empty(), "no script errors in chromium's console" + (errs.empty() ? std::string() : ": " + errs[0]));

  // The linked run report opens too.
  const Page h = load(chromium, work, out / "history" / name / "report.html", "failed_run");
  check(attr(tag_with_id(h.dom, "status"), "data-state") == "ok", "run " + diverged + "'s report: page status ok");

  check(screenshot(chromium, work, out / "report.html", "", work / "study_top.png", 1400, 1600),
        "screenshot of the study report (study_top.png, 1400x1600)");
  std::printf("screenshots in %s\n", work.c_str());
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed ? 1 : 0;
}
