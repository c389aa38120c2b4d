// One run's output files read back for the report: record.csv (`t [s]`, then
// `name [unit]` columns), events.jsonl and manifest.json (docs/scenarios.md).
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "report/src/layout.hpp"

namespace arfds::report {

// A bad or unreadable run file: the message starts `file:line: `.
struct ReportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A channel's samples: contiguous (record.csv's values), or every stride-th double of
// the mapped steps.f64 (no copy of the every-step record).
struct Samples {
  const double* p = nullptr;
  std::size_t n = 0, stride = 1;
  std::size_t size() const { return n; }
  bool empty() const { return n == 0; }
  double operator[](std::size_t i) const { return p[i * stride]; }
  static Samples of(const std::vector<double>& v) { return {v.data(), v.size(), 1}; }
};

struct Channel {
  std::string name, unit;
  std::vector<double> v;  // record.csv's values, one per row (empty for an every-step channel)
  Samples s;              // the samples, whichever file they are in
};

// What an event is to the report: a marker class decided from the event log.
enum class EventClass { Phase, Rcs, Interface, Other };
const char* event_class_name(EventClass c);

struct Event {
  double t_s = 0.0;
  std::string kind, text;
  EventClass cls = EventClass::Other;
};

struct RunParam {
  std::string name, unit;
  double value = 0.0;
  bool changed = false;  // differs from the diagram's default
};

struct RunData {
  std::filesystem::path dir;
  RunData() = default;
  RunData(const RunData&) = delete;  // time_of() compares addresses in step_channels
  RunData& operator=(const RunData&) = delete;
  RunData(RunData&&) = default;
  RunData& operator=(RunData&&) = default;
  std::string name;            // the manifest's run_name, else the folder name
  std::string scenario_file;   // from the manifest ("" = none)
  std::vector<double> t_s;     // record.csv's time column (the print list's schedule)
  std::vector<Channel> channels;
  // steps.f64: the signals recorded at every step (the manifest's "step_record").
  std::vector<double> step_t_s;
  std::vector<Channel> step_channels;
  std::shared_ptr<const void> step_map;  // the mapped steps.f64 the step channels' samples point into
  // The scenario's run:report{strip, xy} from the manifest's "report" (false = none).
  bool has_layout = false;
  Layout layout;
  std::vector<Event> events;
  std::vector<RunParam> params;
  std::vector<std::pair<std::string, std::string>> options;  // name, value as text
  std::vector<std::string> notes;  // files missing (events, manifest), said in the report
  // margins.svg (run:report{margins}, docs/linear.md): loop margins along the run, shown inline.
  std::string margins_svg;
  std::vector<std::string> bode_svgs;  // bode_*.svg beside it (run:report{margins = {bode_at}}), by name

  // The signal's best record: every step when it was, else record.csv's column;
  // nullptr = not recorded.
  const Channel* channel(const std::string& name) const;
  const Channel* print_channel(const std::string& name) const;  // record.csv's column only
  // The time column of a channel of this run (step_t_s or t_s).
  const std::vector<double>& time_of(const Channel* c) const;
  bool every_step(const Channel* c) const;
};

// How a time column is sampled, for the reader: "every 0.04 s" or "every 0.04 s to
// t = 100 s, then every 5 s" (runs of equal intervals, 1e-6 relative).
std::string interval_text(const std::vector<double>& t_s);

// The report's layout for these runs: the first run's run:report{} when it has one,
// else a strip chart of every signal the first run recorded (no cross-plots).
Layout layout_for(const std::vector<RunData>& runs);

// Reads DIR/record.csv (required), DIR/events.jsonl and DIR/manifest.json (each
// optional: a note says it is missing). Throws ReportError.
RunData load_run(const std::filesystem::path& dir);

// The event's class: guidance phase changes ("guidance phase N ..."), RCS jet
// changes ("RCS ..."), the interface (the LDISO 111/112 lights, the stop event).
EventClass classify_event(const std::string& kind, const std::string& text);

// A legend label for each run: its name, and what differs between the runs
// (options and parameters); for one run, the parameters it changed from the
// diagram's defaults. Duplicate names get their folder name added.
std::vector<std::string> run_labels(const std::vector<RunData>& runs);

}  // namespace arfds::report
