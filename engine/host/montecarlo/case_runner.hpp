// One worker of a dispersion study: its own sandboxed Lua state (Lua states
// are not thread-safe) running the study script, sharing the loaded diagrams
// (immutable, thread-safe) with the other workers. run() flies one case and
// turns whatever happens -- a stop reason, a RunError (NaN), a script error --
// into a Row; nothing a case does stops the study.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/host/montecarlo/results.hpp"
#include "engine/host/montecarlo/study.hpp"

namespace arfds {
struct LuaHost;
class Diagram;
}

namespace arfds::mc {

// The study script could not be loaded or its study table is wrong.
struct StudyLoadError : std::runtime_error {
  int exit_code;  // 3 input error, 1 otherwise
  StudyLoadError(const std::string& m, int code) : std::runtime_error(m), exit_code(code) {}
};

using ModelMap = std::map<std::string, std::shared_ptr<const Diagram>>;

class CaseRunner {
 public:
  // Runs the script's top level in a new state whose scratch output folder is
  // `work_dir`; `models` are diagrams already loaded (shared, not reloaded).
  CaseRunner(const std::filesystem::path& script, const std::filesystem::path& work_dir, const ModelMap& models,
             bool quiet);
  ~CaseRunner();
  CaseRunner(const CaseRunner&) = delete;
  CaseRunner& operator=(const CaseRunner&) = delete;

  // The study table, read and checked against the loaded models.
  StudySpec read_spec() const;
  const ModelMap& models() const;

  // One case: inputs drawn from (seed, run) alone. With `history_dir`
  // non-empty the case is told to record (c.history) and its run folders are
  // moved to history_dir/<run name>.
  Row run(const StudySpec& spec, std::uint64_t seed, std::uint64_t run,
          const std::filesystem::path& history_dir);

  // Wall-clock limit per case, seconds (0 = none): past it the case is a failed row
  // ("error: ... time limit of S s reached"), and the study goes on.
  void set_case_time_limit(double seconds);
  // Polled between steps: true ends the case being flown with an error ("interrupted").
  void set_cancel(std::function<bool()> cancelled);

 private:
  struct Impl;
  std::unique_ptr<Impl> p_;
};

std::string run_name(std::uint64_t run);  // "run000042"

}  // namespace arfds::mc
