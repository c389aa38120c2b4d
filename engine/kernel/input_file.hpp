// Input files: opened only when they are regular files (a FIFO blocked `arfds check` for
// ever, and /dev/zero or a directory was reported as "no such file"); the diagram limits.
#pragma once

#include <sys/stat.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace arfds {

// Diagrams (docs/hardening.md "Limits"): one YAML file, the expanded diagram's blocks and
// its subsystem instances (an include counted once per place it is included).
inline constexpr std::uintmax_t kMaxDiagramFileBytes = std::uintmax_t{2} << 20;
inline constexpr std::size_t kMaxDiagramBlocks = 100000;
inline constexpr std::size_t kMaxSubsystemInstances = 4096;

// "" when `path` (symbolic links followed) is a regular file; else what it is instead:
// "no such file", "a directory, not a file", "a FIFO (named pipe), not a regular file", ...
inline std::string input_file_problem(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return errno == ENOENT || errno == ENOTDIR ? "no such file" : std::string("cannot open: ") + std::strerror(errno);
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "a directory, not a file";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe), not a regular file";
  if (S_ISCHR(st.st_mode)) return "a character device, not a regular file";
  if (S_ISBLK(st.st_mode)) return "a block device, not a regular file";
  if (S_ISSOCK(st.st_mode)) return "a socket, not a regular file";
  return "not a regular file";
}

}  // namespace arfds
