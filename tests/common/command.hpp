// A command run through the shell, its exit code and its output (stdout and stderr), for
// tests that drive the `arfds` binary as a user would.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace arfds::test {

struct CommandOutput {
  int rc = -1;       // the exit code; -1 if it did not exit (a signal)
  std::string text;  // stdout and stderr
};

inline CommandOutput run_command(const std::string& cmd) {
  CommandOutput o;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return o;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) o.text.append(buf, n);
  const int st = ::pclose(p);
  o.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return o;
}

}  // namespace arfds::test
