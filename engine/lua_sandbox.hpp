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
//   - no debug library.
// Relative paths for reading resolve against the scenario's folder; relative
// paths for writing resolve against the output directory.
#pragma once

#include <filesystem>
#include <string>

struct lua_State;

namespace arfds {

struct SandboxPaths {
  std::filesystem::path script_dir;  // absolute, canonical
  std::filesystem::path out_dir;     // absolute, canonical; created before the script runs
};

// A new state with the safe libraries; `paths` must outlive it.
lua_State* new_sandboxed_state(const SandboxPaths& paths);

// A pcall message handler that appends a traceback (once).
int lua_traceback_handler(lua_State* L);

// Resolve a path a script wants to read (relative to the scenario folder) or
// write (must end inside the output directory; throws RunError otherwise).
std::filesystem::path sandbox_read_path(const SandboxPaths& p, const std::string& path);
std::filesystem::path sandbox_write_path(const SandboxPaths& p, const std::string& path);

}  // namespace arfds
