#include "engine/host/manifest.hpp"

#include <sys/utsname.h>

#include <ctime>
#include <fstream>

#include "engine/host/json_text.hpp"
#include "engine/host/output_file.hpp"
#include "engine/kernel/error.hpp"

#ifndef ARFDS_VERSION
#define ARFDS_VERSION "unknown"
#endif

namespace arfds {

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
