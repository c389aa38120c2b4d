// A Lua 5.4 state for scenario scripts, with the escapes closed:
//   - no programs: os.execute, io.popen removed; os.exit raises an error
//     (the host must clean up partial output, so the script cannot just quit);
//   - no native code: package.loadlib and the C searchers removed; `require`
//     finds only .lua files under the scenario's folder; load/loadfile/dofile
//     accept text chunks only (binary chunks can crash the VM);
//   - no writes outside the run's output directory: io.open / io.output for
//     writing, os.remove and os.rename accept only paths inside it (checked
//     after resolving "..", symbolic links included); io.tmpfile, os.tmpname,
//     os.getenv and os.setlocale (which would change number formatting) removed;
//   - no debug library;
//   - bounded: a capped allocator (SandboxLimits::memory_bytes; past it Lua
//     raises "not enough memory") and an instruction-count hook that raises
//     "scenario exceeded its instruction budget of N instructions" past
//     SandboxLimits::instructions, and "time limit of S s reached" past the
//     wall-clock deadline. Both errors repeat at every instruction once
//     tripped, so a script that pcall()s them cannot keep running.
// Relative paths for reading resolve against the scenario's folder; relative
// paths for writing resolve against the output directory.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "engine/host/recorder.hpp"

struct lua_State;

namespace arfds {

// Resource limits of one Lua state. 0 = no limit.
struct SandboxLimits {
  static constexpr std::size_t kDefaultMemoryBytes = std::size_t{1} << 30;  // 1 GiB
  // Lua VM instructions (not engine work: run:go's integration is not counted).
  // The real scenarios use at most 5e7 (docs/hardening.md); 1e9 is about 7 s
  // of a tight Lua loop on the (shared) development machine.
  static constexpr std::uint64_t kDefaultInstructions = 1'000'000'000;
  // Bytes written into the output folder (records, event logs, the script's own files).
  static constexpr std::uint64_t kDefaultOutputBytes = std::uint64_t{2} << 30;  // 2 GiB
  std::size_t memory_bytes = kDefaultMemoryBytes;
  std::uint64_t output_bytes = kDefaultOutputBytes;
  std::uint64_t instructions = kDefaultInstructions;
  // Wall clock: past it the hook raises "time limit of <time_limit_s> s reached".
  std::optional<std::chrono::steady_clock::time_point> deadline;
  double time_limit_s = 0.0;
};

// What a state has used so far (the allocator and the hook keep it).
struct SandboxUsage {
  std::size_t bytes = 0;
  std::uint64_t instructions = 0;  // counted in steps of the hook interval
  std::size_t peak_bytes = 0;
  // Where the script was ("file:line") when the allocator first refused memory: Lua raises
  // "not enough memory" without position or message handler (sandbox_error_text adds it).
  char refused_at[200] = {0};
};

struct SandboxPaths {
  std::filesystem::path script_dir;  // absolute, canonical
  std::filesystem::path out_dir;     // absolute, canonical; created before the script runs
  SandboxLimits limits;
  SandboxUsage usage;
  OutputBudget output;  // limit from limits.output_bytes; charged while an OutputBudgetScope names it
  std::string abort_message;  // set by sandbox_abort: the hook raises it at every instruction
  lua_State* state = nullptr;  // the main thread (new_sandboxed_state), for refused_at
};

// A new state with the safe libraries and the limits of `paths.limits`;
// `paths` must outlive it (the allocator and the hook keep their counts in it).
lua_State* new_sandboxed_state(SandboxPaths& paths);

// Count `bytes` of C++ memory a Lua object holds (a run's simulation) against the state's
// memory cap, as if Lua had allocated them: the collector then frees unreachable runs at
// the pace of their real size, and the cap covers them. Past the cap (after a full
// collection) raises "not enough memory: ...". Release with sandbox_release_engine_bytes
// (from the object's __gc).
void sandbox_charge_engine_bytes(lua_State* L, std::size_t bytes);
void sandbox_release_engine_bytes(lua_State* L, std::size_t bytes);

// Zero the instruction count and re-arm the hook (a Monte Carlo worker's state
// runs many cases: the budget is per case).
void sandbox_reset_budget(lua_State* L);

// End the script: from now on the hook raises `message` at every instruction, so a
// pcall in the script cannot keep it going (q at the single-step prompt). The caller
// raises the first error itself.
void sandbox_abort(lua_State* L, const std::string& message);

// The message the hook raises past the budget (the time limit's is
// time_limit_message, engine/kernel/error.hpp).
std::string instruction_budget_message(std::uint64_t limit);

// The text of the error a protected call of `L` left on the stack top with `status`:
// for LUA_ERRMEM, which Lua raises bare, "file:line: not enough memory (...)" with the
// script's position when memory was refused and the limit.
std::string sandbox_error_text(lua_State* L, int status, const char* fallback);

// A pcall message handler that appends a traceback (once).
int lua_traceback_handler(lua_State* L);

// Resolve a path a script wants to read (relative to the scenario folder) or
// write (must end inside the output directory; throws RunError otherwise).
std::filesystem::path sandbox_read_path(const SandboxPaths& p, const std::string& path);
std::filesystem::path sandbox_write_path(const SandboxPaths& p, const std::string& path);

}  // namespace arfds
