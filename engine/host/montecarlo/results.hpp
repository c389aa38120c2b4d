// The rows of a dispersion study and the files made from them.
//
// Journal (DIR/journal/<tag>.tsv): one line per finished run, appended and
// fdatasync'd as the run finishes, so an interrupted study resumes without
// redoing finished runs. A torn last line (the process was killed mid-write)
// is cut off when the journal is opened again, and ignored when read.
//   R <tab> run <tab> ok|fail <tab> reason <tab> n <tab> v1 ... vn
// (values %.17g, "nan" for a metric the run did not produce).
//
// Result files (all written atomically; identical for the same study however
// it was spread over threads, ranks or shards): runs.csv, runs.json,
// summary.json, histograms.csv.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace arfds::mc {

struct Row {
  std::uint64_t run = 0;
  bool ok = false;
  std::string reason;          // the stop reason, or why the run failed
  std::vector<double> values;  // inputs, then metrics (the study's columns)
};

// The tab-separated fields of a line (no fields for an empty one): journal lines and
// study.columns.
std::vector<std::string> split_tabs(const std::string& s);
// A units line of study.columns for n columns (a line of n-1 tabs; "" alone is one
// empty unit when n is 1); empty when its field count is not n.
std::vector<std::string> split_units(const std::string& s, std::size_t n);
std::string row_to_line(const Row& r);  // one journal line, with its '\n'
// Parse one journal line (without '\n'); false for a torn or foreign line, and for one
// whose run index is not one of the study's 0 .. runs-1 (an edited "-1" or 999 was a row).
bool line_to_row(const std::string& line, std::size_t ncols, std::uint64_t runs, Row& out);

class Journal {
 public:
  Journal() = default;
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  ~Journal();
  void open(const std::filesystem::path& file);  // creates, or cuts a torn tail
  void append(const Row& r);                     // thread-safe; durable on return
 private:
  int fd_ = -1;
  std::mutex m_;
};

// Every row in DIR/journal/*.tsv, by run index (the first of duplicates).
std::map<std::uint64_t, Row> read_journals(const std::filesystem::path& dir, std::size_t ncols, std::uint64_t runs);

struct Columns {
  std::vector<std::string> inputs, metrics;
  // The unit of each column ("" when it has none: a count, a flag), from the
  // parameter or signal it is taken from; empty vectors when unknown.
  std::vector<std::string> input_units, metric_units;
  std::size_t size() const { return inputs.size() + metrics.size(); }
  std::string unit(std::size_t c) const;  // column c (inputs, then metrics)
};

// runs.csv, runs.json, summary.json, histograms.csv in `dir` from `rows`
// (units, where known, in runs.json, summary.json and histograms.csv)
// (sorted by run); `runs_total` is the study size N.
void write_results(const std::filesystem::path& dir, const Columns& cols, const std::vector<Row>& rows,
                   std::uint64_t runs_total, std::uint64_t seed);

// Summary statistics of a sample (NaNs left out): percentiles by linear
// interpolation between order statistics (Hyndman-Fan type 7), sd with n-1.
struct Stats {
  std::size_t n = 0;
  double mean = 0, sd = 0, min = 0, p01 = 0, p05 = 0, p50 = 0, p95 = 0, p99 = 0, max = 0;
};
Stats stats_of(std::vector<double> v);
double percentile_sorted(const std::vector<double>& sorted, double p);  // p in [0, 1]

// The histograms of histograms.csv and the study report: 20 equal bins over
// [min, max] of the sample (NaNs left out), the last bin closed; one bin for a
// constant sample, none for an empty one.
struct Histogram {
  std::vector<double> edges;         // bins + 1 edges, edges.front() = min, edges.back() = max
  std::vector<std::size_t> count;    // per bin
};
Histogram histogram_of(const std::vector<double>& v);

// Pearson's correlation coefficient over the pairs where both are finite
// (two-pass: means, then sums of products); NaN for fewer than 3 pairs or a
// constant side.
double pearson(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace arfds::mc
