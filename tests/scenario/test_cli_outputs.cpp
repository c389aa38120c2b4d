// Where the commands write (docs/hardening.md): an output path that is a FIFO, a device or a
// symbolic link, or the input itself; a standard output that cannot be written; a run
// folder for `arfds plot` that is empty or holds a FIFO; a path with a newline in the
// generated C++ comment.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "../common/command.hpp"
#include "scenario_test_util.hpp"

namespace fs = std::filesystem;
using arfds::test::run_command;
using arfds::test::write_file;
using namespace arfds::scenario_test;
using Catch::Contains;

namespace {
const std::string kArfds = ARFDS_BINARY;
const std::string kTiny = std::string(ARFDS_SOURCE_DIR) + "/tests/linear/second_order.yaml";

fs::path fresh(const char* name) {
  const auto d = fs::temp_directory_path() / (std::string(name) + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST_CASE("-o never replaces a FIFO, a device or the input; through a link the target is written", "[cli][output]") {
  const auto d = fresh("arfds_cli_outputs");
  const std::string fifo = (d / "ff").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  auto o = run_command("timeout 20 " + kArfds + " codegen " + kTiny + " --out " + fifo);
  CHECK(o.rc == 1);
  CHECK_THAT(o.text, Contains("a FIFO (named pipe), not a regular file (only a regular file is replaced)"));
  CHECK(fs::is_fifo(fifo));  // it was renamed over: a 37 kB regular file
  o = run_command("timeout 20 " + kArfds + " diagram " + kTiny + " -o " + fifo);
  CHECK(o.rc == 1);
  CHECK(fs::is_fifo(fifo));
  // A character device (as root, /dev/full became a text file): /dev/null stands in for it.
  if (::access("/dev/null", W_OK) == 0) {
    o = run_command(kArfds + " diagram " + kTiny + " -o /dev/null");
    CHECK(o.rc == 1);
    CHECK_THAT(o.text, Contains("a character device, not a regular file"));
    CHECK(fs::is_character_file("/dev/null"));
  }
  // A symbolic link: the link stays, its target gets the file.
  write_file(d / "target.cpp", "// old\n");
  fs::create_symlink("target.cpp", d / "link.cpp");
  o = run_command(kArfds + " codegen " + kTiny + " --out " + (d / "link.cpp").string());
  CHECK(o.rc == 0);
  CHECK(fs::is_symlink(d / "link.cpp"));
  CHECK(slurp(d / "target.cpp").rfind("// Generated from", 0) == 0);
  // The input itself, under another name too: refused, the diagram kept.
  fs::copy_file(kTiny, d / "d.yaml");
  const std::string before = slurp(d / "d.yaml");
  o = run_command(kArfds + " codegen " + (d / "d.yaml").string() + " --out " + (d / "." / "d.yaml").string());
  CHECK(o.rc == 2);
  CHECK_THAT(o.text, Contains("is the diagram itself"));
  o = run_command(kArfds + " diagram " + (d / "d.yaml").string() + " -o " + (d / "d.yaml").string());
  CHECK(o.rc == 2);
  CHECK(slurp(d / "d.yaml") == before);
}

TEST_CASE("a standard output that cannot be written is a failure, not exit 0", "[cli][output]") {
  if (!fs::exists("/dev/full")) return;  // Linux's always-full device
  for (const char* cmd : {" schema", " blocks", " params ", " diagram "}) {
    std::string c = kArfds + cmd;
    if (c.back() == ' ') c += kTiny;
    INFO(c);
    const auto o = run_command("{ " + c + " > /dev/full; }");  // stderr to the pipe, stdout full
    CHECK(o.rc == 1);
    CHECK_THAT(o.text, Contains("arfds: cannot write the standard output"));
  }
  const auto closed = run_command("{ " + kArfds + " blocks >&-; }");
  CHECK(closed.rc == 1);
  CHECK_THAT(closed.text, Contains("arfds: cannot write the standard output"));
}

TEST_CASE("arfds plot: an empty folder is not a run; a FIFO in a run folder is refused at once", "[cli][report]") {
  const auto d = fresh("arfds_cli_plot");
  fs::create_directories(d / "empty");
  auto o = run_command(kArfds + " plot " + (d / "empty").string() + " --no-images");
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Contains("not a run folder (no manifest.json, record.csv, steps.f64 or events.jsonl)"));
  CHECK_FALSE(fs::exists(d / "empty" / "report.html"));
  fs::create_directories(d / "run");
  write_file(d / "run" / "manifest.json", "{}\n");
  REQUIRE(::mkfifo((d / "run" / "record.csv").c_str(), 0644) == 0);
  o = run_command("timeout 20 " + kArfds + " plot " + (d / "run").string() + " --no-images");  // it read for ever
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Contains("record.csv: error: a FIFO (named pipe), not a regular file"));
}

TEST_CASE("arfds codegen: a newline in the diagram's path stays inside the comment", "[cli][codegen]") {
  const auto d = fresh("arfds_cli_codegen");
  const fs::path odd = d / "nl\nname.yaml";
  fs::copy_file(kTiny, odd);
  const auto o = run_command(kArfds + " codegen '" + odd.string() + "' --out " + (d / "t.cpp").string());
  REQUIRE(o.rc == 0);
  const auto l = lines(slurp(d / "t.cpp"));
  REQUIRE(l.size() > 2);
  CHECK(l[0].rfind("// Generated from", 0) == 0);
  CHECK(l[1].rfind("// The pass plan", 0) == 0);  // not the rest of the path, as stray code
}

TEST_CASE("--set of a run option's parameter that the script overrides is refused, not dropped", "[cli][output]") {
  // The script's steps_per_second won, the run flew at 25 steps/s, and the manifest listed
  // `--set SPS=0` as applied.
  const auto d = fresh("arfds_cli_set");
  write_file(d / "m.yaml",
             "diagram: m\nparameters: {SPS: {value: 10, unit: \"-\"}}\nrun_options: {steps_per_second: SPS}\n"
             "blocks:\n  - {name: c, type: constant, params: {value: 1}}\n"
             "  - {name: i, type: integrator, inputs: {u: c}}\n");
  write_file(d / "own.lua", "local r = arfds.load('m.yaml'):run{name = 'r', steps_per_second = 25}\nr:go(1)\n");
  write_file(d / "free.lua", "local r = arfds.load('m.yaml'):run{name = 'r'}\nr:record{signals = {'i.y'}}\nr:go(1)\n");
  auto o = run_command(kArfds + " run " + (d / "own.lua").string() + " --no-plot --set SPS=50 --out " + (d / "a").string());
  CHECK(o.rc == 1);
  CHECK_THAT(o.text, Contains("--set SPS=50: run 'r' sets steps_per_second itself, which would override it"));
  CHECK_FALSE(fs::exists(d / "a" / "r" / "manifest.json"));
  // Where the script leaves it to the parameter, the --set is the rate: 50 steps/s, 51 rows.
  o = run_command(kArfds + " run " + (d / "free.lua").string() + " --no-plot --set SPS=50 --out " + (d / "b").string());
  CHECK(o.rc == 0);
  CHECK(lines(slurp(d / "b" / "r" / "record.csv")).size() == 52);
}
