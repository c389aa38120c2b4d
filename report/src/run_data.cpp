#include "report/src/run_data.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <cstring>
#include <algorithm>
#include <cstdio>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "engine/kernel/input_file.hpp"
#include "report/src/json_lite.hpp"

namespace fs = std::filesystem;

namespace arfds::report {

const char* event_class_name(EventClass c) {
  switch (c) {
    case EventClass::Phase: return "phase";
    case EventClass::Rcs: return "rcs";
    case EventClass::Interface: return "interface";
    case EventClass::Other: break;
  }
  return "other";
}

const Channel* RunData::channel(const std::string& n) const {
  for (const auto& c : step_channels)
    if (c.name == n) return &c;
  return print_channel(n);
}

const Channel* RunData::print_channel(const std::string& n) const {
  for (const auto& c : channels)
    if (c.name == n) return &c;
  return nullptr;
}

bool RunData::every_step(const Channel* c) const {
  return c && !step_channels.empty() && c >= &step_channels.front() && c <= &step_channels.back();
}

const std::vector<double>& RunData::time_of(const Channel* c) const { return every_step(c) ? step_t_s : t_s; }

std::string interval_text(const std::vector<double>& t) {
  if (t.size() < 2) return "one sample";
  struct Run {
    double dt, t_end;
  };
  std::vector<Run> runs;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double dt = t[i] - t[i - 1];
    if (!runs.empty() && std::abs(dt - runs.back().dt) <= 1e-6 * std::max(dt, runs.back().dt)) {
      runs.back().t_end = t[i];
      continue;
    }
    // A single short interval at the end (the stop, interpolated between steps) is not a new rate.
    if (i + 1 == t.size() && !runs.empty() && dt < runs.back().dt) {
      runs.back().t_end = t[i];
      continue;
    }
    runs.push_back({dt, t[i]});
  }
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return std::string(b);
  };
  if (runs.size() > 3) return "irregular (" + std::to_string(t.size()) + " samples)";
  std::string o;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    o += (i ? ", then every " : "every ") + num(runs[i].dt) + " s";
    if (i + 1 < runs.size()) o += " to t = " + num(runs[i].t_end) + " s";
  }
  return o;
}

Layout layout_for(const std::vector<RunData>& runs) {
  if (runs.empty()) return {};
  const RunData& r = runs.front();
  if (r.has_layout) return r.layout;
  Layout l;
  for (const auto& c : r.step_channels) l.strip.push_back({c.name, c.name});
  for (const auto& c : r.channels)
    if (!r.channel(c.name) || r.print_channel(c.name) == r.channel(c.name)) l.strip.push_back({c.name, c.name});
  return l;
}

EventClass classify_event(const std::string& kind, const std::string& text) {
  auto starts = [&](const char* p) { return text.rfind(p, 0) == 0; };
  if (kind == "stop" || starts("LDISO 11")) return EventClass::Interface;
  if (starts("guidance phase")) return EventClass::Phase;
  if (starts("RCS ")) return EventClass::Rcs;
  return EventClass::Other;
}

