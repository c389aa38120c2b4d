#include "engine/scenario_host.hpp"

#include <lua.hpp>
#include <unistd.h>

#include <atomic>

#include "engine/recorder.hpp"

namespace arfds {

namespace fs = std::filesystem;

namespace {

int silent_print(lua_State*) { return 0; }

// Removes the staging folder unless the output was moved into place.
struct StagingDir {
  fs::path path;
  bool keep = false;
  ~StagingDir() {
    std::error_code ec;
    if (!keep && !path.empty()) fs::remove_all(path, ec);
  }
};

struct LuaCloser {
  lua_State* L;
  ~LuaCloser() { close(); }
  void close() {
    if (L) lua_close(L);
    L = nullptr;
  }
};

// An existing output folder is replaced only if it is empty or an earlier
// arfds output (it has results.json): never a user's unrelated folder.
bool replaceable(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return true;
  if (!fs::is_directory(dir, ec)) return false;
  return fs::is_empty(dir, ec) || fs::exists(dir / "results.json", ec);
}

}  // namespace

ScenarioOutcome run_scenario(const fs::path& script, const ScenarioOptions& opts) {
  ScenarioOutcome out;
  std::error_code ec;
  const fs::path s = fs::absolute(script, ec);
  if (ec || !fs::is_regular_file(s, ec)) {
    out.exit_code = 3;
    out.error = script.string() + ": error: no such scenario file";
    return out;
  }
  LuaHost host;
  StagingDir staging;
  try {
    host.script = fs::canonical(s);
    host.paths.script_dir = host.script.parent_path();
    host.check_only = opts.check_only;
    host.hooks = opts.hooks;
    host.hooks.check_only = opts.check_only;
    static std::atomic<int> counter{0};
    const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(++counter);
    if (opts.check_only) {
      staging.path = fs::temp_directory_path() / ("arfds-check-" + tag);
    } else {
      host.final_out = fs::weakly_canonical(
          opts.out_dir.empty() ? fs::current_path() / "out" / host.script.stem() : fs::absolute(opts.out_dir));
      if (!replaceable(host.final_out)) {
        out.exit_code = 3;
        out.error = host.final_out.string() +
                    ": error: output folder exists and is not an arfds output (no results.json); "
                    "refusing to replace it";
        return out;
      }
      fs::create_directories(host.final_out.parent_path());
      staging.path = host.final_out.parent_path() / ("." + host.final_out.filename().string() + ".partial-" + tag);
    }
    fs::remove_all(staging.path);
    fs::create_directories(staging.path);
    host.paths.out_dir = fs::canonical(staging.path);
  } catch (const std::exception& e) {
    out.exit_code = 3;
    out.error = std::string("error: cannot prepare the output folder: ") + e.what();
    return out;
  }

  LuaCloser lua{nullptr};
  try {
    lua.L = new_sandboxed_state(host.paths);
  } catch (const std::exception& e) {
    out.exit_code = 1;
    out.error = e.what();
    return out;
  }
  lua_State* L = lua.L;
  open_arfds_api(L, &host);
  if (opts.quiet) {
    lua_pushcfunction(L, silent_print);
    lua_setglobal(L, "print");
  }
  lua_pushcfunction(L, lua_traceback_handler);
  int st = luaL_loadfilex(L, host.script.c_str(), "t");
  if (st != LUA_OK) {
    out.exit_code = 3;  // the script does not compile: an input error
    out.error = lua_tostring(L, -1) ? lua_tostring(L, -1) : "cannot load the scenario";
  } else {
    st = lua_pcall(L, 0, 1, 1);
    if (st != LUA_OK) {
      out.exit_code = host.input_error ? 3 : 1;
      out.error = lua_tostring(L, -1) ? lua_tostring(L, -1) : "scenario failed";
    } else {
      try {
        out.results_json = lua_to_json(L, -1);
      } catch (const std::exception& e) {
        out.exit_code = 1;
        out.error = std::string("the scenario's return value: ") + e.what();
      }
    }
  }
  out.runs = host.runs;
  out.problems = host.problems;
  out.run_params = host.run_params;
  for (const auto& [file, d] : host.models) out.models.emplace_back(file, d);
  lua.close();  // unfinished runs drop their partial files here

  if (opts.check_only) {
    if (!out.error.empty()) out.problems.push_back(out.error);
    if (!out.problems.empty() && out.exit_code == 0) out.exit_code = 3;
    return out;
  }
  if (out.exit_code != 0) return out;
  try {
    AtomicFile r(staging.path / "results.json");
    r.write(out.results_json + "\n");
    r.commit();
    if (fs::exists(host.final_out)) fs::remove_all(host.final_out);
    fs::rename(staging.path, host.final_out);
    staging.keep = true;
    out.out_dir = host.final_out;
  } catch (const std::exception& e) {
    out.exit_code = 1;
    out.error = std::string("error: cannot move the output into place: ") + e.what();
  }
  return out;
}

}  // namespace arfds
