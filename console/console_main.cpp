// The `arfds-console` program: `arfds console ...` execs it (apps/cmd_console_exec.cpp),
// so that the web server's libraries (cpp-httplib and the OpenSSL, zlib and brotli it
// links) are loaded only by the console and not by every `arfds` command.
#include <cstdio>

#include "apps/commands.hpp"

int main(int argc, char** argv) {
  const auto it = arfds::app::commands().find("console");  // console/cmd_console.cpp
  if (it == arfds::app::commands().end()) {
    std::fprintf(stderr, "arfds-console: built without the console command\n");
    return 1;
  }
  static char name[] = "console";
  if (argc > 0) argv[0] = name;
  return it->second.fn(argc, argv);
}
