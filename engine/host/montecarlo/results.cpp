#include "engine/host/montecarlo/results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/kernel/error.hpp"
#include "engine/host/recorder.hpp"

namespace arfds::mc {

namespace fs = std::filesystem;

namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '\\') o += "\\\\";
    else if (c == '\t') o += "\\t";
    else if (c == '\n') o += "\\n";
    else if (c == '\r') o += "\\r";
    else o += c;
  }
  return o;
}

std::string unescape(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      const char c = s[++i];
      o += c == 't' ? '\t' : c == 'n' ? '\n' : c == 'r' ? '\r' : c;
    } else {
      o += s[i];
    }
  }
  return o;
}


std::string num(double v) { return std::isnan(v) ? "nan" : format_double(v); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

void write_file(const fs::path& p, const std::string& text) {
  AtomicFile f(p);
  f.write(text);
  f.commit();
}

}  // namespace

std::vector<std::string> split_tabs(const std::string& s) {
  std::vector<std::string> v;
  if (s.empty()) return v;
  std::size_t a = 0;
  for (;;) {
    const std::size_t b = s.find('\t', a);
    v.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return v;
}

std::string row_to_line(const Row& r) {
  std::string s = "R\t" + std::to_string(r.run) + "\t" + (r.ok ? "ok" : "fail") + "\t" + escape(r.reason) + "\t" +
                  std::to_string(r.values.size());
  for (double v : r.values) s += "\t" + num(v);
  return s + "\n";
}

bool line_to_row(const std::string& line, std::size_t ncols, std::uint64_t runs, Row& out) {
  const auto f = split_tabs(line);
  if (f.size() != 5 + ncols || f[0] != "R") return false;
  if (f[2] != "ok" && f[2] != "fail") return false;
  if (f[1].empty() || f[1].size() > 20 || f[1].find_first_not_of("0123456789") != std::string::npos) return false;
  char* end = nullptr;
  const unsigned long long run = std::strtoull(f[1].c_str(), &end, 10);
  if (*end || !(run < runs)) return false;
  if (f[4] != std::to_string(ncols)) return false;
  Row r;
  r.run = run;
  r.ok = f[2] == "ok";
  r.reason = unescape(f[3]);
  for (std::size_t i = 0; i < ncols; ++i) {
    const std::string& t = f[5 + i];
    if (t == "nan") {
      r.values.push_back(std::nan(""));
      continue;
    }
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end) return false;
    r.values.push_back(v);
  }
  out = std::move(r);
  return true;
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::open(const fs::path& file) {
  fs::create_directories(file.parent_path());
  // Cut a torn tail: a line that does not end in '\n' was not finished.
  std::error_code ec;
  if (fs::exists(file, ec)) {
    std::ifstream in(file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
    if (keep != text.size()) fs::resize_file(file, keep);
  }
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw RunError(file.string() + ": error: cannot open the study journal");
}

void Journal::append(const Row& r) {
  const std::string line = row_to_line(r);
  std::lock_guard<std::mutex> lock(m_);
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) throw RunError("cannot write the study journal");
    done += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd_) != 0) throw RunError("cannot sync the study journal");
}

std::map<std::uint64_t, Row> read_journals(const fs::path& dir, std::size_t ncols, std::uint64_t runs) {
  std::map<std::uint64_t, Row> rows;
  std::error_code ec;
  const fs::path jd = dir / "journal";
  if (!fs::is_directory(jd, ec)) return rows;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(jd))
    if (e.path().extension() == ".tsv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& p : files) {
    std::ifstream in(p, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t a = 0;
    for (;;) {
      const std::size_t b = text.find('\n', a);
      if (b == std::string::npos) break;  // a torn last line
      Row r;
      if (line_to_row(text.substr(a, b - a), ncols, runs, r)) rows.emplace(r.run, std::move(r));
      a = b + 1;
    }
  }
  return rows;
}

double percentile_sorted(const std::vector<double>& s, double p) {
  if (s.empty()) return std::nan("");
  const double h = p * static_cast<double>(s.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= s.size()) return s.back();
  return s[i] + (h - static_cast<double>(i)) * (s[i + 1] - s[i]);
}

Stats stats_of(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  Stats s;
  s.n = v.size();
  if (v.empty()) {
    s.mean = s.sd = s.min = s.p01 = s.p05 = s.p50 = s.p95 = s.p99 = s.max = std::nan("");
    return s;
  }
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  s.min = v.front();
  s.max = v.back();
  s.p01 = percentile_sorted(v, 0.01);
  s.p05 = percentile_sorted(v, 0.05);
  s.p50 = percentile_sorted(v, 0.50);
  s.p95 = percentile_sorted(v, 0.95);
  s.p99 = percentile_sorted(v, 0.99);
  return s;
}

Histogram histogram_of(const std::vector<double>& v) {
  Histogram h;
  const Stats s = stats_of(v);
  if (s.n == 0) return h;
  const int nb = s.max > s.min ? 20 : 1;
  h.count.assign(static_cast<std::size_t>(nb), 0);
  for (double x : v) {
    if (std::isnan(x)) continue;
    int b = nb == 1 ? 0 : static_cast<int>((x - s.min) / (s.max - s.min) * nb);
    h.count[static_cast<std::size_t>(std::clamp(b, 0, nb - 1))]++;
  }
  for (int b = 0; b <= nb; ++b) h.edges.push_back(b == nb ? s.max : s.min + (s.max - s.min) * b / nb);
  return h;
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<std::pair<double, double>> p;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) p.emplace_back(x[i], y[i]);
  if (p.size() < 3) return std::nan("");
  double mx = 0, my = 0;
  for (const auto& [a, b] : p) {
    mx += a;
    my += b;
  }
  mx /= static_cast<double>(p.size());
  my /= static_cast<double>(p.size());
  double sxy = 0, sxx = 0, syy = 0;
  for (const auto& [a, b] : p) {
    sxy += (a - mx) * (b - my);
    sxx += (a - mx) * (a - mx);
    syy += (b - my) * (b - my);
  }
  if (!(sxx > 0) || !(syy > 0)) return std::nan("");
  return std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
}