namespace {

[[noreturn]] void fail(const fs::path& file, long line, const std::string& msg) {
  throw ReportError(file.string() + ":" + std::to_string(line) + ": " + msg);
}

// The whole file in one read (a stringstream copy of the 10 MB every-step record
// was most of the report's time).
bool read_file(const fs::path& p, std::string& out) {
  std::ifstream in(p, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff n = in.tellg();
  if (n < 0) return false;
  out.resize(static_cast<std::size_t>(n));
  in.seekg(0);
  return static_cast<bool>(in.read(out.data(), n)) || n == 0;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> v;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      v.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  v.push_back(cur);
  return v;
}

// "name [unit]" -> name, unit ("" when there are no brackets).
void split_header(const std::string& h, std::string& name, std::string& unit) {
  const auto open = h.rfind(" [");
  if (open != std::string::npos && !h.empty() && h.back() == ']') {
    name = h.substr(0, open);
    unit = h.substr(open + 2, h.size() - open - 3);
  } else {
    name = h;
    unit.clear();
  }
}

bool parse_number(const std::string& s, double& v) {
  if (s == "nan" || s == "-nan") {
    v = std::nan("");
    return true;
  }
  if (s == "inf" || s == "-inf") {
    v = s[0] == '-' ? -INFINITY : INFINITY;
    return true;
  }
  const char* b = s.data();
  const char* e = b + s.size();
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e && b != e;
}

void load_csv(const fs::path& file, RunData& run) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ReportError(file.string() + ": error: cannot read the run's time history");
  std::string line;
  if (!std::getline(in, line)) fail(file, 1, "empty file: no header line");
  const auto head = split_csv(line);
  std::string n0, u0;
  split_header(head[0], n0, u0);
  // The recorder writes time first: `t [s]`, or the name a scenario chose with
  // run:record{time_column = ...} (the NESC check cases' `time`, in seconds).
  if (n0 != "t" && n0 != "time")
    fail(file, 1, "the first column is '" + head[0] + "', expected 't [s]' or 'time'");
  std::set<std::string> seen;
  for (std::size_t i = 1; i < head.size(); ++i) {
    Channel c;
    split_header(head[i], c.name, c.unit);
    if (c.name.empty()) fail(file, 1, "column " + std::to_string(i + 1) + " has no name");
    if (!seen.insert(c.name).second) fail(file, 1, "column '" + c.name + "' appears twice");
    run.channels.push_back(std::move(c));
  }
  long lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const auto cells = split_csv(line);
    if (cells.size() != head.size())
      fail(file, lineno, std::to_string(cells.size()) + " values, the header has " + std::to_string(head.size()));
    double v;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (!parse_number(cells[i], v))
        fail(file, lineno, "'" + cells[i] + "' in column " + std::to_string(i + 1) + " is not a number");
      if (i == 0) run.t_s.push_back(v);
      else run.channels[i - 1].v.push_back(v);
    }
  }
  for (auto& c : run.channels) c.s = Samples::of(c.v);
}

void load_events(const fs::path& file, RunData& run) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    run.notes.push_back("no events.jsonl: no event markers");
    return;
  }
  std::string line;
  long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    Json j;
    try {
      j = parse_json(line);
    } catch (const JsonError& e) {
      fail(file, lineno, "column " + std::to_string(e.col) + ": " + e.what());
    }
    const Json* t = j.find("t");
    if (!t || t->kind != Json::Number) fail(file, lineno, "event without a number 't'");
    Event ev;
    ev.t_s = t->num;
    ev.kind = j.get_string("kind");
    ev.text = j.get_string("text");
    ev.cls = classify_event(ev.kind, ev.text);
    run.events.push_back(std::move(ev));
  }
}

std::string value_text(const Json& v) {
  switch (v.kind) {
    case Json::Null: return "null";
    case Json::Bool: return v.b ? "true" : "false";
    case Json::Number: {
      char buf[32];
      auto r = std::to_chars(buf, buf + sizeof buf, v.num);
      return std::string(buf, r.ptr);
    }
    case Json::String: return v.str;
    default: return v.kind == Json::Array ? "[...]" : "{...}";
  }
}

