// report.html: the page template (report/assets/report.html) with the dygraphs
// library, the page script and the runs' data (JSON) inlined.
#include "engine/recorder.hpp"
#include <charconv>
#include <cmath>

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
    return std::nullopt;
  });
}

}  // namespace arfds::report