std::vector<std::string> split_units(const std::string& s, std::size_t n) {
  std::vector<std::string> v = split_tabs(s);
  if (v.empty() && n == 1) v.emplace_back();
  if (v.size() != n) v.clear();
  return v;
}

std::string Columns::unit(std::size_t c) const {
  if (c < inputs.size()) return c < input_units.size() ? input_units[c] : std::string();
  c -= inputs.size();
  return c < metric_units.size() ? metric_units[c] : std::string();
}

void write_results(const fs::path& dir, const Columns& cols, const std::vector<Row>& rows,
                   std::uint64_t runs_total, std::uint64_t seed) {
  std::vector<std::string> names = cols.inputs;
  names.insert(names.end(), cols.metrics.begin(), cols.metrics.end());
  const std::size_t ni = cols.inputs.size();

  // runs.csv: one row per run; also the data of every scatter plot (outcome against input).
  std::string csv = "run,status,reason";
  for (const auto& n : names) csv += "," + csv_field(n);
  csv += "\n";
  for (const auto& r : rows) {
    csv += std::to_string(r.run) + "," + (r.ok ? "ok" : "fail") + "," + csv_field(r.reason);
    for (double v : r.values) csv += "," + num(v);
    csv += "\n";
  }
  write_file(dir / "runs.csv", csv);

  std::string js = "{\"seed\": " + std::to_string(seed) + ", \"runs_total\": " + std::to_string(runs_total) +
                   ", \"inputs\": [";
  for (std::size_t i = 0; i < ni; ++i) js += (i ? ", " : "") + json::quote(cols.inputs[i]);
  js += "], \"metrics\": [";
  for (std::size_t i = 0; i < cols.metrics.size(); ++i) js += (i ? ", " : "") + json::quote(cols.metrics[i]);
  js += "], \"units\": {";
  for (std::size_t c = 0; c < names.size(); ++c) js += (c ? ", " : "") + json::quote(names[c]) + ": " + json::quote(cols.unit(c));
  js += "}, \"rows\": [\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    js += std::string(k ? ",\n" : "") + "  {\"run\": " + std::to_string(r.run) + ", \"status\": \"" +
          (r.ok ? "ok" : "fail") + "\", \"reason\": " + json::quote(r.reason) + ", \"inputs\": {";
    for (std::size_t i = 0; i < ni; ++i) js += (i ? ", " : "") + json::quote(names[i]) + ": " + json::number(r.values[i]);
    js += "}, \"metrics\": {";
    for (std::size_t i = ni; i < names.size(); ++i)
      js += (i > ni ? ", " : "") + json::quote(names[i]) + ": " + json::number(r.values[i]);
    js += "}}";
  }
  write_file(dir / "runs.json", js + "\n]}\n");

  // summary.json: inputs over every run, metrics over the successful runs.
  std::size_t failures = 0;
  std::map<std::string, std::size_t> reasons;
  for (const auto& r : rows)
    if (!r.ok) {
      ++failures;
      ++reasons[r.reason];
    }
  std::string sm = "{\"seed\": " + std::to_string(seed) + ", \"runs_total\": " + std::to_string(runs_total) +
                   ", \"rows\": " + std::to_string(rows.size()) +
                   ", \"complete\": " + (rows.size() == runs_total ? "true" : "false") +
                   ", \"failures\": " + std::to_string(failures) + ", \"failure_reasons\": {";
  bool first = true;
  for (const auto& [why, n] : reasons) {
    sm += std::string(first ? "" : ", ") + json::quote(why) + ": " + std::to_string(n);
    first = false;
  }
  sm += "},\n \"statistics\": {";
  std::string hist = "column,bin,lo,hi,count,unit\n";
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::vector<double> v;
    for (const auto& r : rows)
      if (c < ni || r.ok) v.push_back(r.values[c]);
    const Stats s = stats_of(v);
    sm += std::string(c ? ",\n  " : "\n  ") + json::quote(names[c]) + ": {\"over\": \"" +
           (c < ni ? "all" : "ok") + "\", \"unit\": " + json::quote(cols.unit(c)) + ", \"n\": " + std::to_string(s.n) + ", \"mean\": " + json::number(s.mean) +
          ", \"sd\": " + json::number(s.sd) + ", \"min\": " + json::number(s.min) + ", \"p01\": " +
          json::number(s.p01) + ", \"p05\": " + json::number(s.p05) + ", \"p50\": " + json::number(s.p50) +
          ", \"p95\": " + json::number(s.p95) + ", \"p99\": " + json::number(s.p99) + ", \"max\": " +
          json::number(s.max) + "}";
    const Histogram h = histogram_of(v);
    for (std::size_t b = 0; b < h.count.size(); ++b)
      hist += csv_field(names[c]) + "," + std::to_string(b) + "," + num(h.edges[b]) + "," + num(h.edges[b + 1]) + "," +
              std::to_string(h.count[b]) + "," + csv_field(cols.unit(c)) + "\n";
  }
  write_file(dir / "summary.json", sm + "\n}}\n");
  write_file(dir / "histograms.csv", hist);
}

}  // namespace arfds::mc
