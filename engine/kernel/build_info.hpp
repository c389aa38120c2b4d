#pragma once
// Which build this program is: its CMake build type and the optimisations that change its
// speed but not its results (link-time, profile-guided), or the instrumentation that changes
// both speed and checks (sanitizers). `arfds --version` and the benchmarks print it, so a
// figure always says which build it came from.

namespace arfds {

// e.g. "Release+LTO", "Release+LTO+PGO", "Release+PGO-instrumented", "RelWithDebInfo+ASan+UBSan".
const char* build_kind();

}  // namespace arfds
