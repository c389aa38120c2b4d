#include "engine/host/recorder.hpp"

#include <algorithm>
#include <cmath>

#include "engine/kernel/error.hpp"

namespace arfds {

// ---- RecordSchedule ---------------------------------------------------------

bool RecordSchedule::due(double t, double h) const {
  if (!(often_s > 0.0)) return true;
  const double tol = std::min(0.0025, 0.25 * h);
  if (t <= cngrate_s + tol) return true;
  // Listing 006116: AMOD(T + .0025, OFTEN) - .005 <= 0.
  return std::fmod(t + tol, often_s) <= 2.0 * tol;
}

// ---- CsvRecorder --------------------------------------------------------------

void CsvRecorder::open(const std::filesystem::path& file, std::vector<Column> columns,
                       const std::string& time_header) {
  file_ = AtomicFile(file);
  n_ = columns.size();
  rows_ = 0;
  std::string h = time_header;
  for (const auto& c : columns) {
    h += ',';
    if (!c.header.empty()) {
      h += c.header;
      continue;
    }
    h += c.name;
    h += " [";
    h += c.unit.empty() ? "-" : c.unit;
    h += ']';
  }
  h += '\n';
  file_.write(h);
  line_.reserve(25 * (n_ + 1));  // "%.17g" is 24 characters at most, plus "," or "\n"
}

void CsvRecorder::row(double t, const double* v) {
  line_.clear();
  append_double(line_, t);
  for (std::size_t i = 0; i < n_; ++i) {
    line_.push_back(',');
    append_double(line_, v[i]);
  }
  line_.push_back('\n');
  file_.write(line_);
  ++rows_;
  last_t_ = t;
}

// ---- EventLog -----------------------------------------------------------------

void EventLog::add(double t, const std::string& kind, const std::string& text,
                   const std::vector<std::pair<std::string, double>>& values) {
  std::string s = "{\"t\":" + json::number(t) + ",\"kind\":" + json::quote(kind) +
                  ",\"text\":" + json::quote(text) + ",\"values\":{";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) s += ',';
    s += json::quote(values[i].first) + ":" + json::number(values[i].second);
  }
  s += "}}\n";
  file_.write(s);
  ++count_;
}

}  // namespace arfds
