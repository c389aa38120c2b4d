// `arfds check --watch`: an edit of an included file (a subsystem in a sub-folder) is
// re-checked and its problem printed; fixing it prints ok again; SIGINT ends it with exit 0.
// The time from the save to the message is printed (a figure, not a pass criterion: timed
// assertions do not belong in unit tests on a shared machine).
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "tests/editing/editing_util.hpp"

using namespace arfds::editing_test;
using Catch::Contains;
using Clock = std::chrono::steady_clock;

namespace {

// Waits until `file` contains `text` `count` times; returns the wait in ms, or -1 after 10 s.
double wait_for(const std::filesystem::path& file, const std::string& text, int count) {
  const auto t0 = Clock::now();
  while (Clock::now() - t0 < std::chrono::seconds(10)) {
    const std::string s = read_file(file);
    int n = 0;
    for (auto p = s.find(text); p != std::string::npos; p = s.find(text, p + 1)) ++n;
    if (n >= count) return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return -1.0;
}

pid_t start_watch(const std::filesystem::path& file, const std::filesystem::path& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(ARFDS_BINARY, ARFDS_BINARY, "check", "--watch", file.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// SIGINT, then the exit status (-1 if it had to be killed).
int interrupt(pid_t pid) {
  kill(pid, SIGINT);
  int status = 0;
  for (int i = 0; i < 500; ++i) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

}  // namespace

TEST_CASE("arfds check --watch re-checks when an included file is saved, and stops on Ctrl-C", "[watch]") {
  TempDir t("watch");
  std::filesystem::create_directories(t.dir / "sub");
  const auto top = t.write("top.yaml",
                           "diagram: top\ninputs: [u]\nsubsystems:\n  - {name: s, file: sub/s.yaml, inputs: {x: u}}\n"
                           "outputs: {y: s.y}\n");
  const std::string good = "diagram: s\ninputs: [x]\nblocks:\n  - {name: g, type: gain, inputs: [x], params: {k: 2}}\noutputs: {y: g.y}\n";
  t.write("sub/s.yaml", good);
  const auto out = t.dir / "out.txt";
  const pid_t pid = start_watch(top, out);
  REQUIRE(pid > 0);
  CHECK(wait_for(out, "top.yaml: ok", 1) >= 0.0);
  // A mistake in the included file (written in place, as most editors do).
  t.write("sub/s.yaml", "diagram: s\ninputs: [x]\nblocks:\n  - {name: g, type: gain, inputs: [x], params: {k: K_NOPE}}\noutputs: {y: g.y}\n");
  const double ms_bad = wait_for(out, "K_NOPE", 1);
  CHECK(ms_bad >= 0.0);
  // Fixed again, saved by renaming a new file over it (as Vim and VS Code can).
  t.write("sub/s.yaml.new", good);
  std::filesystem::rename(t.dir / "sub/s.yaml.new", t.dir / "sub/s.yaml");
  const double ms_ok = wait_for(out, "top.yaml: ok", 2);
  CHECK(ms_ok >= 0.0);
  std::printf("check --watch: save -> problem printed in %.1f ms, save -> ok in %.1f ms\n", ms_bad, ms_ok);
  const std::string text = read_file(out);
  INFO(text);
  CHECK_THAT(text, Contains("sub/s.yaml:4:") && Contains("'K_NOPE'"));
  // Ctrl-C: a clean exit 0.
  CHECK(interrupt(pid) == 0);
}

TEST_CASE("arfds check --watch follows the diagrams a scenario loads", "[watch]") {
  TempDir t("watch_lua");
  std::filesystem::create_directories(t.dir / "parts");
  t.write("m.yaml", "diagram: m\ninputs: [u]\nsubsystems:\n  - {name: a, file: parts/a.yaml, inputs: {x: u}}\n");
  t.write("parts/a.yaml", "diagram: a\ninputs: [x]\nblocks:\n  - {name: g, type: gain, inputs: [x], params: {k: 1}}\n");
  const auto lua = t.write("s.lua", "local m = arfds.load('m.yaml')\nreturn m:run{}:go(1)\n");
  const auto out = t.dir / "out.txt";
  const pid_t pid = start_watch(lua, out);
  REQUIRE(pid > 0);
  CHECK(wait_for(out, "s.lua: ok", 1) >= 0.0);
  t.write("parts/a.yaml", "diagram: a\ninputs: [x]\nblocks:\n  - {name: g, type: gian, inputs: [x], params: {k: 1}}\n");
  CHECK(wait_for(out, "unknown block type 'gian'", 1) >= 0.0);
  CHECK(interrupt(pid) == 0);
  const Run none = run(std::string("'") + ARFDS_BINARY + "' check --watch");
  CHECK(none.rc == 2);
}

TEST_CASE("arfds check --watch checks a diagram whose subsystem file is a FIFO instead of waiting on it", "[watch]") {
  // The watcher read every file the diagram names with a blocking open: a FIFO held it before
  // its first check, printing nothing.
  TempDir t("watch_fifo");
  const auto top = t.write("top.yaml", "diagram: top\ninputs: [u]\nsubsystems:\n  - {name: s, file: s.yaml, inputs: {x: u}}\n");
  REQUIRE(::mkfifo((t.dir / "s.yaml").c_str(), 0600) == 0);
  const auto out = t.dir / "out.txt";
  const pid_t pid = start_watch(top, out);
  REQUIRE(pid > 0);
  CHECK(wait_for(out, "a FIFO (named pipe), not a regular file", 1) >= 0.0);
  INFO(read_file(out));
  CHECK_THAT(read_file(out), Contains("top.yaml:4:"));
  CHECK(interrupt(pid) == 0);
}