void load_manifest(const fs::path& file, RunData& run) {
  std::string text;
  if (!read_file(file, text)) {
    run.notes.push_back("no manifest.json: run name from the folder, no parameters");
    return;
  }
  Json m;
  try {
    m = parse_json(text);
  } catch (const JsonError& e) {
    fail(file, e.line, "column " + std::to_string(e.col) + ": " + e.what());
  }
  if (m.kind != Json::Object) fail(file, 1, "the manifest is not a JSON object");
  const std::string name = m.get_string("run_name");
  if (!name.empty()) run.name = name;
  run.scenario_file = m.get_string("scenario_file");
  if (const Json* o = m.find("options"); o && o->kind == Json::Object)
    for (const auto& [k, v] : o->obj) run.options.emplace_back(k, value_text(v));
  if (const Json* rep = m.find("report"); rep && rep->kind == Json::Object) {
    run.has_layout = true;
    if (const Json* st = rep->find("strip"); st && st->kind == Json::Array)
      for (const auto& c : st->arr) run.layout.strip.push_back({c.get_string("signal"), c.get_string("label")});
    if (const Json* xy = rep->find("xy"); xy && xy->kind == Json::Array)
      for (const auto& p : xy->arr) {
        Panel pn;
        pn.id = p.get_string("id");
        pn.title = p.get_string("title");
        pn.x = p.get_string("x");
        pn.x_label = pn.x == "t" ? "time" : pn.x;
        if (const Json* ys = p.find("ys"); ys && ys->kind == Json::Array)
          for (const auto& y : ys->arr)
            if (y.kind == Json::String) pn.ys.push_back(y.str);
        if (pn.ys.empty() || pn.x.empty() || pn.id.empty()) fail(file, 1, "report panel '" + pn.id + "' needs an id, x and ys");
        pn.y_label = pn.ys.size() == 1 ? pn.ys[0] : "";  // several: the legend names them, the axis has the unit
        if (const Json* pt = p.find("point"); pt && pt->kind == Json::Object) {
          pn.has_point = true;
          pn.point_x = pt->get_number("x", 0.0);
          pn.point_y = pt->get_number("y", 0.0);
          pn.point_label = pt->get_string("label");
        }
        run.layout.panels.push_back(std::move(pn));
      }
  }
  if (const Json* sr = m.find("step_record"); sr && sr->kind == Json::Object) {
    const Json* sigs = sr->find("signals");
    const Json* units = sr->find("units");
    if (!sigs || sigs->kind != Json::Array || !units || units->kind != Json::Array || units->arr.size() != sigs->arr.size())
      fail(file, 1, "step_record needs signals and units, one per signal");
    for (std::size_t i = 0; i < sigs->arr.size(); ++i) {
      Channel c;
      c.name = sigs->arr[i].str;
      c.unit = units->arr[i].str;
      run.step_channels.push_back(std::move(c));
    }
  }
  if (const Json* ps = m.find("parameters"); ps && ps->kind == Json::Array)
    for (const auto& p : ps->arr) {
      RunParam rp;
      rp.name = p.get_string("name");
      rp.unit = p.get_string("unit");
      rp.value = p.get_number("value", std::nan(""));
      const Json* c = p.find("changed");
      rp.changed = c && c->kind == Json::Bool && c->b;
      if (!rp.name.empty()) run.params.push_back(std::move(rp));
    }
}

std::string param_text(const RunParam& p) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, p.value);
  return p.name + " = " + std::string(buf, r.ptr) + (p.unit.empty() || p.unit == "-" || p.unit == "1" ? "" : " " + p.unit);
}

// steps.f64: rows of doubles, t then one per step channel (engine/host/scenario_run.hpp),
// mapped rather than read (no copy of the whole file) and split into columns.
void load_steps(const fs::path& file, RunData& run) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ReportError(file.string() + ": error: cannot read the every-step record");
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    throw ReportError(file.string() + ": error: cannot read the every-step record");
  }
  const std::size_t size = static_cast<std::size_t>(st.st_size);
  const std::size_t w = run.step_channels.size() + 1;
  if (size % (w * sizeof(double)) != 0) {
    ::close(fd);
    fail(file, 1, std::to_string(size) + " bytes is not a whole number of rows of " + std::to_string(w) +
                      " doubles (the manifest's step_record)");
  }
  const std::size_t n = size / (w * sizeof(double));
  run.step_t_s.resize(n);
  if (n == 0) {
    ::close(fd);
    return;
  }
  void* m = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (m == MAP_FAILED) throw ReportError(file.string() + ": error: cannot map the every-step record");
  run.step_map = std::shared_ptr<const void>(m, [size](const void* q) { ::munmap(const_cast<void*>(q), size); });
  const double* rows = static_cast<const double*>(m);
  for (std::size_t i = 0; i < n; ++i) run.step_t_s[i] = rows[i * w];
  for (std::size_t k = 0; k < run.step_channels.size(); ++k) run.step_channels[k].s = {rows + k + 1, n, w};
}

}  // namespace

