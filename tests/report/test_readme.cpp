// The README's examples run as written (GUIDE.md): every indented `./build/arfds ...`
// line of README.md, with ./build/arfds replaced by the binary under test, run in a
// scratch folder that has the repository's scenarios/ and models/ (symbolic links), in
// order (the overlay example plots the runs the lines before it made); each must exit 0.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/report/report_test_util.hpp"

namespace fs = std::filesystem;

TEST_CASE("readme: every ./build/arfds example runs as written") {
  const fs::path src = ARFDS_SOURCE_DIR;
  const fs::path work = arfds::report_test::fresh_dir("arfds_test_readme", "work");
  for (const char* d : {"scenarios", "models"}) fs::create_directory_symlink(src / d, work / d);
  std::ifstream in(src / "README.md");
  std::vector<std::string> examples;
  for (std::string line; std::getline(in, line);) {
    const std::string lead = "    ./build/arfds ";
    if (line.rfind(lead, 0) != 0) continue;
    std::string cmd = line.substr(4);
    if (const auto c = cmd.find("  #"); c != std::string::npos) cmd.erase(c);  // the comment
    while (!cmd.empty() && cmd.back() == ' ') cmd.pop_back();
    examples.push_back(cmd.substr(std::string("./build/arfds").size()));
  }
  REQUIRE(examples.size() >= 8);
  for (const auto& args : examples) {
    INFO("./build/arfds" << args);
    const std::string cmd = "cd '" + work.string() + "' && '" + ARFDS_BINARY + "'" + args + " > /dev/null 2> err.txt";
    const int st = std::system(cmd.c_str());
    INFO(arfds::report_test::slurp(work / "err.txt"));
    CHECK((WIFEXITED(st) && WEXITSTATUS(st) == 0));
  }
  // What the examples say they make.
  CHECK(fs::exists(work / "b2.svg"));
  CHECK(fs::exists(work / "runs/a_vs_b/report.html"));
  CHECK_FALSE(fs::exists(work / "runs/a/nominal/plots"));
  CHECK(fs::exists(work / "runs/a/nominal/report.html"));  // its own report, not replaced
  CHECK(fs::exists(work / "runs/c/nominal/plots/strip.png"));
  const std::string manifest = arfds::report_test::slurp(work / "runs/b/nominal/manifest.json");
  CHECK(manifest.find("\"command_line_set\": [{\"name\": \"XOFF\", \"given\": \"1.2in\", \"value\": 0.09999999999999") !=
        std::string::npos);
}
