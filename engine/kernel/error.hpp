// Errors users see: one message, with the file, line and column where the
// problem is and the block path it concerns.
#pragma once

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace arfds {

// The largest input file (diagram, table) a loader reads; larger ones are
// refused with a LoadError before anything is read.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{64} << 20;

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based; 0 = unknown
  std::string str() const {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
      s.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
    }
    return s;
  }
};

// A diagram, table, vehicle or scenario file is wrong.
class LoadError : public std::runtime_error {
 public:
  LoadError(SourceLocation where, const std::string& block_path, const std::string& message)
      : std::runtime_error(format(where, block_path, message)),
        where_(std::move(where)),
        block_path_(block_path),
        message_(message) {}
  const SourceLocation& where() const { return where_; }
  const std::string& block_path() const { return block_path_; }
  const std::string& bare_message() const { return message_; }

 private:
  static std::string format(const SourceLocation& w, const std::string& b,
                            const std::string& m) {
    std::string s = w.str() + ": error: ";
    if (!b.empty()) s += "block '" + b + "': ";
    return s + m;
  }
  SourceLocation where_;
  std::string block_path_;
  std::string message_;
};

// Several problems found in one load (`Diagram::check`): what() lists them all,
// one per line; the first is also this error's own location.
class LoadErrors : public LoadError {
 public:
  explicit LoadErrors(std::vector<LoadError> all)
      : LoadError(all.front().where(), all.front().block_path(), all.front().bare_message()),
        all_(std::move(all)) {
    for (const auto& e : all_) text_ += (text_.empty() ? "" : "\n") + std::string(e.what());
  }
  const char* what() const noexcept override { return text_.c_str(); }
  const std::vector<LoadError>& all() const { return all_; }

 private:
  std::vector<LoadError> all_;
  std::string text_;
};

// A run went wrong (NaN, bad parameter value at run start...).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A signal or state became NaN or infinite (Simulation::check_finite). Every
// value before it was finite: a run keeps its files up to the last finite state.
class NumericalFault : public RunError {
 public:
  using RunError::RunError;
};

// The wall-clock limit (`arfds run --time-limit S`) was reached.
class TimeLimitError : public RunError {
 public:
  using RunError::RunError;
};
inline std::string time_limit_message(double seconds) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", seconds);
  return std::string("time limit of ") + b + " s reached";
}

}  // namespace arfds
