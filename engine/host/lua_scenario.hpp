// The `arfds` table a scenario script sees (docs/scenarios.md): arfds.load,
// model:run{...}, the run methods (set, get, at, when, every, override,
// release, stop_when, record, go...), arfds.params, arfds.signals.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/host/lua_sandbox.hpp"
#include "engine/host/scenario_run.hpp"

struct lua_State;

namespace arfds {

// An error raised by a script function that a run called (a command or a stop
// condition); its message already carries file:line and a traceback.
class ScriptError : public RunError {
 public:
  using RunError::RunError;
};

struct ScenarioRunSummary {
  std::string name;
  RunResult result;
  std::filesystem::path out_dir;  // final location of the run's files
};

// What one scenario script has access to, and what it leaves behind.
struct LuaHost {
  SandboxPaths paths;
  std::filesystem::path script;     // absolute
  std::filesystem::path final_out;  // where the staged output will be moved
  RunHooks hooks;
  bool check_only = false;  // `arfds check`: collect problems, integrate nothing
  bool input_error = false; // a diagram failed to load, or an API call was refused outside go (exit code 3)
  int go_depth = 0;         // inside run:go (its errors are run failures, exit code 1)
  bool failed_in_go = false;  // the error protect() is raising came out of run:go
  // The last NumericalFault a run's go() raised (as the script saw it): when
  // the script fails with it, the host keeps the output (scenario_host.hpp).
  std::string fault_error;
  // q at the single-step prompt: the run stopped ("user") and the script is ended; the
  // host keeps the output (scenario_host.hpp).
  bool user_quit = false;
  std::vector<std::string> warnings;  // the loaded models' Diagram::warnings()
  std::function<void(const std::string&)> on_warning;  // called as each is found
  std::vector<std::string> problems;
  std::vector<ScenarioRunSummary> runs;
  std::map<std::string, std::shared_ptr<const Diagram>> models;  // by canonical file
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> run_params;
  std::set<std::string> run_names;
  int run_counter = 0;
};

// The error that ends a script after q at the single-step prompt.
inline constexpr const char* kUserQuitMessage = "q at the single-step prompt ended the scenario";

// Install the global `arfds` table; `host` must outlive the state.
void open_arfds_api(lua_State* L, LuaHost* host);

// A Lua value as JSON: tables with keys 1..n become arrays, other tables
// objects with sorted keys; numbers %.17g; functions and userdata as strings.
std::string lua_to_json(lua_State* L, int index);

// Model methods that a layer above the engine provides (linear/: model:trim and
// model:linearize, registered from its static initialisers): called with the model's diagram
// and whether the script is only being checked (`arfds check`); the method's arguments are
// at stack index 2 on; they return their Lua results and throw RunError for bad input. A
// method no layer provides raises "not available in this program".
using LuaModelMethod = int (*)(lua_State* L, const std::shared_ptr<const Diagram>& diagram, bool check_only);
void set_lua_model_method(const std::string& name, LuaModelMethod fn);

// run:report{margins = {...}} (linear/): called with the options table at stack index
// `opts`, the run's diagram and changed parameters, and its output folder, where it writes
// its files (margins.svg is shown in the run report, docs/report.md). Throws RunError for bad
// input. Unset: run:report{margins} raises "not available in this program".
using LuaRunMargins = void (*)(lua_State* L, int opts, const std::shared_ptr<const Diagram>& diagram,
                               const std::vector<std::pair<std::string, double>>& params,
                               const std::filesystem::path& dir, bool check_only);
void set_lua_run_margins(LuaRunMargins fn);

}  // namespace arfds
