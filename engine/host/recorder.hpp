// Run output files: the CSV time history of chosen signals, the event log
// (JSON lines) and the run manifest (JSON). Every file is written to a
// temporary name beside its final name and renamed into place by commit(), so
// an error never leaves a half-written file; rows stream to disk, so memory
// stays flat however long the run.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>
#include "engine/kernel/format_double.hpp"

namespace arfds {

namespace json {
// A JSON string literal (with quotes) for UTF-8 text.
std::string quote(const std::string& s);
// A JSON number: %.17g (round-trips a double); non-finite values become null.
std::string number(double v);
}  // namespace json

// format_double, append_double: engine/kernel/format_double.hpp (included above).

// Bytes a script (or one Monte Carlo case) may write into its output folder, counted by
// every AtomicFile::write and the sandbox's io writes on the thread that set it
// (OutputBudgetScope). Past the limit the write throws RunError(output_limit_message).
struct OutputBudget {
  std::uint64_t limit = 0;  // 0 = none
  std::uint64_t used = 0;
  void charge(std::size_t n);  // throws RunError past the limit
};
OutputBudget* current_output_budget();
std::string output_limit_message(std::uint64_t limit);
class OutputBudgetScope {
 public:
  explicit OutputBudgetScope(OutputBudget* b);
  ~OutputBudgetScope();
  OutputBudgetScope(const OutputBudgetScope&) = delete;
  OutputBudgetScope& operator=(const OutputBudgetScope&) = delete;

 private:
  OutputBudget* prev_;
};

// A file written under `<final>.partial` and renamed to `<final>` by commit().
// Destroyed without commit(), it removes the partial file.
class AtomicFile {
 public:
  AtomicFile() = default;
  explicit AtomicFile(std::filesystem::path final_path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& o) noexcept { *this = std::move(o); }
  AtomicFile& operator=(AtomicFile&& o) noexcept;
  ~AtomicFile() { abandon(); }

  bool is_open() const { return f_ != nullptr; }
  void write(const char* data, std::size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  void commit();   // flush, close, rename into place; throws RunError on I/O failure
  void abandon();  // close and remove the partial file
  const std::filesystem::path& path() const { return final_; }

 private:
  std::FILE* f_ = nullptr;
  std::filesystem::path final_, partial_;
};

// When a row is due: the listing's RECORD test (006113-006124): every step
// while T <= CNGRATE, then when T is within `tol` of a multiple of OFTEN
// (the listing's AMOD(T+.0025,OFTEN) <= .005 with h >= .005 s; the tolerance
// here is min(0.0025 s, h/4) so that it also holds for short steps).
// often_s <= 0 records every step.
struct RecordSchedule {
  double cngrate_s = 0.0;
  double often_s = 0.0;
  bool due(double t_s, double h_s) const;
};

// The CSV time history. Header: `t [s],name [unit],...`; one row per due
// step, doubles as %.17g. A column with a `header` has that text as its
// header instead (an alias, written verbatim: e.g. another tool's column
// names), and `time_header` replaces `t [s]`.
class CsvRecorder {
 public:
  struct Column {
    std::string name, unit;
    std::string header;  // "" = `name [unit]`
  };
  void open(const std::filesystem::path& file, std::vector<Column> columns,
            const std::string& time_header = "t [s]");
  bool is_open() const { return file_.is_open(); }
  void row(double t_s, const double* values);  // values.size() == columns
  void commit() { file_.commit(); }
  void abandon() { file_.abandon(); }
  std::int64_t rows() const { return rows_; }
  double last_time() const { return last_t_; }

 private:
  AtomicFile file_;
  std::size_t n_ = 0;
  std::int64_t rows_ = 0;
  double last_t_ = 0.0;
  std::string line_;  // reused row buffer: no allocation once grown
};

// The event log: one JSON object per line,
//   {"t": 12.5, "kind": "override", "text": "...", "values": {"name": v}}
class EventLog {
 public:
  void open(const std::filesystem::path& file) { file_ = AtomicFile(file); }
  bool is_open() const { return file_.is_open(); }
  void add(double t_s, const std::string& kind, const std::string& text,
           const std::vector<std::pair<std::string, double>>& values = {});
  void commit() { file_.commit(); }
  void abandon() { file_.abandon(); }
  std::int64_t count() const { return count_; }

 private:
  AtomicFile file_;
  std::int64_t count_ = 0;
};

// What a run was made from, to reproduce it.
struct Manifest {
  std::string scenario_file;
  std::uint64_t scenario_fnv1a = 0;  // FNV-1a 64 of the scenario file's bytes (0 = none)
  std::string diagram_file;
  std::string diagram_name;
  std::string run_name;
  struct Param {
    std::string name;
    double value;
    std::string unit, meaning;
    bool changed;  // differs from the diagram's default
  };
  std::vector<Param> params;
  std::vector<std::pair<std::string, std::string>> options;  // run options, as JSON values
  // The pass plan the run flew (Simulation::PlanStats), as JSON values; empty = not written.
  std::vector<std::pair<std::string, std::string>> plan;
  std::vector<std::string> recorded_signals;
  std::vector<std::string> recorded_columns;  // record{columns=}: CSV headers ("" = none given)
  std::string recorded_time_column;           // record{time_column=} ("" = none given)
  std::string result_json;  // the run's result, a JSON object ("" = none)
  std::string fault;        // the NumericalFault that stopped the run ("" = none)
  std::string table_clamps_json;  // a JSON array of Findings ("" = none found)
  // More top-level members, each "key": JSON value (e.g. "step_record", "report").
  std::vector<std::pair<std::string, std::string>> extra;
};
// Writes `manifest.json` atomically; adds engine version, UTC date, platform.
void write_manifest(const std::filesystem::path& file, const Manifest& m);
std::string platform_string();
std::string utc_date_string();
std::uint64_t fnv1a_file(const std::filesystem::path& file);

}  // namespace arfds
