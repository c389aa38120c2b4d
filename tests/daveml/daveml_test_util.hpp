// Where the NASA DAVE-ML reference files are (reference/daveml), for the tests.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace arfds::test {

inline std::string daveml_dir() {
  const std::string build = std::string(ARFDS_SHARED_DIR) + "/reference/daveml";
  if (std::filesystem::is_directory(build)) return build;
  return "/work/shared/reference/daveml";  // a worktree outside /work/main
}

inline std::vector<std::string> dml_files() {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::directory_iterator(daveml_dir()))
    if (e.path().extension() == ".dml") v.push_back(e.path().string());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace arfds::test
