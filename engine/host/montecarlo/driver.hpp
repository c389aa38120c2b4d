// Runs a dispersion study: the runs still to do (not in the journal) go to a
// pool of threads, each with its own CaseRunner, and -- under MPI -- are dealt
// round-robin over the ranks; rank 0 gathers the rows and writes the result
// files. The rows depend only on (seed, run index), so the files are the same
// however the study was spread.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "engine/host/montecarlo/distributed.hpp"

namespace arfds::mc {

struct StudyOptions {
  std::filesystem::path script, out_dir;
  std::uint64_t runs = 0, seed = 0;
  unsigned jobs = 0;                    // 0 = hardware threads
  std::vector<std::uint64_t> only;      // re-run just these (always recomputed)
  unsigned shard_i = 0, shard_n = 0;    // shard i of n (1-based), 0 = all
  std::set<std::uint64_t> keep_history;
  bool quiet = false;       // the script's print() prints nothing
  bool progress = false;    // a progress line on stderr
  // Wall clock per case, seconds; 0 = none. A case past it is a failed row.
  static constexpr double kDefaultCaseTimeLimitSeconds = 600.0;
  double case_time_limit_s = kDefaultCaseTimeLimitSeconds;
  // Polled between steps and between cases (any thread): true stops the study -- the
  // cases in flight are dropped (not journaled), no result files are written, and the
  // outcome is exit_code 130, error "interrupted". The journal keeps the finished rows.
  std::function<bool()> cancelled;
};

struct StudyOutcome {
  int exit_code = 0;  // 0 ok (failed runs are results, not errors), 1 failure, 3 input error
  std::string error;
  std::uint64_t ran = 0, resumed = 0, failures = 0, rows = 0;
  bool complete = false;
  double wall_s = 0.0;
  // Cases still running in C code (a backtracking string.find) past their time limit
  // plus a grace: each is a failed row in the journal and the result files, but its
  // thread cannot be stopped; the caller must end the process (_exit), non-zero.
  std::vector<std::uint64_t> stuck;
};

StudyOutcome run_study(const StudyOptions& o, Distributed* dist);

// `arfds montecarlo-merge`: rows of the same study from several folders
// (shards) into the result files in `out` (a folder of its own or one of them).
StudyOutcome merge_studies(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out);

}  // namespace arfds::mc
