// Run output files: the CSV time history of chosen signals and the event log (JSON lines),
// with the schedule on which rows are due. Rows stream to disk through AtomicFile
// (output_file.hpp), so memory stays flat however long the run and an error never leaves a
// half-written file. The manifest is manifest.hpp, JSON text json_text.hpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

// The recorder's parts, included here for the files that use the recorder as a whole.
#include "engine/host/json_text.hpp"
#include "engine/host/manifest.hpp"
#include "engine/host/output_file.hpp"
#include "engine/kernel/format_double.hpp"

namespace arfds {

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

}  // namespace arfds
