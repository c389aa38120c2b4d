#include "report/src/study_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "engine/host/montecarlo/results.hpp"
#include "engine/host/recorder.hpp"
#include "report/src/assets.hpp"
#include "report/src/html_util.hpp"
#include "report/src/images.hpp"
#include "report/src/json_lite.hpp"

namespace fs = std::filesystem;

namespace arfds::report {

namespace {

std::string slurp(const fs::path& p, bool& ok) {
  std::ifstream in(p, std::ios::binary);
  ok = static_cast<bool>(in);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}


// RFC 4180 records (a quoted field may hold commas, quotes and newlines), each
// with the line it starts on.
struct Record {
  int line = 0;
  std::vector<std::string> f;
};

std::vector<Record> csv_records(const std::string& text, const std::string& file) {
  std::vector<Record> out;
  Record r;
  std::string field;
  bool q = false, any = false;
  int line = 1;
  r.line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (q) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        q = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      q = true;
      any = true;
    } else if (c == ',') {
      r.f.push_back(std::move(field));
      field.clear();
      any = true;
    } else if (c == '\n') {
      r.f.push_back(std::move(field));
      field.clear();
      out.push_back(std::move(r));
      r = Record{};
      r.line = ++line;
      any = false;
    } else if (c != '\r') {
      field += c;
      any = true;
    }
  }
  if (q) throw ReportError(file + ":" + std::to_string(r.line) + ": error: unterminated quoted field");
  if (any) {
    r.f.push_back(std::move(field));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

std::vector<double> StudyData::ok_values(std::size_t col) const {
  std::vector<double> v;
  for (std::size_t i = 0; i < run.size(); ++i)
    if (ok[i]) v.push_back(cols[col][i]);
  return v;
}

std::string StudyData::unit(std::size_t col) const {
  if (col < inputs.size()) return col < input_units.size() ? input_units[col] : std::string();
  col -= inputs.size();
  return col < metric_units.size() ? metric_units[col] : std::string();
}

std::string StudyData::label(std::size_t col) const {
  const std::string& n = col < inputs.size() ? inputs[col] : metrics[col - inputs.size()];
  const std::string u = unit(col);
  return u.empty() || u == "-" ? n : n + " [" + u + "]";  // "-": the model's "no unit"
}

std::optional<std::pair<double, std::size_t>> constant_value(const std::vector<double>& v) {
  std::size_t n = 0;
  double first = 0.0;
  for (double x : v) {
    if (std::isnan(x)) continue;
    if (n == 0) first = x;
    else if (!(x == first)) return std::nullopt;
    ++n;
  }
  if (n == 0) return std::nullopt;
  return std::make_pair(first, n);
}

std::string constant_text(double value, const std::string& unit, std::size_t runs) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", value);
  return std::string("= ") + b + (unit.empty() || unit == "-" ? "" : " " + unit) + " in " + (runs == 1 ? "the " : "all ") +
         std::to_string(runs) + " successful run" + (runs == 1 ? "" : "s");
}

std::string file_slug(const std::string& name) {
  std::string s;
  for (char c : name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return s.empty() ? "_" : s;
}

StudyData load_study(const fs::path& dir) {
  StudyData s;
  s.dir = dir;
  bool ok = false;
  const fs::path colf = dir / "study.columns", csvf = dir / "runs.csv";
  const std::string ct = slurp(colf, ok);
  if (!ok) throw ReportError(colf.string() + ": error: not a Monte Carlo study folder (no study.columns)");
  {
    std::istringstream in(ct);
    std::string l1, l2, l3;
    if (!std::getline(in, l1) || !std::getline(in, l2) || !std::getline(in, l3))
      throw ReportError(colf.string() + ":1: error: expected 3 lines (seed, runs; inputs; metrics)");
    const auto f = mc::split_tabs(l1);
    if (f.size() != 2) throw ReportError(colf.string() + ":1: error: expected seed <tab> runs");
    s.seed = std::strtoull(f[0].c_str(), nullptr, 10);
    s.runs_total = std::strtoull(f[1].c_str(), nullptr, 10);
    s.inputs = mc::split_tabs(l2);
    s.metrics = mc::split_tabs(l3);
    std::string l4, l5;  // units (absent in folders written before units were kept)
    if (std::getline(in, l4) && std::getline(in, l5)) {
      s.input_units = mc::split_units(l4, s.inputs.size());
      s.metric_units = mc::split_units(l5, s.metrics.size());
      if (s.input_units.size() != s.inputs.size())
        throw ReportError(colf.string() + ":4: error: " + std::to_string(s.inputs.size()) + " input units expected");
      if (s.metric_units.size() != s.metrics.size())
        throw ReportError(colf.string() + ":5: error: " + std::to_string(s.metrics.size()) + " metric units expected");
    }
  }
  const std::string sj = slurp(dir / "study.json", ok);
  if (ok) {
    try {
      s.scenario = parse_json(sj).get_string("scenario");
    } catch (const JsonError& e) {
      throw ReportError((dir / "study.json").string() + ":" + std::to_string(e.line) + ":" + std::to_string(e.col) +
                        ": error: " + e.what());
    }
  }
  const std::string text = slurp(csvf, ok);
  if (!ok) throw ReportError(csvf.string() + ": error: cannot read (the study has no results yet)");
  const auto recs = csv_records(text, csvf.string());
  if (recs.empty()) throw ReportError(csvf.string() + ":1: error: empty file");
  std::vector<std::string> want{"run", "status", "reason"};
  want.insert(want.end(), s.inputs.begin(), s.inputs.end());
  want.insert(want.end(), s.metrics.begin(), s.metrics.end());
  if (recs[0].f != want)
    throw ReportError(csvf.string() + ":1: error: the header does not match study.columns");
  s.cols.assign(s.ncols(), {});
  for (std::size_t i = 1; i < recs.size(); ++i) {
    const Record& r = recs[i];
    const std::string where = csvf.string() + ":" + std::to_string(r.line) + ": error: ";
    if (r.f.size() != want.size())
      throw ReportError(where + std::to_string(r.f.size()) + " fields, the header has " + std::to_string(want.size()));
    char* end = nullptr;
    const unsigned long long k = std::strtoull(r.f[0].c_str(), &end, 10);
    if (r.f[0].empty() || *end) throw ReportError(where + "bad run index '" + r.f[0] + "'");
    if (r.f[1] != "ok" && r.f[1] != "fail") throw ReportError(where + "status must be ok or fail, not '" + r.f[1] + "'");
    s.run.push_back(k);
    s.ok.push_back(r.f[1] == "ok");
    s.reason.push_back(r.f[2]);
    for (std::size_t c = 0; c < s.ncols(); ++c) {
      const std::string& t = r.f[3 + c];
      double v = std::nan("");
      if (t != "nan") {
        v = std::strtod(t.c_str(), &end);
        if (t.empty() || *end) throw ReportError(where + "column '" + want[3 + c] + "': bad number '" + t + "'");
      }
      s.cols[c].push_back(v);
    }
  }
  return s;
}

std::vector<std::vector<double>> study_correlations(const StudyData& s) {
  std::vector<std::vector<double>> r(s.metrics.size(), std::vector<double>(s.inputs.size(), std::nan("")));
  std::vector<std::vector<double>> in_ok;
  for (std::size_t i = 0; i < s.inputs.size(); ++i) in_ok.push_back(s.ok_values(i));
  for (std::size_t m = 0; m < s.metrics.size(); ++m) {
    const auto y = s.ok_values(s.inputs.size() + m);
    for (std::size_t i = 0; i < s.inputs.size(); ++i) r[m][i] = mc::pearson(in_ok[i], y);
  }
  return r;
}

std::vector<ScatterPick> scatter_picks(const StudyData& s, const std::vector<std::vector<double>>& r,
                                       std::size_t per_metric) {
  std::vector<ScatterPick> out;
  for (std::size_t m = 0; m < s.metrics.size(); ++m) {
    std::vector<std::size_t> idx(s.inputs.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    auto key = [&](std::size_t i) { return std::isnan(r[m][i]) ? -1.0 : std::fabs(r[m][i]); };
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return key(a) > key(b); });
    for (std::size_t k = 0; k < idx.size() && k < per_metric; ++k)
      if (!std::isnan(r[m][idx[k]])) out.push_back({m, idx[k], r[m][idx[k]]});
  }
  return out;
}

std::vector<std::pair<std::uint64_t, fs::path>> history_run_dirs(const fs::path& dir) {
  std::vector<std::pair<std::uint64_t, fs::path>> out;
  std::error_code ec;
  const fs::path h = dir / "history";
  if (!fs::is_directory(h, ec)) return out;
  for (const auto& e : fs::directory_iterator(h, ec)) {
    const std::string n = e.path().filename().string();
    if (!e.is_directory() || n.rfind("run", 0) != 0 || n.size() < 4) continue;
    char* end = nullptr;
    const unsigned long long k = std::strtoull(n.c_str() + 3, &end, 10);
    if (*end) continue;
    if (fs::exists(e.path() / "record.csv", ec)) {
      out.emplace_back(k, e.path());
      continue;
    }
    for (const auto& sub : fs::directory_iterator(e.path(), ec))
      if (sub.is_directory() && fs::exists(sub.path() / "record.csv", ec)) out.emplace_back(k, sub.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

void put_stats(std::string& o, const mc::Stats& st, bool over_all) {
  o += "{\"over\":";
  o += over_all ? "\"all\"" : "\"ok\"";
  o += ",\"n\":" + std::to_string(st.n);
  const std::pair<const char*, double> f[] = {{"mean", st.mean}, {"sd", st.sd},   {"min", st.min},
                                              {"p01", st.p01},   {"p05", st.p05}, {"p50", st.p50},
                                              {"p95", st.p95},   {"p99", st.p99}, {"max", st.max}};
  for (const auto& [k, v] : f) {
    o += ",\"";
    o += k;
    o += "\":";
    put_number(o, v);
  }
  o += '}';
}

std::string study_json(const StudyData& s, const std::vector<HistoryRun>& history, std::size_t per_metric) {
  const auto corr = study_correlations(s);
  const auto picks = scatter_picks(s, corr, per_metric);
  std::string o = "{\"study\":{\"scenario\":";
  put_string(o, s.scenario);
  o += ",\"seed\":" + std::to_string(s.seed) + ",\"runs_total\":" + std::to_string(s.runs_total) +
       ",\"rows\":" + std::to_string(s.run.size()) + "},\"inputs\":[";
  for (std::size_t i = 0; i < s.inputs.size(); ++i) {
    if (i) o += ',';
    put_string(o, s.inputs[i]);
  }
  o += "],\"metrics\":[";
  for (std::size_t i = 0; i < s.metrics.size(); ++i) {
    if (i) o += ',';
    put_string(o, s.metrics[i]);
  }
  o += "],\"run\":[";
  for (std::size_t i = 0; i < s.run.size(); ++i) o += (i ? "," : "") + std::to_string(s.run[i]);
  o += "],\"ok\":[";
  for (std::size_t i = 0; i < s.run.size(); ++i) o += std::string(i ? "," : "") + (s.ok[i] ? "1" : "0");
  // Failures: each failed run's reason, and the count by reason.
  std::map<std::string, std::size_t> reasons;
  o += "],\"failed\":[";
  bool first = true;
  for (std::size_t i = 0; i < s.run.size(); ++i) {
    if (s.ok[i]) continue;
    ++reasons[s.reason[i]];
    o += first ? "{\"run\":" : ",{\"run\":";
    first = false;
    o += std::to_string(s.run[i]) + ",\"reason\":";
    put_string(o, s.reason[i]);
    o += '}';
  }
  o += "],\"failure_reasons\":[";
  first = true;
  for (const auto& [why, n] : reasons) {
    o += first ? "[" : ",[";
    first = false;
    put_string(o, why);
    o += "," + std::to_string(n) + "]";
  }
  o += "],\"cols\":{";
  std::vector<std::string> names = s.inputs;
  names.insert(names.end(), s.metrics.begin(), s.metrics.end());
  std::string units = ",\"units\":{";
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c) units += ',';
    put_string(units, names[c]);
    units += ':';
    put_string(units, s.unit(c));
  }
  units += '}';
  // Metrics with one value over every successful run: stated, not drawn.
  std::string constants = ",\"constants\":{";
  bool first_const = true;
  for (std::size_t m = 0; m < s.metrics.size(); ++m) {
    const auto cv = constant_value(s.ok_values(s.inputs.size() + m));
    if (!cv) continue;
    if (!first_const) constants += ',';
    first_const = false;
    put_string(constants, s.metrics[m]);
    constants += ":{\"value\":";
    put_number(constants, cv->first);
    constants += ",\"runs\":" + std::to_string(cv->second) + ",\"text\":";
    put_string(constants, constant_text(cv->first, s.unit(s.inputs.size() + m), cv->second));
    constants += '}';
  }
  constants += '}';
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c) o += ',';
    put_string(o, names[c]);
    o += ':';
    put_numbers(o, s.cols[c]);
  }
  // Statistics as in summary.json: inputs over every run, metrics over the successful ones.
  o += "},\"stats\":{";
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c) o += ',';
    put_string(o, names[c]);
    o += ':';
    const bool input = c < s.inputs.size();
    put_stats(o, mc::stats_of(input ? s.cols[c] : s.ok_values(c)), input);
  }
  o += "},\"histograms\":{";
  for (std::size_t m = 0; m < s.metrics.size(); ++m) {
    const mc::Histogram h = mc::histogram_of(s.ok_values(s.inputs.size() + m));
    if (m) o += ',';
    put_string(o, s.metrics[m]);
    o += ":{\"edges\":";
    put_numbers(o, h.edges);
    o += ",\"count\":[";
    for (std::size_t b = 0; b < h.count.size(); ++b) o += (b ? "," : "") + std::to_string(h.count[b]);
    o += "]}";
  }
  o += "},\"corr\":{";
  for (std::size_t m = 0; m < s.metrics.size(); ++m) {
    if (m) o += ',';
    put_string(o, s.metrics[m]);
    o += ':';
    put_numbers(o, corr[m]);
  }
  o += "},\"scatter\":{\"per_metric\":" + std::to_string(per_metric) +
       ",\"all\":" + (s.inputs.size() <= per_metric ? "true" : "false") + ",\"plots\":[";
  for (std::size_t k = 0; k < picks.size(); ++k) {
    o += k ? ",{\"x\":" : "{\"x\":";
    put_string(o, s.inputs[picks[k].input]);
    o += ",\"y\":";
    put_string(o, s.metrics[picks[k].metric]);
    o += ",\"r\":";
    put_number(o, picks[k].r);
    o += '}';
  }
  o += "]}" + units + constants + ",\"history\":[";
  for (std::size_t k = 0; k < history.size(); ++k) {
    o += k ? ",{\"run\":" : "{\"run\":";
    o += std::to_string(history[k].run) + ",\"href\":";
    put_string(o, history[k].href);
    o += ",\"label\":";
    put_string(o, history[k].label);
    o += '}';
  }
  o += "]}";
  return o;
}

}  // namespace

