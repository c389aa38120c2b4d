// The README's examples run as written (GUIDE.md): every indented `./build/arfds ...`
// line of README.md, with ./build/arfds replaced by the binary under test, run in a
// scratch folder that has the repository's scenarios/ and models/ (symbolic links), in
// order (the overlay example plots the runs the lines before it made); each must exit 0.
// A line ending in `\` continues on the next. Two kinds run differently, as a user would:
// `console` serves until Ctrl-C (it gets SIGINT after 3 s and must exit 0 cleanly), and
// `diff --git` reads the repository's history, so it runs in the source folder (it writes
// nothing).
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
  const auto strip = [](std::string cmd) {
    if (const auto c = cmd.find("  #"); c != std::string::npos) cmd.erase(c);  // the comment
    while (!cmd.empty() && cmd.back() == ' ') cmd.pop_back();
    return cmd;
  };
  for (std::string line; std::getline(in, line);) {
    const std::string lead = "    ./build/arfds ";
    if (line.rfind(lead, 0) != 0) continue;
    std::string cmd = strip(line.substr(4));
    while (!cmd.empty() && cmd.back() == '\\') {  // continued on the next line
      cmd.pop_back();
      std::string next;
      if (!std::getline(in, next)) break;
      cmd += strip(next.substr(next.find_first_not_of(' ')));
    }
    examples.push_back(cmd.substr(std::string("./build/arfds").size()));
  }
  REQUIRE(examples.size() >= 8);
  for (const auto& args : examples) {
    INFO("./build/arfds" << args);
    const bool serves = args.rfind(" console ", 0) == 0;
    const bool history = args.find(" --git ") != std::string::npos;
    const std::string cmd = "cd '" + (history ? src : work).string() + "' && " +
                            (serves ? "timeout --preserve-status -s INT 3 " : "") + "'" + ARFDS_BINARY + "'" + args +
                            (args.find('>') == std::string::npos ? " > /dev/null" : "") + " 2> '" +
                            (work / "err.txt").string() + "'";
    const int st = std::system(cmd.c_str());
    INFO(arfds::report_test::slurp(work / "err.txt"));
    CHECK((WIFEXITED(st) && WEXITSTATUS(st) == 0));
  }
  // What the examples say they make.
  CHECK(fs::exists(work / "b2.svg"));
  CHECK(fs::file_size(work / "diagram.schema.json") > 1000);  // `arfds schema > ...`
  CHECK(fs::exists(work / "runs/margins/margins.csv"));
  CHECK(fs::exists(work / "runs/a_vs_b/report.html"));
  CHECK_FALSE(fs::exists(work / "runs/a/nominal/plots"));
  CHECK(fs::exists(work / "runs/a/nominal/report.html"));  // its own report, not replaced
  CHECK(fs::exists(work / "runs/c/nominal/plots/strip.png"));
  const std::string manifest = arfds::report_test::slurp(work / "runs/b/nominal/manifest.json");
  CHECK(manifest.find("\"command_line_set\": [{\"name\": \"XOFF\", \"given\": \"1.2in\", \"value\": 0.09999999999999") !=
        std::string::npos);
}
