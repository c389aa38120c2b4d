// The console's command protocol: what the page may ask of a run, parsed from one JSON
// object and validated against the model's catalogue and the current mode. Nothing else
// is reachable: no Lua, no file names, no paths (docs/console.md, "Protocol").
//
//   {"cmd": "reset"} | {"cmd": "hold"} | {"cmd": "operate"} | {"cmd": "step", "count": N}
//   {"cmd": "speed", "value": X}       X in [kMinSpeed, kMaxSpeed] times real time, or "max"
//   {"cmd": "record", "on": true|false} | {"cmd": "erase"}
//   {"cmd": "set", "name": PARAM, "value": X}          RESET only (initial conditions)
//   {"cmd": "input", "name": FREE_INPUT, "value": X}   any mode (a free input signal)
//   {"cmd": "override", "name": SIGNAL, "value": X}    any mode: forced from now on
//   {"cmd": "release", "name": SIGNAL}
//   {"cmd": "claim"}                                   take control when nobody has it
//   {"cmd": "watch", "names": [SIGNAL, ...]}          stream these signals too (any client)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace arfds::console {

// Where the run is: RESET (initial conditions, nothing integrated), HOLD (evaluated,
// nothing integrated), OPERATE, ENDED (the run stopped; RESET starts a new one).
enum class Mode { Reset, Hold, Operate, Ended };
const char* mode_name(Mode m);

enum class Kind { Reset, Hold, Operate, Step, Speed, Record, Erase, Set, Input, Override, Release, Claim, Watch };

struct Command {
  Kind kind = Kind::Hold;
  std::string name;   // Set / Input / Override / Release
  double value = 0;   // Set / Input / Override / Speed (0 = as fast as possible)
  bool on = false;    // Record
  std::int64_t count = 1;  // Step
  std::vector<std::string> names;  // Watch
};

constexpr double kMinSpeed = 0.01, kMaxSpeed = 100000.0;
constexpr std::int64_t kMaxStepCount = 1000000;
constexpr std::size_t kMaxWatched = 64;
// Largest magnitude a parameter, input or override may take: beyond it no model quantity
// has meaning (1e9 ft, lb, ft/s...), and products of such values overflow.
constexpr double kMaxMagnitude = 1e9;

// The named things of a model the page may address.
struct Catalogue {
  struct Param {
    std::string name, unit, meaning;
    double default_value = 0;
    bool is_switch = false;  // unit "bool": 0 or 1 only
  };
  struct Signal {
    std::string name, unit;
    bool free_input = false;  // no block produces it: set with "input", not "override"
  };
  std::vector<Param> params;
  std::vector<Signal> signals;
  std::unordered_map<std::string, std::size_t> param_index, signal_index;
  void add_param(Param p);
  void add_signal(Signal s);
  const Param* param(const std::string& n) const;
  const Signal* signal(const std::string& n) const;
};

struct Parsed {
  std::optional<Command> command;
  std::string error;  // set when command is empty: one sentence for the page
};

// Parse and check one request body: JSON syntax, known command, fields of the right type,
// names in the catalogue, values finite and in range.
Parsed parse_command(const std::string& body, const Catalogue& cat);

// Whether the command may run in this mode ("" = yes, else why not).
std::string check_mode(const Command& c, Mode mode);

}  // namespace arfds::console