std::string render_study_html(const StudyData& s, const std::vector<HistoryRun>& history, std::size_t per_metric) {
  const std::string_view tpl = asset("study.html");
  const std::string_view dyg = asset("dygraph.min.js");
  if (dyg.empty())
    throw ReportError(
        "arfds montecarlo: error: arfds was built without the dygraphs charting library "
        "(Debian package libjs-dygraphs): install it and rebuild");
  if (tpl.empty()) throw ReportError("arfds montecarlo: error: arfds was built without report/assets/study.html");
  const std::string title =
      "arfds dispersion study: " + (s.scenario.empty() ? s.dir.filename().string() : fs::path(s.scenario).filename().string()) +
      " (" + std::to_string(s.run.size()) + " runs, seed " + std::to_string(s.seed) + ")";
  return fill_template(tpl, "report/assets/study.html", [&](std::string_view key) -> std::optional<std::string> {
    if (key == "TITLE") return html_text(title);
    if (key == "DYGRAPH_CSS") return std::string(asset("dygraph.css"));
    if (key == "REPORT_CSS") return std::string(asset("report.css"));
    if (key == "STUDY_CSS") return std::string(asset("study.css"));
    if (key == "DYGRAPH_JS") return script_text(dyg);
    if (key == "STUDY_JS") return std::string(asset("study.js"));
    if (key == "DATA") return study_json(s, history, per_metric);
    return std::nullopt;
  });
}

