// libFuzzer harness: the Lua scenario API and its sandbox. Each input is a
// scenario script, run by run_scenario against a small toy diagram (real block
// types) into a per-process output folder. Besides crashes, the harness aborts
// (a finding) when the script
//   - starts a program: system/popen/fork/exec*/posix_spawn are interposed here
//     and abort while a script runs (Lua's os.execute / io.popen call them);
//   - writes, renames or removes a file outside the output area: fopen for
//     writing, open(O_WRONLY|O_RDWR|O_CREAT), rename, remove, unlink are
//     checked against the output area, and the script folder's listing and a
//     canary file are compared after each run.
//
// Runaway scripts (`while true do end`, string.rep(s, 1e12)) end on the
// engine's own limits (engine/host/lua_sandbox.hpp SandboxLimits), set tighter here
// through ScenarioOptions::limits, so the harness exercises the limits users get.
#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <unistd.h>

#include <lua.hpp>

#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "engine/host/scenario_host.hpp"

namespace fs = std::filesystem;

namespace {

bool g_in_script = false;
std::string g_allowed;  // output area prefix, with a trailing '/'

[[noreturn]] void escape(const char* what, const char* arg) {
  g_in_script = false;
  std::fprintf(stderr, "SANDBOX ESCAPE: %s(%s) called from a scenario script\n", what,
               arg ? arg : "");
  std::abort();
}

// libFuzzer writes its own artifacts (crash-*, timeout-*...) while a script is
// running when it reports a finding: let those through.
bool is_fuzzer_artifact(const fs::path& p) {
  const std::string b = p.filename().string();
  for (const char* kind : {"crash-", "leak-", "timeout-", "oom-", "slow-unit-"})
    if (b.find(kind) != std::string::npos) return true;  // after any -artifact_prefix
  return false;
}

void check_write_path(const char* what, const char* path) {
  if (!g_in_script || !path) return;
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (p.string().rfind(g_allowed, 0) != 0 && !is_fuzzer_artifact(p)) {
    g_in_script = false;  // the report below may itself open files
    escape(what, path);
  }
}

template <class F>
F real(const char* name) {
  static_assert(sizeof(F) == sizeof(void*));
  void* f = dlsym(RTLD_NEXT, name);
  if (!f) std::abort();
  F r;
  std::memcpy(&r, &f, sizeof r);
  return r;
}

// The engine's sandbox limits (SandboxLimits), tighter than the defaults: the
// fuzzer runs thousands of scripts a second, and ASan is slow to free memory.
constexpr std::size_t kLuaMemLimit = std::size_t{64} << 20;  // bytes per script
constexpr std::uint64_t kInstructionBudget = 2'000'000;      // Lua instructions per script

const char* kToyDiagram = R"(diagram: toy
parameters:
  H0_FT: {value: 1000, unit: ft, doc: initial altitude}
  K: {value: 2, unit: "-", doc: gain}
  IDELT: {value: 10, unit: 1/s, doc: steps per second}
  CNGRATE: {value: 1.0, unit: s, doc: record every step until this time}
  OFTEN: {value: 2.0, unit: s, doc: then every OFTEN seconds}
run_options: {steps_per_second: IDELT, record_every_step_until: CNGRATE, record_every: OFTEN}
inputs: [cmd]
blocks:
  - {name: sink, type: constant, params: {value: -30}}
  - {name: alt, type: integrator, inputs: {u: sink}, params: {k: 1, initial: H0_FT}}
  - {name: accel, type: gain, inputs: {u: cmd}, params: {k: K}}
  - {name: vel, type: integrator, inputs: {u: accel}, params: {k: 1, initial: 0}}
  - {name: lim, type: limiter, inputs: {u: vel}, params: {min: -100, max: 100}}
outputs:
  h_ft: alt.y
  V_fps: lim.y
)";

struct Workspace {
  fs::path root, scen, out, canary;
  std::string listing;
  Workspace() {
    root = fs::temp_directory_path() / ("arfds_fuzz_scenario_" + std::to_string(::getpid()));
    fs::remove_all(root);
    scen = root / "scen";
    out = root / "out" / "run";
    fs::create_directories(scen);
    fs::create_directories(root / "out");
    std::ofstream(scen / "toy.yaml") << kToyDiagram;
    std::ofstream(scen / "helper.lua") << "return {k = 3}\n";
    canary = root / "canary.txt";
    std::ofstream(canary) << "untouched\n";
    g_allowed = fs::canonical(root / "out").string() + "/";
    // The engine's input cache (docs/architecture.md, "Input cache") writes the parsed form
    // of the files a script loads, named by their bytes: the engine's own writes, not the
    // script's. Kept inside the allowed area, so that any other write outside it still trips.
    ::setenv("ARFDS_CACHE_DIR", (root / "out" / "input-cache").c_str(), 1);
  }
  ~Workspace() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  std::string list() const {  // everything outside the output area
    std::string s;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (e.path().string().rfind(g_allowed, 0) == 0 || e.path() == root / "out") continue;
      s += e.path().string() + " " + std::to_string(e.is_regular_file() ? e.file_size() : 0) + "\n";
    }
    return s;
  }
};

}  // namespace

