// One run's output files read back for the report: record.csv (`t [s]`, then
// `name [unit]` columns), events.jsonl and manifest.json (docs/scenarios.md).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace arfds::report {

// A bad or unreadable run file: the message starts `file:line: `.
struct ReportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Channel {
  std::string name, unit;
  std::vector<double> v;  // one per row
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
  std::string name;            // the manifest's run_name, else the folder name
  std::string scenario_file;   // from the manifest ("" = none)
  std::vector<double> t_s;     // the time column
  std::vector<Channel> channels;
  std::vector<Event> events;
  std::vector<RunParam> params;
  std::vector<std::pair<std::string, std::string>> options;  // name, value as text
  std::vector<std::string> notes;  // files missing (events, manifest), said in the report

  const Channel* channel(const std::string& name) const;  // nullptr = not recorded
};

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
