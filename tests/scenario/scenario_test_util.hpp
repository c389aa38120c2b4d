// Shared helpers for the scenario tests: a temporary folder, a scenario
// written into it next to a copy of tests/scenario/data, and file reading.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/host/scenario_host.hpp"
#include "../common/files.hpp"

namespace arfds::scenario_test {

inline std::string slurp(const std::filesystem::path& p) { return test::read_file(p); }

inline std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> v;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      v.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  v.push_back(cur);
  return v;
}

// A scratch folder with the test data copied in: scenarios write here.
struct Workspace {
  std::filesystem::path dir;
  Workspace() {
    static int n = 0;
    dir = std::filesystem::temp_directory_path() /
          ("arfds_scenario_test_" + std::to_string(::getpid()) + "_" + std::to_string(++n));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "scen");
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(ARFDS_SOURCE_DIR) / "tests/scenario/data"))
      std::filesystem::copy(e.path(), dir / "scen" / e.path().filename(),
                            std::filesystem::copy_options::recursive);
  }
  ~Workspace() { std::filesystem::remove_all(dir); }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = dir / "scen" / name;
    std::ofstream(p) << text;
    return p;
  }
  std::filesystem::path out() const { return dir / "out"; }
  ScenarioOutcome run(const std::string& name, const std::string& script, ScenarioOptions o = {}) const {
    const auto p = write(name, script);
    if (o.out_dir.empty()) o.out_dir = out();
    o.quiet = true;
    return run_scenario(p, o);
  }
};

}  // namespace arfds::scenario_test
