// `arfds signals FILE.yaml|FILE.lua`: the catalogue of a model's signals (JSBSim's
// --catalog): every signal name (ports, short names, exported names) with its unit and the block
// that produces it (or "input" for a free input a scenario may set), sorted; for a scenario, the
// signals of every model it loads.
#include <cstdio>
#include <iostream>
#include <string>

#include "apps/commands.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/host/scenario_host.hpp"

namespace {

const char* kSignalsHelp =
    "usage: arfds signals FILE.yaml|FILE.lua\n"
    "\n"
    "List every signal of the model (of each model a scenario loads): its name, unit,\n"
    "and the block that produces it (path and type), or `input` for a free input that\n"
    "a scenario sets. These are the names run:record{}, run:report{} and stop\n"
    "conditions take.\n";

void print_signals(const arfds::Diagram& d) {
  const auto names = d.signal_names();  // ports, short names, exports, subsystem inputs
  std::printf("model %s (%s): %zu signal names\n", d.name().c_str(), d.file().c_str(), names.size());
  std::printf("%-44s %-14s %s\n", "signal", "unit", "produced by");
  for (const auto& n : names) {
    const auto id = d.find_signal(n);
    if (!id) continue;
    const arfds::SignalInfo& s = d.signals()[*id];
    std::string by = "input";
    if (s.producer >= 0 && static_cast<std::size_t>(s.producer) < d.blocks().size()) {
      const auto& b = *d.blocks()[static_cast<std::size_t>(s.producer)];
      by = b.path() + " (" + b.type() + ")";
    }
    if (s.name != n) by += ", = " + s.name;  // another name for that signal
    std::printf("%-44s %-14s %s\n", n.c_str(), s.unit.empty() ? "-" : s.unit.c_str(), by.c_str());
  }
}

int cmd_signals(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << kSignalsHelp;
    return 0;
  }
  if (argc != 2) {
    std::cerr << "arfds: signals: give exactly one file\n\n" << kSignalsHelp;
    return 2;
  }
  const std::string file = argv[1];
  if (file.size() < 4 || file.compare(file.size() - 4, 4, ".lua") != 0) {
    try {
      print_signals(*arfds::Diagram::load(file));
    } catch (const arfds::LoadError& e) {
      std::cerr << e.what() << "\n";
      return 3;
    }
    return 0;
  }
  arfds::ScenarioOptions opts;
  opts.check_only = true;
  opts.quiet = true;
  const arfds::ScenarioOutcome o = arfds::run_scenario(file, opts);
  if (o.exit_code != 0) {
    for (const auto& p : o.problems) std::cerr << p << "\n";
    if (o.problems.empty()) std::cerr << o.error << "\n";
    return 3;
  }
  for (const auto& [f, d] : o.models) print_signals(*d);
  return 0;
}

const arfds::app::CommandRegistrar reg{"signals", "list a model's signals with unit and producing block",
                                       &cmd_signals};

}  // namespace
