// Runs one scenario script in the sandbox, all or nothing: every output goes
// to a staging folder beside the final one, which replaces the final folder
// only when the script finishes without error. A failed script leaves no
// output at all (not even the runs that finished before the error), with one
// exception: when the error that ended the script is a run's numerical fault
// (a NaN/Inf, NumericalFault), the output is moved into place anyway -- every
// run that finished, the faulted run's files up to its last finite state
// (manifest stop_reason "fault", "fault": message) -- with results.json
// {"error": message}; exit code 1 and ScenarioOutcome::partial_output set.
// Every file there is complete: nothing is half-written.
//
// Limits (ScenarioOptions): the Lua state's memory and instruction budget
// (SandboxLimits) and a wall-clock limit for the whole script, checked by the
// Lua hook and every 1024 steps by run:go. A watchdog thread ends the process
// (_exit(1), after removing the staging folder) when the script is still
// running 5 s past the limit in code that never returns to Lua (a
// backtracking string.find). A staging folder left by a process that was
// killed (SIGKILL) is removed by the next run into the same place.
//
// Output layout (DIR = --out, default ./out/<scenario name>):
//   DIR/results.json          the script's return value, as JSON
//   DIR/<run>/record.csv      recorded signals (when run:record was used)
//   DIR/<run>/events.jsonl    event log
//   DIR/<run>/manifest.json   everything needed to reproduce the run
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "engine/host/lua_scenario.hpp"

namespace arfds {

struct ScenarioOptions {
  std::filesystem::path out_dir;  // "" = ./out/<scenario file stem>
  RunHooks hooks;
  bool check_only = false;  // validate: collect problems, integrate nothing, write nothing
  bool quiet = false;       // the script's print() prints nothing
  // Called before each print() of the script writes (`arfds run` clears its progress
  // line, which would otherwise fuse with the script's output on a terminal).
  std::function<void()> before_print;
  // Called with each warning of a model the script loads, once per model (`arfds run`
  // prints it on stderr at once); ScenarioOutcome::warnings has them all.
  std::function<void(const std::string&)> on_warning;
  SandboxLimits limits;     // memory and instruction budget (deadline: from time_limit_s)
  // Wall clock for the whole script, seconds; 0 = none. The default ends a script that
  // would otherwise never end (a loop in C code, a run without a stop) with a message.
  static constexpr double kDefaultTimeLimitSeconds = 3600.0;
  double time_limit_s = kDefaultTimeLimitSeconds;
  // The watchdog (kWatchdogGraceSeconds past the time limit, for C code that never returns
  // to Lua). A fuzzer turns it off to have its own timeout save the input instead.
  bool watchdog = true;
};

// Seconds past the time limit after which the watchdog ends the process.
constexpr double kWatchdogGraceSeconds = 5.0;

struct ScenarioOutcome {
  int exit_code = 0;  // 0 ok, 1 run failure, 3 input error
  std::string error;  // file:line: message, with a traceback
  std::vector<std::string> problems;  // check mode: every problem found
  std::vector<std::string> warnings;  // the loaded models' warnings (Diagram::warnings)
  std::string results_json;           // the script's return value
  std::filesystem::path out_dir;      // where the output went ("" = none)
  bool partial_output = false;        // exit_code 1, but a fault's output was kept in out_dir
  bool quit = false;  // q at the single-step prompt ended the script: exit 0, output kept
  std::vector<ScenarioRunSummary> runs;
  std::vector<std::pair<std::string, std::shared_ptr<const Diagram>>> models;  // file, diagram
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> run_params;
};

ScenarioOutcome run_scenario(const std::filesystem::path& script, const ScenarioOptions& opts);

}  // namespace arfds