RunData load_run(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ReportError(dir.string() + ": error: not a run folder");
  // The run's files as a run writes them: regular files. A FIFO there was read for ever and
  // /dev/zero (a link to it) until memory ran out; an empty folder made an empty report.
  bool any = false;
  for (const char* f : {"manifest.json", "steps.f64", "record.csv", "events.jsonl"}) {
    const fs::path p = dir / f;
    if (!fs::exists(p, ec)) continue;
    if (const std::string what = input_file_problem(p.string()); !what.empty())
      throw ReportError(p.string() + ": error: " + what);
    any = true;
  }
  if (!any)
    throw ReportError(dir.string() + ": error: not a run folder (no manifest.json, record.csv, steps.f64 or events.jsonl)");
  RunData run;
  run.dir = dir;
  run.name = fs::absolute(dir).lexically_normal().filename().string();
  if (run.name.empty()) run.name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  load_manifest(dir / "manifest.json", run);
  if (!run.step_channels.empty()) load_steps(dir / "steps.f64", run);
  // A run that recorded nothing (a regression case keeps only its metrics) has no record.csv:
  // its report has the summary and the events, and no charts.
  if (fs::exists(dir / "record.csv")) load_csv(dir / "record.csv", run);
  load_events(dir / "events.jsonl", run);
  // Only drawings this program wrote: an <svg> element, nothing that could run a script.
  auto drawing = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream text;
    text << f.rdbuf();
    const std::string svg = text.str();
    return svg.rfind("<svg", 0) == 0 && svg.find("<script") == std::string::npos ? svg : std::string();
  };
  if (fs::is_regular_file(dir / "margins.svg", ec)) {
    run.margins_svg = drawing(dir / "margins.svg");
    std::vector<fs::path> bode;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("bode_", 0) == 0 && e.path().extension() == ".svg") bode.push_back(e.path());
    }
    std::sort(bode.begin(), bode.end());
    for (const auto& p : bode)
      if (auto svg = drawing(p); !svg.empty()) run.bode_svgs.push_back(std::move(svg));
  }
  return run;
}

std::vector<std::string> run_labels(const std::vector<RunData>& runs) {
  std::vector<std::string> labels;
  std::map<std::string, int> name_count;
  for (const auto& r : runs) ++name_count[r.name];
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunData& r = runs[i];
    std::vector<std::string> what;
    if (runs.size() == 1) {
      for (const auto& p : r.params)
        if (p.changed) what.push_back(param_text(p));
    } else {
      // What differs from the other runs: an option or a parameter whose value
      // is not the same in every run (or missing from one).
      for (const auto& [k, v] : r.options) {
        bool same = true;
        for (const auto& o : runs) {
          bool found = false;
          for (const auto& [k2, v2] : o.options)
            if (k2 == k) found = (v2 == v);
          same = same && found;
        }
        if (!same) what.push_back(k + " = " + v);
      }
      for (const auto& p : r.params) {
        bool same = true;
        for (const auto& o : runs) {
          bool found = false;
          for (const auto& q : o.params)
            if (q.name == p.name) found = (q.value == p.value || (std::isnan(q.value) && std::isnan(p.value)));
          same = same && found;
        }
        if (!same) what.push_back(param_text(p));
      }
    }
    std::string l = r.name;
    if (name_count[r.name] > 1) l += " [" + r.dir.string() + "]";
    if (!what.empty()) {
      l += " (";
      for (std::size_t k = 0; k < what.size(); ++k) l += (k ? ", " : "") + what[k];
      l += ")";
    }
    labels.push_back(l);
  }
  return labels;
}

}  // namespace arfds::report
