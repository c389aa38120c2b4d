#include "engine/host/recorder.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>

#include "engine/kernel/error.hpp"

#ifndef ARFDS_VERSION
#define ARFDS_VERSION "unknown"
#endif

namespace arfds {

namespace json {
namespace {
// Length of the well-formed UTF-8 sequence at s[i] (RFC 3629: no overlongs, no
// surrogates, at most U+10FFFF), or 0 when it is not one.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}
}  // namespace

// Bytes that are not UTF-8 become U+FFFD (one per byte), so the output is always valid
// JSON; NUL and the other control characters are \u escapes.
std::string quote(const std::string& s) {
  std::string o;
  o.reserve(s.size() + 2);
  o.push_back('"');
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      const std::size_t n = utf8_length(s, i);
      if (n == 0) {
        o += "\\ufffd";
      } else {
        o.append(s, i, n);
        i += n - 1;
      }
      continue;
    }
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\r': o += "\\r"; break;
      case '\t': o += "\\t"; break;
      default:
        if (c < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o.push_back(static_cast<char>(c));
        }
    }
  }
  o.push_back('"');
  return o;
}
std::string number(double v) { return std::isfinite(v) ? format_double(v) : "null"; }
}  // namespace json

// ---- AtomicFile -------------------------------------------------------------

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path)) {
  partial_ = final_;
  partial_ += ".partial";
  f_ = std::fopen(partial_.c_str(), "wb");
  if (!f_)
    throw RunError("cannot write '" + partial_.string() + "': " + std::strerror(errno));
}

AtomicFile& AtomicFile::operator=(AtomicFile&& o) noexcept {
  if (this != &o) {
    abandon();
    f_ = std::exchange(o.f_, nullptr);
    final_ = std::move(o.final_);
    partial_ = std::move(o.partial_);
  }
  return *this;
}

namespace {
thread_local OutputBudget* t_output_budget = nullptr;
}

void OutputBudget::charge(std::size_t n) {
  if (limit > 0 && (n > limit || used > limit - n)) throw RunError(output_limit_message(limit));
  used += n;
}

OutputBudget* current_output_budget() { return t_output_budget; }

std::string output_limit_message(std::uint64_t limit) {
  return "output limit of " + std::to_string(limit >> 20) + " MB reached (" + std::to_string(limit) +
         " bytes written into the output folder; raise it with --output-limit MB, 0 = none)";
}

OutputBudgetScope::OutputBudgetScope(OutputBudget* b) : prev_(t_output_budget) { t_output_budget = b; }
OutputBudgetScope::~OutputBudgetScope() { t_output_budget = prev_; }

void AtomicFile::write(const char* data, std::size_t n) {
  if (!f_) throw RunError("write to a closed output file '" + final_.string() + "'");
  if (t_output_budget) t_output_budget->charge(n);
  if (std::fwrite(data, 1, n, f_) != n)
    throw RunError("cannot write '" + partial_.string() + "': " + std::strerror(errno));
}

void AtomicFile::commit() {
  if (!f_) return;
  // A full disk shows at the flush or the close: either failing, the file is removed.
  bool ok = std::fflush(f_) == 0;
  int err = ok ? 0 : errno;
  if (std::fclose(f_) != 0 && ok) ok = false, err = errno;
  f_ = nullptr;
  std::error_code ec;
  if (ok) std::filesystem::rename(partial_, final_, ec);
  if (!ok || ec) {
    std::filesystem::remove(partial_, ec);
    throw RunError("cannot finish '" + final_.string() + "': " + (ok ? ec.message() : std::string(std::strerror(err))));
  }
}

void AtomicFile::abandon() {
  if (!f_) return;
  std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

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

// ---- Manifest -------------------------------------------------------------------

std::string platform_string() {
  utsname u{};
  if (uname(&u) != 0) return "unknown";
  std::string s = std::string(u.sysname) + " " + u.release + " " + u.machine;
#if defined(__clang__)
  s += ", clang " __clang_version__;
#elif defined(__GNUC__)
  s += ", gcc " __VERSION__;
#endif
  return s;
}

std::string utc_date_string() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

std::uint64_t fnv1a_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return 0;
  std::uint64_t h = 1469598103934665603ull;
  char buf[4096];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ull;
    }
  }
  return h;
}

void write_manifest(const std::filesystem::path& file, const Manifest& m) {
  using json::quote;
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(m.scenario_fnv1a));
  std::string s = "{\n";
  s += "  \"engine\": " + quote("arfds") + ",\n";
  s += "  \"engine_version\": " + quote(ARFDS_VERSION) + ",\n";
  s += "  \"date_utc\": " + quote(utc_date_string()) + ",\n";
  s += "  \"platform\": " + quote(platform_string()) + ",\n";
  s += "  \"scenario_file\": " + quote(m.scenario_file) + ",\n";
  s += "  \"scenario_fnv1a64\": " + quote(hash) + ",\n";
  s += "  \"diagram_file\": " + quote(m.diagram_file) + ",\n";
  s += "  \"diagram_name\": " + quote(m.diagram_name) + ",\n";
  s += "  \"run_name\": " + quote(m.run_name) + ",\n";
  s += "  \"options\": {";
  for (std::size_t i = 0; i < m.options.size(); ++i)
    s += std::string(i ? ", " : "") + quote(m.options[i].first) + ": " + m.options[i].second;
  s += "},\n";
  if (!m.plan.empty()) {
    s += "  \"plan\": {";
    for (std::size_t i = 0; i < m.plan.size(); ++i)
      s += std::string(i ? ", " : "") + quote(m.plan[i].first) + ": " + m.plan[i].second;
    s += "},\n";
  }
  s += "  \"recorded_signals\": [";
  for (std::size_t i = 0; i < m.recorded_signals.size(); ++i)
    s += std::string(i ? ", " : "") + quote(m.recorded_signals[i]);
  s += "],\n";
  if (!m.recorded_columns.empty() || !m.recorded_time_column.empty()) {
    s += "  \"recorded_columns\": [";
    for (std::size_t i = 0; i < m.recorded_columns.size(); ++i)
      s += std::string(i ? ", " : "") + quote(m.recorded_columns[i]);
    s += "],\n  \"recorded_time_column\": " + quote(m.recorded_time_column) + ",\n";
  }
  s += "  \"parameters\": [\n";
  for (std::size_t i = 0; i < m.params.size(); ++i) {
    const auto& p = m.params[i];
    s += "    {\"name\": " + quote(p.name) + ", \"value\": " + json::number(p.value) +
         ", \"unit\": " + quote(p.unit) + ", \"changed\": " + (p.changed ? "true" : "false") +
         ", \"meaning\": " + quote(p.meaning) + "}" + (i + 1 < m.params.size() ? ",\n" : "\n");
  }
  s += "  ]";
  if (!m.result_json.empty()) s += ",\n  \"result\": " + m.result_json;
  if (!m.fault.empty()) s += ",\n  \"fault\": " + quote(m.fault);
  if (!m.table_clamps_json.empty()) s += ",\n  \"table_clamps\": " + m.table_clamps_json;
  for (const auto& [k, v] : m.extra) s += ",\n  " + quote(k) + ": " + v;
  s += "\n}\n";
  AtomicFile f(file);
  f.write(s);
  f.commit();
}

}  // namespace arfds
