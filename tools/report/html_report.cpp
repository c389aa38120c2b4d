// report.html: the page template (report/report.html) with the dygraphs
// library, the page script and the runs' data (JSON) inlined.
#include "engine/recorder.hpp"
#include <charconv>
#include <cmath>

#include "tools/report/assets.hpp"
#include "tools/report/report.hpp"

namespace arfds::report {

namespace {

// JSON text safe inside <script>: the recorder's JSON quoting, with <, > and & also
// escaped so "</" and "<!--" cannot close or open anything.
void put_string(std::string& o, const std::string& s) {
  for (char c : json::quote(s)) {
    switch (c) {
      case '<': o += "\\u003c"; break;
      case '>': o += "\\u003e"; break;
      case '&': o += "\\u0026"; break;
      default: o += c;
    }
  }
}

// Shortest text that reads back as the same double; null for NaN and infinities.
void put_number(std::string& o, double v) {
  if (!std::isfinite(v)) {
    o += "null";
    return;
  }
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  o.append(buf, r.ptr);
}

void put_numbers(std::string& o, const std::vector<double>& v) {
  o += '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) o += ',';
    put_number(o, v[i]);
  }
  o += ']';
}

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

std::string data_json(const std::vector<RunData>& runs, const Layout& layout) {
  std::string o = "{\"layout\":{\"strip\":[";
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
    o += "]}";
  }
  o += "],\"runway\":{\"lat\":";
  put_number(o, layout.runway_lat_deg);
  o += ",\"lon\":";
  put_number(o, layout.runway_lon_deg);
  o += "}},\"runs\":[";
  const auto labels = run_labels(runs);
  const auto signals = layout.signals();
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
      o += ",\"v\":";
      put_numbers(o, c->v);
      o += '}';
    }
    o += "},\"missing\":[" + missing + "],\"events\":[";
    first = true;
    for (const auto& e : r.events) {
      if (!first) o += ',';
      first = false;
      o += "{\"t\":";
      put_number(o, e.t_s);
      o += ",\"cls\":";
      put_string(o, event_class_name(e.cls));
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

// A script without its source-map comment (the map is not shipped).
std::string script(std::string_view js) {
  std::string s(js);
  const auto p = s.rfind("//# sourceMappingURL=");
  if (p != std::string::npos) s.erase(p, s.find('\n', p) == std::string::npos ? std::string::npos : s.find('\n', p) - p);
  return s;
}

std::string html_text(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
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
  if (tpl.empty()) throw ReportError("arfds plot: error: arfds was built without report/report.html");
  std::string title = "arfds run report: ";
  for (std::size_t i = 0; i < runs.size(); ++i) title += (i ? " vs " : "") + runs[i].name;

  std::string out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t a = tpl.find("@@", pos);
    if (a == std::string_view::npos) break;
    const std::size_t b = tpl.find("@@", a + 2);
    if (b == std::string_view::npos) break;
    out.append(tpl.substr(pos, a - pos));
    const std::string_view key = tpl.substr(a + 2, b - a - 2);
    if (key == "TITLE") out += html_text(title);
    else if (key == "DYGRAPH_CSS") out += asset("dygraph.css");
    else if (key == "REPORT_CSS") out += asset("report.css");
    else if (key == "DYGRAPH_JS") out += script(dyg);
    else if (key == "SYNC_JS") out += script(sync);
    else if (key == "REPORT_JS") out += asset("report.js");
    else if (key == "DATA") out += data_json(runs, layout);
    else throw ReportError("report/report.html: unknown placeholder @@" + std::string(key) + "@@");
    pos = b + 2;
  }
  out.append(tpl.substr(pos));
  return out;
}

}  // namespace arfds::report
