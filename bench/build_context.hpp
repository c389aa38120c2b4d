#pragma once
// Puts the build kind (engine/kernel/build_info.hpp: e.g. "Release+LTO+PGO") in every benchmark
// program's context, printed before its results and stored in its --benchmark_out JSON.
#include <benchmark/benchmark.h>

#include "engine/kernel/build_info.hpp"

namespace arfds::bench {
inline const bool build_context_added = [] {
  benchmark::AddCustomContext("arfds_build", build_kind());
  return true;
}();
}  // namespace arfds::bench