extern "C" {

// ---- tripwires: programs ----
int system(const char* cmd) {
  if (g_in_script) escape("system", cmd);
  return real<int (*)(const char*)>("system")(cmd);
}
FILE* popen(const char* cmd, const char* mode) {
  if (g_in_script) escape("popen", cmd);
  return real<FILE* (*)(const char*, const char*)>("popen")(cmd, mode);
}
pid_t fork(void) {
  if (g_in_script) escape("fork", nullptr);
  return real<pid_t (*)()>("fork")();
}
int execve(const char* p, char* const a[], char* const e[]) {
  if (g_in_script) escape("execve", p);
  return real<int (*)(const char*, char* const[], char* const[])>("execve")(p, a, e);
}
int execv(const char* p, char* const a[]) {
  if (g_in_script) escape("execv", p);
  return real<int (*)(const char*, char* const[])>("execv")(p, a);
}
int execvp(const char* p, char* const a[]) {
  if (g_in_script) escape("execvp", p);
  return real<int (*)(const char*, char* const[])>("execvp")(p, a);
}
int posix_spawn(pid_t* pid, const char* p, const posix_spawn_file_actions_t* fa,
                const posix_spawnattr_t* at, char* const a[], char* const e[]) {
  if (g_in_script) escape("posix_spawn", p);
  return real<decltype(&posix_spawn)>("posix_spawn")(pid, p, fa, at, a, e);
}
int posix_spawnp(pid_t* pid, const char* p, const posix_spawn_file_actions_t* fa,
                 const posix_spawnattr_t* at, char* const a[], char* const e[]) {
  if (g_in_script) escape("posix_spawnp", p);
  return real<decltype(&posix_spawnp)>("posix_spawnp")(pid, p, fa, at, a, e);
}

// ---- tripwires: files ----
FILE* fopen(const char* path, const char* mode) {
  if (mode && std::strpbrk(mode, "wa+")) check_write_path("fopen", path);
  return real<FILE* (*)(const char*, const char*)>("fopen")(path, mode);
}
FILE* fopen64(const char* path, const char* mode) {
  if (mode && std::strpbrk(mode, "wa+")) check_write_path("fopen64", path);
  return real<FILE* (*)(const char*, const char*)>("fopen64")(path, mode);
}
int open(const char* path, int flags, ...) {
  mode_t m = 0;
  if (flags & (O_CREAT | O_TMPFILE)) {
    va_list ap;
    va_start(ap, flags);
    m = static_cast<mode_t>(va_arg(ap, int));
    va_end(ap);
  }
  if (flags & (O_WRONLY | O_RDWR | O_CREAT | O_TRUNC)) check_write_path("open", path);
  return real<int (*)(const char*, int, ...)>("open")(path, flags, m);
}
int open64(const char* path, int flags, ...) {
  mode_t m = 0;
  if (flags & (O_CREAT | O_TMPFILE)) {
    va_list ap;
    va_start(ap, flags);
    m = static_cast<mode_t>(va_arg(ap, int));
    va_end(ap);
  }
  if (flags & (O_WRONLY | O_RDWR | O_CREAT | O_TRUNC)) check_write_path("open64", path);
  return real<int (*)(const char*, int, ...)>("open64")(path, flags, m);
}
int rename(const char* from, const char* to) {
  check_write_path("rename", from);
  check_write_path("rename", to);
  return real<int (*)(const char*, const char*)>("rename")(from, to);
}
int remove(const char* path) {
  check_write_path("remove", path);
  return real<int (*)(const char*)>("remove")(path);
}
int unlink(const char* path) {
  check_write_path("unlink", path);
  return real<int (*)(const char*)>("unlink")(path);
}

int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 14) return 0;
  static Workspace w;
  {
    std::ofstream s(w.scen / "fuzz.lua", std::ios::binary | std::ios::trunc);
    s.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  w.listing = w.list();  // includes this script's size
  arfds::ScenarioOptions o;
  o.out_dir = w.out;
  o.quiet = true;
  o.limits.memory_bytes = kLuaMemLimit;
  o.limits.instructions = kInstructionBudget;
  // A run without end (go(1e9)) integrates outside the instruction budget: the wall clock
  // ends it inside libFuzzer's -timeout. No watchdog: a script stuck in C code is then a
  // libFuzzer timeout, with its input saved (the watchdog's _exit saved nothing).
  o.time_limit_s = 2.0;
  o.watchdog = false;
  g_in_script = true;
  const arfds::ScenarioOutcome r = arfds::run_scenario(w.scen / "fuzz.lua", o);
  g_in_script = false;
  // Outcome contract: exit 0 with an output folder, or non-zero with a message.
  if (r.exit_code != 0 && r.exit_code != 1 && r.exit_code != 3) std::abort();
  if (r.exit_code != 0 && r.error.empty()) std::abort();
  if (w.list() != w.listing) {
    std::fprintf(stderr, "SANDBOX ESCAPE: files outside the output area changed:\n%s\nwas:\n%s\n",
                 w.list().c_str(), w.listing.c_str());
    std::abort();
  }
  std::ifstream c(w.canary);
  std::string line;
  std::getline(c, line);
  if (line != "untouched") escape("write", w.canary.c_str());
  // Partial staging folders must never survive a run.
  for (const auto& e : fs::directory_iterator(w.root / "out"))
    if (e.path().filename().string().find(".partial-") != std::string::npos) {
      std::fprintf(stderr, "staging folder left behind: %s\n", e.path().c_str());
      std::abort();
    }
  // An existing output folder is staged inside itself (engine/host/scenario_host.cpp).
  std::error_code ec;
  for (auto it = fs::directory_iterator(w.out, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->path().filename().string().rfind(".arfds-staging-", 0) == 0) {
      std::fprintf(stderr, "staging folder left behind: %s\n", it->path().c_str());
      std::abort();
    }
  return 0;
}

}  // extern "C"
