#include "engine/host/scenario_host.hpp"

#include <lua.hpp>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/kernel/input_file.hpp"
#include "engine/host/montecarlo/study.hpp"
#include "engine/host/recorder.hpp"
#include "engine/host/wall_clock.hpp"

namespace arfds {

namespace fs = std::filesystem;

namespace {

int silent_print(lua_State*) { return 0; }

// print(...) after ScenarioOptions::before_print (upvalue 1), then Lua's own (upvalue 2).
int hooked_print(lua_State* L) {
  (*static_cast<const std::function<void()>*>(lua_touserdata(L, lua_upvalueindex(1))))();
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(2));
  lua_insert(L, 1);
  lua_call(L, n, 0);
  return 0;
}

// The script returned a Monte Carlo study table ({dispersions = ..., case = function}).
bool is_study(lua_State* L, int idx) {
  if (!lua_istable(L, idx)) return false;
  lua_getfield(L, idx, "case");
  const bool fn = lua_isfunction(L, -1);
  lua_getfield(L, idx < 0 ? idx - 1 : idx, "dispersions");
  const bool tab = lua_istable(L, -1);
  lua_pop(L, 2);
  return fn && tab;
}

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

// Ends the process when the script is still running `grace` after its time
// limit: the Lua hook and run:go stop it at the limit, so this only fires for
// C code that never returns (string.find backtracking on a long subject).
// Before _exit it removes the staging folder, so that nothing is left but the
// message; `commit` is held while the output is moved into place, so the
// watchdog never interrupts that.
class Watchdog {
 public:
  std::mutex commit;
  Watchdog() = default;
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  void start(std::chrono::steady_clock::time_point at, std::string message, fs::path staging) {
    message_ = std::move(message);
    staging_ = std::move(staging);
    thread_ = std::thread([this, at] { watch(at); });
  }
  // Called with `commit` held: from then on the watchdog does nothing.
  void disarm() {
    std::lock_guard<std::mutex> lk(m_);
    done_ = true;
  }
  void stop() {
    {
      std::lock_guard<std::mutex> lk(m_);
      done_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  ~Watchdog() { stop(); }

 private:
  void watch(std::chrono::steady_clock::time_point at) {
    std::unique_lock<std::mutex> lk(m_);
    if (cv_.wait_until(lk, at, [this] { return done_; })) return;
    lk.unlock();
    std::lock_guard<std::mutex> c(commit);  // not while the output is being moved
    {
      std::lock_guard<std::mutex> again(m_);
      if (done_) return;
    }
    std::error_code ec;
    if (!staging_.empty()) fs::remove_all(staging_, ec);
    const std::string m = message_ + "\n";
    [[maybe_unused]] const auto n = ::write(STDERR_FILENO, m.data(), m.size());
    ::_exit(1);
  }
  std::mutex m_;
  std::condition_variable cv_;
  bool done_ = false;
  std::string message_;
  fs::path staging_;
  std::thread thread_;
};

// Staging folders "<prefix><pid>-<n>" in `dir` whose process is gone (it was
// killed before it could clean up) are removed.
void remove_stale_staging(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (n.compare(0, prefix.size(), prefix) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(n.c_str() + prefix.size(), &end, 10);
    if (pid <= 0 || *end != '-' || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    std::error_code rc;
    fs::remove_all(it->path(), rc);
  }
}

// The marker an output folder gets: its first line, then the names of the entries arfds
// wrote there, one a line. Only a folder whose every entry is listed is replaced.
constexpr const char* kMarkerName = ".arfds-output";
constexpr const char* kMarkerHeader = "arfds output folder; entries written by arfds:";
constexpr const char* kInnerStaging = ".arfds-staging-";

std::vector<std::string> read_marker(const fs::path& dir, bool& ok) {
  std::vector<std::string> names;
  std::ifstream in(dir / kMarkerName, std::ios::binary);
  std::string line;
  ok = in && std::getline(in, line) && line == kMarkerHeader;
  if (ok)
    while (std::getline(in, line))
      if (!line.empty()) names.push_back(line);
  return names;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> v;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    v.push_back(it->path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

// "" when `dir` may be replaced: it does not exist, is empty, or is an arfds output
// (its marker lists every entry). Else why not.
std::string not_replaceable(const fs::path& dir) {
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (!fs::exists(st)) return "";
  if (!fs::is_directory(st)) return "it exists and is not a folder";
  const auto have = entries(dir);
  if (have.empty()) return "";
  bool ok = false;
  const auto listed = read_marker(dir, ok);
  if (!ok)
    return std::string("it exists and was not written by arfds (no ") + kMarkerName + " marker listing its files)";
  for (const auto& n : have) {
    if (n == kMarkerName || n.rfind(kInnerStaging, 0) == 0) continue;
    if (std::find(listed.begin(), listed.end(), n) == listed.end())
      return "it holds '" + n + "', which arfds did not write";
  }
  return "";
}

void write_marker(const fs::path& dir, const std::vector<std::string>& names) {
  std::string text = std::string(kMarkerHeader) + "\n";
  for (const auto& n : names) text += n + "\n";
  AtomicFile m(dir / kMarkerName);
  m.write(text);
  m.commit();
}

// Moves the staged output into `final`. A new folder: one rename. An existing one (an
// earlier arfds output, perhaps a mount point, which cannot be renamed or removed):
// the staging folder is inside it, so each entry moves within one file system; the
// marker always covers every entry present, so an interrupted move leaves a folder
// the next run may still replace.
void commit_output(const fs::path& staging, const fs::path& final, bool inside) {
  std::vector<std::string> fresh;
  for (const auto& n : entries(staging))
    if (n != kMarkerName) fresh.push_back(n);
  if (!inside) {
    write_marker(staging, fresh);
    fs::rename(staging, final);
    return;
  }
  bool ok = false;
  std::vector<std::string> old = read_marker(final, ok);
  std::vector<std::string> both = old;
  for (const auto& n : fresh)
    if (std::find(both.begin(), both.end(), n) == both.end()) both.push_back(n);
  write_marker(final, both);
  for (const auto& n : old) fs::remove_all(final / n);
  for (const auto& n : fresh) fs::rename(staging / n, final / n);
  write_marker(final, fresh);
  fs::remove_all(staging);
}

}  // namespace

ScenarioOutcome run_scenario(const fs::path& script, const ScenarioOptions& opts) {
  ScenarioOutcome out;
  std::error_code ec;
  const fs::path s = fs::absolute(script, ec);
  if (const std::string what = ec ? std::string("no such file") : input_file_problem(s.string()); !what.empty()) {
    out.exit_code = 3;
    out.error = script.string() + ": error: cannot open the scenario file: " + what;
    return out;
  }
  LuaHost host;
  StagingDir staging;
  bool staging_inside = false;  // the output folder exists: staged inside it
  try {
    host.script = fs::canonical(s);
    host.paths.script_dir = host.script.parent_path();
    host.check_only = opts.check_only;
    host.hooks = opts.hooks;
    host.hooks.check_only = opts.check_only;
    host.on_warning = opts.on_warning;
    host.paths.limits = opts.limits;
    if (opts.time_limit_s > 0.0) {
      const auto deadline = std::chrono::steady_clock::now() + wall_seconds(opts.time_limit_s);
      host.hooks.deadline = deadline;
      host.hooks.time_limit_s = opts.time_limit_s;
      host.paths.limits.deadline = deadline;
      host.paths.limits.time_limit_s = opts.time_limit_s;
    }
    static std::atomic<int> counter{0};
    const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(++counter);
    if (opts.check_only) {
      remove_stale_staging(fs::temp_directory_path(), "arfds-check-");
      staging.path = fs::temp_directory_path() / ("arfds-check-" + tag);
    } else {
      host.final_out = fs::weakly_canonical(
          opts.out_dir.empty() ? fs::current_path() / "out" / host.script.stem() : fs::absolute(opts.out_dir));
      if (const std::string why = not_replaceable(host.final_out); !why.empty()) {
        out.exit_code = 3;
        out.error = host.final_out.string() + ": error: output folder not replaced: " + why +
                    "; give an empty or new folder";
        return out;
      }
      fs::create_directories(host.final_out.parent_path());
      remove_stale_staging(host.final_out.parent_path(), "." + host.final_out.filename().string() + ".partial-");
      staging_inside = fs::is_directory(host.final_out);
      if (staging_inside) {
        remove_stale_staging(host.final_out, kInnerStaging);
        staging.path = host.final_out / (kInnerStaging + tag);
      } else {
        staging.path = host.final_out.parent_path() / ("." + host.final_out.filename().string() + ".partial-" + tag);
      }
    }
    fs::remove_all(staging.path);
    fs::create_directories(staging.path);
    host.paths.out_dir = fs::canonical(staging.path);
  } catch (const std::exception& e) {
    out.exit_code = 3;
    out.error = std::string("error: cannot prepare the output folder: ") + e.what();
    return out;
  }

  Watchdog watchdog;
  if (host.hooks.deadline && opts.watchdog)
    watchdog.start(*host.hooks.deadline + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                              std::chrono::duration<double>(kWatchdogGraceSeconds)),
                   host.script.string() + ": error: " + time_limit_message(opts.time_limit_s) +
                       "; the script was still running " + std::to_string(static_cast<int>(kWatchdogGraceSeconds)) +
                       " s later in code that does not return to Lua (a pattern match?): process ended, no output",
                   staging.path);

  LuaCloser lua{nullptr};
  try {
    lua.L = new_sandboxed_state(host.paths);
  } catch (const std::exception& e) {
    out.exit_code = 1;
    out.error = e.what();
    return out;
  }
  lua_State* L = lua.L;
  OutputBudgetScope output_budget(&host.paths.output);
  open_arfds_api(L, &host);
  // A Monte Carlo study script (`arfds montecarlo`) checks and runs its top level too.
  mc::open_montecarlo_api(L);
  if (opts.quiet) {
    lua_pushcfunction(L, silent_print);
    lua_setglobal(L, "print");
  } else if (opts.before_print) {
    lua_pushlightuserdata(L, const_cast<std::function<void()>*>(&opts.before_print));
    lua_getglobal(L, "print");
    lua_pushcclosure(L, hooked_print, 2);
    lua_setglobal(L, "print");
  }
  lua_pushcfunction(L, lua_traceback_handler);
  int st = luaL_loadfilex(L, host.script.c_str(), "t");
  if (st != LUA_OK) {
    out.exit_code = 3;  // the script does not compile: an input error
    out.error = lua_tostring(L, -1) ? lua_tostring(L, -1) : "cannot load the scenario";
  } else {
    st = lua_pcall(L, 0, 1, 1);
    if (st != LUA_OK && host.user_quit) {
      // q at the single-step prompt: the output so far is kept, as after a normal end.
      const ScenarioRunSummary& q = host.runs.back();
      out.quit = true;
      out.results_json = "{\"quit\": " + json::quote(kUserQuitMessage) + ", \"run\": " + json::quote(q.name) +
                         ", \"stop_reason\": \"user\", \"t\": " + format_double(q.result.t_s) +
                         ", \"steps\": " + std::to_string(q.result.steps) + "}";
    } else if (st != LUA_OK) {
      out.exit_code = host.input_error ? 3 : 1;
      out.error = sandbox_error_text(L, st, "scenario failed");
    } else if (opts.check_only && is_study(L, -1)) {
      // The study table `arfds montecarlo` reads (its names are checked by that command).
      try {
        (void)mc::read_study(L, lua_gettop(L));
      } catch (const std::exception& e) {
        host.problems.push_back(host.script.string() + ": error: " + e.what());
      }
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
  out.warnings = host.warnings;
  out.run_params = host.run_params;
  for (const auto& [file, d] : host.models) out.models.emplace_back(file, d);
  lua.close();  // unfinished runs drop their partial files here

  if (opts.check_only) {
    if (!out.error.empty()) out.problems.push_back(out.error);
    if (!out.problems.empty() && out.exit_code == 0) out.exit_code = 3;
    return out;
  }
  // A script ended by a run's numerical fault keeps its (complete) files.
  const bool keep_fault = out.exit_code == 1 && !host.fault_error.empty() &&
                          out.error.find(host.fault_error) != std::string::npos;
  if (out.exit_code != 0 && !keep_fault) return out;
  std::lock_guard<std::mutex> committing(watchdog.commit);
  watchdog.disarm();
  try {
    AtomicFile r(staging.path / "results.json");
    r.write((keep_fault ? "{\"error\": " + json::quote(out.error) + "}" : out.results_json) + "\n");
    r.commit();
    commit_output(staging.path, host.final_out, staging_inside);
    staging.keep = true;
    out.out_dir = host.final_out;
    out.partial_output = keep_fault;
  } catch (const std::exception& e) {
    out.exit_code = 1;
    out.error = std::string("error: cannot move the output into place: ") + e.what();
  }
  return out;
}

}  // namespace arfds
