// `arfds check --watch FILE...`: check the files, then again on every save of one of them or
// of a file they include (subsystems, parameters_from, a block's file parameters, the
// diagrams a scenario loads), until Ctrl-C. Linux inotify.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace arfds::app {

// `check` checks one file and prints its problems (or "ok"); returns its exit code.
// Returns 0 after SIGINT or SIGTERM, 3 when nothing can be watched.
int watch_checks(const std::vector<std::string>& files, const std::function<int(const std::string&)>& check);

// The files `file` reads, itself first (a best effort from the YAML and Lua text: what a
// watcher must follow; missing files included).
std::vector<std::string> watched_files(const std::string& file);

}  // namespace arfds::app
