// report.html: the page template (report/assets/report.html) with the dygraphs
// library, the page script and the runs' data (JSON) inlined.
#include "engine/host/recorder.hpp"
#include <charconv>
#include <cmath>
#include <algorithm>

#include "report/src/assets.hpp"
#include "report/src/html_util.hpp"
#include "report/src/report.hpp"

namespace arfds::report {

namespace {

// Jet counts as steps from the RCS events ("RCS rolp 2 jets"): the exact
// on/off times, where the recorded columns have only every OFTEN sample.
void put_jets(std::string& o, const RunData& r) {
  static const char* jets[] = {"rolp", "roln", "pitp", "pitn", "yawp", "yawn"};
  o += '{';
  bool first = true;
  for (const char* j : jets) {
    const std::string prefix = std::string("RCS ") + j + " ";
    std::string pts;
    for (const auto& e : r.events) {
      if (e.cls != EventClass::Rcs || e.text.rfind(prefix, 0) != 0) continue;
      int n = 0;
      const char* b = e.text.data() + prefix.size();
      if (std::from_chars(b, e.text.data() + e.text.size(), n).ec != std::errc()) continue;
      if (!pts.empty()) pts += ',';
      pts += '[';
      put_number(pts, e.t_s);
      pts += ',' + std::to_string(n) + ']';
    }
    if (pts.empty()) continue;
    if (!first) o += ',';
    first = false;
    put_string(o, std::string("autopilot.") + j);
    o += ":[" + pts + ']';
  }
  o += '}';
}

// Every-step data for a time chart, at most about 2 * kBuckets points: the first and
// last rows and, in each bucket of rows, the rows of its minimum and its maximum, so
// that every peak is drawn (what a strip-chart pen would show).
constexpr std::size_t kBuckets = 700;
void envelope(const std::vector<double>& t, const Samples& v, std::vector<double>& et,
              std::vector<double>& ev) {
  et.clear();
  ev.clear();
  const std::size_t n = std::min(t.size(), v.size());
  if (n <= 2 * kBuckets) {
    et.assign(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
    for (std::size_t i = 0; i < n; ++i) ev.push_back(v[i]);
    return;
  }
  const std::size_t b = (n + kBuckets - 1) / kBuckets;
  std::size_t last = n;  // last index emitted
  auto emit = [&](std::size_t i) {
    if (i == last) return;
    et.push_back(t[i]);
    ev.push_back(v[i]);
    last = i;
  };
  emit(0);
  for (std::size_t a = 0; a < n; a += b) {
    const std::size_t e = std::min(n, a + b);
    std::size_t lo = a, hi = a;
    for (std::size_t i = a; i < e; ++i) {
      if (v[i] < v[lo]) lo = i;
      if (v[i] > v[hi]) hi = i;
    }
    emit(std::min(lo, hi));
    emit(std::max(lo, hi));
  }
  emit(n - 1);
}

// Every-step rows for the cross-plots: every k-th row and the last, at most about kRows.
constexpr std::size_t kRows = 2000;
std::vector<std::size_t> stride_rows(std::size_t n) {
  std::vector<std::size_t> rows;
  const std::size_t k = n <= kRows ? 1 : (n + kRows - 1) / kRows;
  for (std::size_t i = 0; i < n; i += k) rows.push_back(i);
  if (n && rows.back() != n - 1) rows.push_back(n - 1);
  return rows;
}

void put_picked(std::string& o, const Samples& v, const std::vector<std::size_t>& rows) {
  o += '[';
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i) o += ',';
    put_number(o, v[rows[i]]);
  }
  o += ']';
}

std::string data_json(const std::vector<RunData>& runs, const Layout& layout) {
  std::string o;
  o.reserve(2u << 20);
  o += "{\"layout\":{\"strip\":[";
  for (std::size_t i = 0; i < layout.strip.size(); ++i) {
    o += i ? ",{\"sig\":" : "{\"sig\":";
    put_string(o, layout.strip[i].signal);
    o += ",\"label\":";
    put_string(o, layout.strip[i].label);
    o += '}';
  }
  o += "],\"panels\":[";
  for (std::size_t i = 0; i < layout.panels.size(); ++i) {
    const Panel& p = layout.panels[i];
    o += i ? ",{\"id\":" : "{\"id\":";
    put_string(o, p.id);
    o += ",\"title\":";
    put_string(o, p.title);
    o += ",\"x\":";
    put_string(o, p.x);
    o += ",\"x_label\":";
    put_string(o, p.x_label);
    o += ",\"y_label\":";
    put_string(o, p.y_label);
    o += ",\"ys\":[";
    for (std::size_t k = 0; k < p.ys.size(); ++k) {
      if (k) o += ',';
      put_string(o, p.ys[k]);
    }
    o += ']';
    if (p.has_point) {
      o += ",\"point\":{\"x\":";
      put_number(o, p.point_x);
      o += ",\"y\":";
      put_number(o, p.point_y);
      o += ",\"label\":";
      put_string(o, p.point_label);
      o += '}';
    }
    o += '}';
  }
  o += "]},\"runs\":[";
  const auto labels = run_labels(runs);
  const auto signals = layout.signals();
  std::vector<std::string> cross_signals;  // x and ys of the panels not against time
  for (const auto& p : layout.panels)
    if (p.x != "t") {
      cross_signals.push_back(p.x);
      cross_signals.insert(cross_signals.end(), p.ys.begin(), p.ys.end());
    }
  std::vector<double> et, ev;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunData& r = runs[i];
    o += i ? ",{\"label\":" : "{\"label\":";
    put_string(o, labels[i]);
    o += ",\"name\":";
    put_string(o, r.name);
    o += ",\"dir\":";
    put_string(o, r.dir.string());
    o += ",\"scenario\":";
    put_string(o, r.scenario_file);
    o += ",\"notes\":[";
    for (std::size_t k = 0; k < r.notes.size(); ++k) {
      if (k) o += ',';
      put_string(o, r.notes[k]);
    }
    o += "],\"t\":";
    put_numbers(o, r.t_s);
    const std::string print_interval = interval_text(r.t_s);
    std::string step_interval = interval_text(r.step_t_s);  // "every 0.04 s" -> "0.04 s"
    if (step_interval.rfind("every ", 0) == 0) step_interval.erase(0, 6);
    o += ",\"cols\":{";
    std::string missing;
    bool first = true;
    for (const auto& s : signals) {
      const Channel* c = r.channel(s);
      if (!c) {
        if (!missing.empty()) missing += ',';
        put_string(missing, s);
        continue;
      }
      if (!first) o += ',';
      first = false;
      put_string(o, s);
      o += ":{\"unit\":";
      put_string(o, c->unit);
      const bool step = r.every_step(c);
      o += ",\"every_step\":";
      o += step ? "true" : "false";
      o += ",\"interval\":";
      put_string(o, step ? "every step (" + step_interval + ")" : "print list (" + print_interval + ")");
      if (step) {
        envelope(r.step_t_s, c->s, et, ev);
        o += ",\"t\":";
        put_numbers(o, et);
        o += ",\"v\":";
        put_numbers(o, ev);
      } else {
        o += ",\"v\":";
        put_numbers(o, c->v);
      }
      o += '}';
    }
    // Cross-plots of every-step signals: the same rows for x and y.
    o += "},\"xy\":{";
    const auto rows = stride_rows(r.step_t_s.size());
    o += "\"t\":";
    put_picked(o, Samples::of(r.step_t_s), rows);
    o += ",\"cols\":{";
    first = true;
    for (const auto& s : cross_signals) {
      const Channel* c = r.channel(s);
      if (!r.every_step(c)) continue;
      if (!first) o += ',';
      first = false;
      put_string(o, s);
      o += ':';
      put_picked(o, c->s, rows);
    }
    // Peaks of the strip channels, from every sample recorded (every step when it was).
    o += "}},\"peaks\":[";
    first = true;
    for (const auto& ch : layout.strip) {
      const Channel* c = r.channel(ch.signal);
      if (!c || c->s.empty()) continue;
      const auto& t = r.time_of(c);
      const Samples& v = c->s;
      std::size_t lo = 0, hi = 0;
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (v[k] < v[lo]) lo = k;
        if (v[k] > v[hi]) hi = k;
      }
      if (!first) o += ',';
      first = false;
      o += "{\"sig\":";
      put_string(o, ch.signal);
      o += ",\"min\":";
      put_number(o, v[lo]);
      o += ",\"t_min\":";
      put_number(o, t[lo]);
      o += ",\"max\":";
      put_number(o, v[hi]);
      o += ",\"t_max\":";
      put_number(o, t[hi]);
      o += ",\"samples\":" + std::to_string(v.size()) + '}';
    }
    o += "],\"missing\":[" + missing + "],\"events\":[";
    first = true;
    for (const auto& e : r.events) {
      if (!first) o += ',';
      first = false;
      o += "{\"t\":";
      put_number(o, e.t_s);
      o += ",\"cls\":";
      put_string(o, event_class_name(e.cls));
      o += ",\"kind\":";
      put_string(o, e.kind);
      o += ",\"text\":";
      put_string(o, e.text);
      o += '}';
    }
    o += "],\"jets\":";
    put_jets(o, r);
    o += '}';
  }
  o += "]}";
  return o;
}

}  // namespace

