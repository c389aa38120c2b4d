// The run report: `report.html` (one self-contained page: data, dygraphs and
// the page script inlined, so it opens without a network) and, drawn by
// gnuplot, PNG and SVG images for documents in `plots/`. Written into the
// first run's folder; every file atomically (no half-written report).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "report/src/layout.hpp"
#include "report/src/run_data.hpp"

namespace arfds::report {

struct ReportOptions {
  bool images = true;            // PNG + SVG through gnuplot (skipped, with a note, if absent)
  std::string gnuplot = "gnuplot";  // program name or path
  bool quiet = false;            // no "wrote ..." lines on stdout
  // Where the report goes: "" = the run's own folder (one run only). An overlay of
  // several runs goes into a folder of its own, never over a run's own report.
  std::filesystem::path out_dir;
};

struct ReportFiles {
  std::filesystem::path html;
  std::vector<std::filesystem::path> images;
  std::vector<std::string> warnings;  // e.g. gnuplot missing: images skipped
};

// The HTML page for these runs (the first is the reference). Throws ReportError
// when the charting library was not built in.
std::string render_html(const std::vector<RunData>& runs, const Layout& layout);

// Reads the runs, writes OUT/report.html and OUT/plots/* (OUT: opt.out_dir, or the one
// run's folder). Throws ReportError; several runs without out_dir is an error.
ReportFiles write_report(const std::vector<std::filesystem::path>& run_dirs, const ReportOptions& opt = {});

// For `arfds run`: the report of one finished run (images: also the gnuplot ones). Prints a one-line error on
// stderr and returns 3 on a bad run folder, 0 otherwise (a missing gnuplot is a
// warning: the HTML report is still written).
int write_run_report(const std::filesystem::path& run_dir, bool quiet = false, bool images = false);

}  // namespace arfds::report
