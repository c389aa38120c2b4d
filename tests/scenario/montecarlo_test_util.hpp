// Shared by the `arfds montecarlo` command-line tests (test_montecarlo_cli.cpp,
// test_montecarlo_report.cpp, test_runaway_limits.cpp): a scratch folder per test, the arfds
// command line, a shell call that captures the output, and the --case-time-limit study.
#pragma once

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario_test_util.hpp"

namespace arfds::montecarlo_test {

namespace fs = std::filesystem;

struct Dir {
  fs::path p;
  Dir() {
    static int n = 0;
    p = fs::temp_directory_path() / ("arfds_mc_test_" + std::to_string(::getpid()) + "_" + std::to_string(++n));
    fs::remove_all(p);
    fs::create_directories(p);
  }
  ~Dir() { fs::remove_all(p); }
  Dir(const Dir&) = delete;
  Dir& operator=(const Dir&) = delete;
};

// Runs `cmd` with stdout and stderr into a per-process log; `out` gets the log.
inline int sh(const std::string& cmd, std::string* out = nullptr) {
  const std::string log = "/tmp/arfds_mc_out_" + std::to_string(::getpid());
  const int st = std::system((cmd + " > " + log + " 2>&1").c_str());
  if (out) *out = scenario_test::slurp(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline std::string mc_cmd(const fs::path& script, const std::string& args) {
  return std::string(ARFDS_BINARY) + " montecarlo " + script.string() + " " + args;
}

inline void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

// The --case-time-limit tests' study in `dir` (study.lua and its model m.yaml): 3 runs of
// 1 s integrating a rate V drawn from [1, 2]; `first` is Lua each case runs first (c is the
// case), to make one of them run too long or get stuck.
inline void write_limit_study(const fs::path& dir, const std::string& first) {
  write(dir / "m.yaml",
        "diagram: m\nparameters:\n  V: {value: 1, unit: \"-\", doc: rate}\nblocks:\n"
        "  - {name: c, type: constant, params: {value: V}}\n"
        "  - {name: i, type: integrator, inputs: {u: c}, params: {k: 1, initial: 0}}\noutputs:\n  y: i.y\n");
  write(dir / "study.lua",
        "local model = arfds.load('m.yaml')\n"
        "return {\n"
        "  dispersions = {V = montecarlo.uniform(1, 2)},\n"
        "  metrics = {final = {'y'}},\n"
        "  success = {'t_max'},\n"
        "  case = function(c)\n"
        "    local run = model:run{name = c.name, params = c.params}\n"
        "    run:report(c.report)\n"
        "    " + first + "\n"
        "    return run:go(1)\n"
        "  end,\n"
        "}\n");
}
// Case `index`'s first line for write_limit_study: stuck in C code (a string.find that
// backtracks for ever and never returns to Lua, where the instruction hook would fire).
inline std::string stuck_case(int index) {
  return "if c.index == " + std::to_string(index) + " then string.find(string.rep('a', 1e5), '.-.-.-.-.-b') end";
}
// The stuck-case study's outputs in `out`, written whole: two good rows, the result files,
// no work folder and no partial file.
inline void check_limit_study_written(const fs::path& out) {
  const std::string csv = scenario_test::slurp(out / "runs.csv");
  INFO(csv);
  std::size_t ok_rows = 0;
  for (const auto& l : scenario_test::lines(csv)) ok_rows += l.find(",t_max") != std::string::npos;
  CHECK(ok_rows == 2);  // --jobs 1: the worker that replaced the stuck one flew them
  for (const char* f : {"runs.json", "summary.json", "histograms.csv", "study.json"}) CHECK(fs::exists(out / f));
  CHECK_FALSE(fs::exists(out / ".work"));
  for (const auto& e : fs::recursive_directory_iterator(out))
    CHECK(e.path().filename().string().find(".partial") == std::string::npos);
}

}  // namespace arfds::montecarlo_test
