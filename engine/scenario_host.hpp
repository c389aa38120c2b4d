// Runs one scenario script in the sandbox, all or nothing: every output goes
// to a staging folder beside the final one, which replaces the final folder
// only when the script finishes without error. A failed script leaves no
// output at all (not even the runs that finished before the error).
//
// Output layout (DIR = --out, default ./out/<scenario name>):
//   DIR/results.json          the script's return value, as JSON
//   DIR/<run>/record.csv      recorded signals (when run:record was used)
//   DIR/<run>/events.jsonl    event log
//   DIR/<run>/manifest.json   everything needed to reproduce the run
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/lua_scenario.hpp"

namespace arfds {

struct ScenarioOptions {
  std::filesystem::path out_dir;  // "" = ./out/<scenario file stem>
  RunHooks hooks;
  bool check_only = false;  // validate: collect problems, integrate nothing, write nothing
  bool quiet = false;       // the script's print() prints nothing
};

struct ScenarioOutcome {
  int exit_code = 0;  // 0 ok, 1 run failure, 3 input error
  std::string error;  // file:line: message, with a traceback
  std::vector<std::string> problems;  // check mode: every problem found
  std::string results_json;           // the script's return value
  std::filesystem::path out_dir;      // where the output went ("" = none)
  std::vector<ScenarioRunSummary> runs;
  std::vector<std::pair<std::string, std::shared_ptr<const Diagram>>> models;  // file, diagram
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> run_params;
};

ScenarioOutcome run_scenario(const std::filesystem::path& script, const ScenarioOptions& opts);

}  // namespace arfds
