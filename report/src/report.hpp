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
};

struct ReportFiles {
  std::filesystem::path html;
  std::vector<std::filesystem::path> images;
  std::vector<std::string> warnings;  // e.g. gnuplot missing: images skipped
};

// The HTML page for these runs (the first is the reference). Throws ReportError
// when the charting library was not built in.
std::string render_html(const std::vector<RunData>& runs, const Layout& layout);

// Reads the runs, writes DIR0/report.html and DIR0/plots/*. Throws ReportError.
ReportFiles write_report(const std::vector<std::filesystem::path>& run_dirs, const ReportOptions& opt = {});

// For `arfds run`: the report of one finished run (images: also the gnuplot ones). Prints a one-line error on
// stderr and returns 3 on a bad run folder, 0 otherwise (a missing gnuplot is a
// warning: the HTML report is still written).
int write_run_report(const std::filesystem::path& run_dir, bool quiet = false, bool images = false);

}  // namespace arfds::report
