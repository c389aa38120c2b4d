// Shared by the `arfds montecarlo` command-line tests (test_montecarlo_cli.cpp,
// test_montecarlo_report.cpp): a scratch folder per test, the arfds command line, and a
// shell call that captures the output.
#pragma once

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

}  // namespace arfds::montecarlo_test