namespace {

std::string num(double v) { return gnuplot_number(v); }

std::string gq(const std::string& s) { return gnuplot_quote(s); }

std::string r_text(double r) {
  if (std::isnan(r)) return "r undefined";
  char b[32];
  std::snprintf(b, sizeof b, "r = %+.3f", r);
  return b;
}

// Unique file stems for the metrics (hist_<slug>, scatter_<slug>).
std::vector<std::string> metric_stems(const StudyData& s) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (std::size_t m = 0; m < s.metrics.size(); ++m) {
    std::string st = file_slug(s.metrics[m]);
    if (!seen.insert(st).second) {
      st += "_" + std::to_string(m);
      seen.insert(st);
    }
    out.push_back(st);
  }
  return out;
}

// The study's gnuplot images: plots/hist_<metric>.{png,svg}, one histogram of
// each metric over the successful runs, and plots/scatter_<metric>.{png,svg},
// the metric against its most correlated inputs side by side (failed runs red).
std::vector<fs::path> write_study_images(const StudyData& s, std::size_t per_metric, const fs::path& out_dir,
                                         const std::string& gnuplot, bool& missing) {
  missing = false;
  const ImageStaging staging(out_dir);
  const fs::path& tmp = staging.path();
  // One data file: run, ok (1/0), then every column (NaN where absent).
  const fs::path data = tmp / "runs.dat";
  {
    std::ofstream o(data, std::ios::binary);
    for (std::size_t i = 0; i < s.run.size(); ++i) {
      o << s.run[i] << ' ' << (s.ok[i] ? 1 : 0);
      for (std::size_t c = 0; c < s.ncols(); ++c) o << ' ' << num(s.cols[c][i]);
      o << '\n';
    }
    if (!o) throw ReportError(data.string() + ": error: cannot write plot data");
  }
  const auto stems = metric_stems(s);
  const auto corr = study_correlations(s);
  const auto picks = scatter_picks(s, corr, per_metric);
  std::size_t nfail = 0;
  for (bool k : s.ok) nfail += k ? 0 : 1;
  std::ostringstream g;
  g << "# arfds montecarlo: gnuplot script for the study report images\n"
       "set encoding utf8\nset datafile missing 'NaN'\nset grid lc rgb '#dddddd'\nset key top right font ',8' opaque\n";
  std::vector<std::string> made;
  auto term = [&](int k, int w, int h, const std::string& stem) {
    g << gnuplot_terminal(k, w, h, tmp / (stem + "." + gnuplot_extension(k)));
    if (k == 0) made.push_back(stem);
  };
  for (std::size_t m = 0; m < s.metrics.size(); ++m) {
    const mc::Histogram h = mc::histogram_of(s.ok_values(s.inputs.size() + m));
    const fs::path hf = tmp / ("hist" + std::to_string(m) + ".dat");
    {
      std::ofstream o(hf, std::ios::binary);
      for (std::size_t b = 0; b < h.count.size(); ++b) o << num(h.edges[b]) << ' ' << num(h.edges[b + 1]) << ' ' << h.count[b] << '\n';
    }
    std::size_t n = 0;
    for (auto c : h.count) n += c;
    for (int k = 0; k < 2; ++k) {
      term(k, 640, 420, "hist_" + stems[m]);
      const std::size_t col = s.inputs.size() + m;
      g << "set title " << gq(s.metrics[m] + ": " + std::to_string(n) + " successful runs" +
                              (nfail ? " (" + std::to_string(nfail) + " failed, not counted)" : ""))
        << "\nset xlabel " << gq(s.label(col)) << "\nset ylabel 'runs'\nset yrange [0:*]\nset style fill solid 0.6 border rgb '#1f4e9c'\n";
      const auto cv = constant_value(s.ok_values(col));
      if (h.count.empty() || cv) {
        // No histogram of nothing, nor of one value: the text says it.
        const std::string text = cv ? s.metrics[m] + " " + constant_text(cv->first, s.unit(col), cv->second)
                                    : std::string("no successful run");
        g << "set label 99 " << gq(text) << " at graph 0.5, graph 0.5 center\nunset xtics\nunset ytics\n"
          << "plot [0:1][0:1] NaN notitle\nunset label 99\nset xtics\nset ytics\n";
      } else {
        g << "plot " << gq(hf.string()) << " using (($1+$2)/2):3:($2-$1) with boxes lc rgb '#1f4e9c' notitle\n";
      }
      g << "set autoscale y\nunset title\n";
    }
  }
  // Scatter plots, one image per metric with its picks in a row.
  for (std::size_t m = 0; m < s.metrics.size(); ++m) {
    std::vector<ScatterPick> mine;
    for (const auto& p : picks)
      if (p.metric == m) mine.push_back(p);
    if (mine.empty()) continue;
    const int ycol = static_cast<int>(3 + s.inputs.size() + m);
    std::size_t no_value = 0;  // failed runs without this metric
    for (std::size_t i = 0; i < s.run.size(); ++i) no_value += !s.ok[i] && std::isnan(s.metric(m)[i]);
    for (int k = 0; k < 2; ++k) {
      term(k, 360 * static_cast<int>(mine.size()) + 40, 380, "scatter_" + stems[m]);
      g << "set multiplot layout 1," << mine.size() << " title "
        << gq(s.metrics[m] + " against its most correlated inputs" +
              (no_value ? " (" + std::to_string(no_value) + " failed runs without a value not drawn)" : ""))
        << "\n";
      for (const auto& p : mine) {
        const int xcol = static_cast<int>(3 + p.input);
        g << "set title " << gq(s.inputs[p.input] + " (" + r_text(p.r) + ")") << "\nset xlabel " << gq(s.label(p.input))
          << "\nset ylabel " << gq(s.label(s.inputs.size() + m)) << "\n";
        g << "plot " << gq(data.string()) << " using " << xcol << ":(column(2) == 1 ? column(" << ycol
          << ") : 1/0) with points pt 7 ps 0.45 lc rgb '#1f4e9c' " << (nfail ? "title 'ok'" : "notitle");
        if (nfail)
          g << ", '' using " << xcol << ":(column(2) == 0 ? column(" << ycol
            << ") : 1/0) with points pt 2 ps 0.9 lw 1.5 lc rgb '#d62728' title 'failed'";
        g << "\n";
      }
      g << "unset multiplot\nunset title\n";
    }
  }
  g << "unset output\n";
  const fs::path script = tmp / "study.gp", log = tmp / "gnuplot.log";
  {
    std::ofstream o(script, std::ios::binary);
    o << g.str();
    if (!o) throw ReportError(script.string() + ": error: cannot write the gnuplot script");
  }
  run_gnuplot(gnuplot, script, log, missing);
  if (missing) return {};
  // The new images replace the folder's old ones (a metric may have gone).
  const fs::path fresh = out_dir.string() + ".new";
  std::error_code ec;
  fs::remove_all(fresh, ec);
  fs::create_directories(fresh);
  std::vector<fs::path> out;
  for (const auto& st : made)
    for (const char* ext : {".png", ".svg"}) {
      const fs::path from = tmp / (st + ext);
      if (!fs::exists(from)) throw ReportError("arfds montecarlo: error: gnuplot did not write " + from.filename().string());
      fs::rename(from, fresh / (st + ext));
      out.push_back(out_dir / (st + ext));
    }
  fs::remove_all(out_dir, ec);
  fs::rename(fresh, out_dir);
  return out;
}

}  // namespace

