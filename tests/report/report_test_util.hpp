// Helpers of the report tests: a file's bytes, and an emptied scratch folder per test
// program run (under the temp directory, named by `program` and the process id).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include "../scenario/scenario_test_util.hpp"

namespace arfds::report_test {

using scenario_test::slurp;  // a file's bytes

inline std::filesystem::path fresh_dir(const std::string& program, const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / (program + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace arfds::report_test
