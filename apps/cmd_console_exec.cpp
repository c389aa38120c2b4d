// `arfds console ...`: runs the `arfds-console` program beside this one (console/
// console_main.cpp) in this process (exec: the same pid, stdin/stdout and signals), so
// that no other command pays for loading the web server's libraries at start-up.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "apps/commands.hpp"

namespace {

int cmd_console_exec(int argc, char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::fprintf(stderr, "arfds: console: cannot find this program's folder: %s\n", ec.message().c_str());
    return 1;
  }
  const std::string prog = (self.parent_path() / "arfds-console").string();
  std::vector<char*> args;
  args.push_back(const_cast<char*>(prog.c_str()));
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  std::fflush(nullptr);
  ::execv(prog.c_str(), args.data());
  std::fprintf(stderr, "arfds: console: cannot run %s: %s (build the arfds-console target)\n", prog.c_str(),
               std::strerror(errno));
  return 1;
}

const arfds::app::CommandRegistrar reg{"console", "fly a scenario live from a web page (docs/console.md)",
                                       &cmd_console_exec};

}  // namespace
