// The study report of a dispersion study (docs/montecarlo.md): `report.html`
// in the study folder -- one self-contained page like the run report (the same
// embedded dygraphs, the data inlined as JSON) with the summary table, failures
// and their reasons, one histogram per outcome metric, scatter plots of each
// metric against its most correlated inputs, the correlation table and links
// to the reports of the runs whose time histories were kept -- and, drawn by
// gnuplot, the same histograms and scatter plots as PNG and SVG in `plots/`.
//
// Read from the study's own result files (runs.csv, study.columns,
// study.json), so it is the same whichever way the study was spread or merged,
// and holds no date or host: the same rows give the same bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/src/report.hpp"

namespace arfds::report {

struct StudyData {
  std::filesystem::path dir;
  std::string scenario;                 // from study.json ("" if absent)
  std::uint64_t seed = 0, runs_total = 0;
  std::vector<std::string> inputs, metrics;
  // Per column, the unit from study.columns ("" for none, or when the folder has no units lines).
  std::vector<std::string> input_units, metric_units;
  std::vector<std::uint64_t> run;       // per row, in runs.csv order
  std::vector<bool> ok;
  std::vector<std::string> reason;
  std::vector<std::vector<double>> cols;  // per column (inputs, then metrics), one value per row

  std::size_t ncols() const { return inputs.size() + metrics.size(); }
  const std::vector<double>& metric(std::size_t m) const { return cols[inputs.size() + m]; }
  std::vector<double> ok_values(std::size_t col) const;  // the column over the successful runs
  std::string unit(std::size_t col) const;                // "" for none
  // "name [unit]" (or the name alone), for axes and headings.
  std::string label(std::size_t col) const;
};

// A metric's value when every successful run has the same one (bit for bit),
// with the number of those runs; nullopt when it varies or no run succeeded.
std::optional<std::pair<double, std::size_t>> constant_value(const std::vector<double>& ok_values);

// "= 4.2 ft in all 1000 successful runs": how a constant metric is reported.
std::string constant_text(double value, const std::string& unit, std::size_t runs);

// Reads DIR/runs.csv and DIR/study.columns (DIR/study.json for the scenario).
// Throws ReportError (`file:line: message`).
StudyData load_study(const std::filesystem::path& dir);

// Pearson's r of each metric against each input over the successful runs:
// r[metric][input] (NaN where undefined: a constant column, < 3 pairs).
std::vector<std::vector<double>> study_correlations(const StudyData& s);

// A scatter plot: metric against input.
struct ScatterPick {
  std::size_t metric = 0, input = 0;
  double r = 0.0;
};
// For each metric (in column order), its `per_metric` inputs with the largest
// |r| (ties in input order); every input when there are no more. Pairs whose r
// is undefined (a constant column) are left out.
std::vector<ScatterPick> scatter_picks(const StudyData& s, const std::vector<std::vector<double>>& r,
                                       std::size_t per_metric);

struct HistoryRun {
  std::uint64_t run = 0;
  std::string href;   // the run report, relative to the study folder
  std::string label;  // the case's run name
};

struct StudyReportOptions {
  bool images = true;                 // PNG + SVG through gnuplot (skipped, with a warning, if absent)
  std::string gnuplot = "gnuplot";
  bool quiet = false;
  bool history_reports = true;        // write the run report of each kept time history, and link it
  std::size_t scatter_per_metric = 4;
};

// The page (exposed for the tests).
std::string render_study_html(const StudyData& s, const std::vector<HistoryRun>& history,
                              std::size_t scatter_per_metric);

// The run folders kept under DIR/history (history/runK, or history/runK/<name>
// when a case made several runs), by run index then name.
std::vector<std::pair<std::uint64_t, std::filesystem::path>> history_run_dirs(const std::filesystem::path& dir);

// Writes DIR/report.html, DIR/plots/{hist,scatter}_*.{png,svg} and the kept
// runs' own reports. Throws ReportError (nothing half-written is left).
ReportFiles write_study_report(const std::filesystem::path& dir, const StudyReportOptions& opt = {});

// Slug of a column name for a file name: [A-Za-z0-9._-] kept, the rest '_'.
std::string file_slug(const std::string& name);

}  // namespace arfds::report