ReportFiles write_study_report(const fs::path& dir, const StudyReportOptions& opt) {
  const StudyData s = load_study(dir);
  ReportFiles files;
  // The kept time histories: each run's own report, linked from the study's.
  std::vector<HistoryRun> history;
  if (opt.history_reports) {
    for (const auto& [k, d] : history_run_dirs(dir)) {
      ReportOptions ro;
      ro.images = opt.images;
      ro.gnuplot = opt.gnuplot;
      ro.quiet = true;
      try {
        const ReportFiles rf = write_report({d}, ro);
        for (const auto& w : rf.warnings) files.warnings.push_back(w);
        history.push_back({k, fs::relative(rf.html, dir).generic_string(), d.filename().string()});
      } catch (const std::exception& e) {
        files.warnings.push_back(std::string("arfds montecarlo: warning: no report for ") + d.string() + ": " + e.what());
      }
    }
  }
  const std::string html = render_study_html(s, history, opt.scatter_per_metric);
  if (opt.images) {
    bool missing = false;
    files.images = write_study_images(s, opt.scatter_per_metric, dir / "plots", opt.gnuplot, missing);
    if (missing)
      files.warnings.push_back("arfds montecarlo: warning: " + opt.gnuplot +
                               " not found (Debian package gnuplot-nox): PNG/SVG images not written");
  }
  files.html = dir / "report.html";
  write_page(files.html, html);
  // Warnings once each (every kept run would repeat a missing gnuplot).
  std::set<std::string> said;
  for (const auto& w : files.warnings)
    if (said.insert(w).second) std::cerr << w << "\n";
  if (!opt.quiet) {
    std::printf("report: %s\n", files.html.c_str());
    if (!files.images.empty())
      std::printf("images: %s/{hist,scatter}_*.png and .svg (%zu files)\n", (dir / "plots").c_str(), files.images.size());
  }
  return files;
}

}  // namespace arfds::report
