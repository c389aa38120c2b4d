// Subcommands of `arfds` that live in their own files (apps/cmd_*.cpp) register
// here; apps/arfds.cpp dispatches to them and lists them in its help.
//
//   static const arfds::app::CommandRegistrar reg{"plot", "draw a run's strip charts", &cmd_plot};
//
// A command function gets argc/argv with argv[0] = the command name and returns
// the exit code (0 ok, 1 run failure, 2 usage, 3 input error).
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace arfds::app {

using CommandFn = int (*)(int argc, char** argv);

struct Command {
  std::string summary;
  CommandFn fn;
};

inline std::map<std::string, Command>& commands() {
  static std::map<std::string, Command> c;
  return c;
}

struct CommandRegistrar {
  CommandRegistrar(const std::string& name, const std::string& summary, CommandFn fn) {
    commands()[name] = Command{summary, fn};
  }
};

// True when writing `output` would replace `input` (the same file by another name too):
// `arfds codegen d.yaml --out d.yaml` replaced the diagram with C++.
inline bool replaces_input(const std::string& output, const std::string& input) {
  std::error_code ec;
  return std::filesystem::equivalent(output, input, ec) && !ec;
}

}  // namespace arfds::app