std::string render_html(const std::vector<RunData>& runs, const Layout& layout) {
  const std::string_view tpl = asset("report.html");
  const std::string_view dyg = asset("dygraph.min.js");
  const std::string_view sync = asset("synchronizer.js");
  if (dyg.empty() || sync.empty())
    throw ReportError(
        "arfds plot: error: arfds was built without the dygraphs charting library "
        "(Debian package libjs-dygraphs): install it and rebuild");
  if (tpl.empty()) throw ReportError("arfds plot: error: arfds was built without report/assets/report.html");
  std::string title = "arfds run report: ";
  for (std::size_t i = 0; i < runs.size(); ++i) title += (i ? " vs " : "") + runs[i].name;

  return fill_template(tpl, "report/assets/report.html", [&](std::string_view key) -> std::optional<std::string> {
    if (key == "TITLE") return html_text(title);
    if (key == "DYGRAPH_CSS") return std::string(asset("dygraph.css"));
    if (key == "REPORT_CSS") return std::string(asset("report.css"));
    if (key == "DYGRAPH_JS") return script_text(dyg);
    if (key == "SYNC_JS") return script_text(sync);
    if (key == "REPORT_JS") return std::string(asset("report.js"));
    if (key == "DATA") return data_json(runs, layout);
    if (key == "MARGINS") {  // run:report{margins}: each run's margins.svg
      std::string o;
      for (const auto& r : runs)
        if (!r.margins_svg.empty())
        {
          o += "<h2 id=\"margins\">Loop margins: " + html_text(r.name) + "</h2>\n<figure class=\"margins\">" + r.margins_svg + "</figure>\n";
          for (const auto& b : r.bode_svgs) o += "<figure class=\"bode\">" + b + "</figure>\n";
        }
      return o;
    }
    return std::nullopt;
  });
}

}  // namespace arfds::report
