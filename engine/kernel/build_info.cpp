#include "engine/kernel/build_info.hpp"

// ARFDS_BUILD_KIND is set on this file only (CMakeLists.txt), so changing the build kind
// recompiles one file, not the engine.
#ifndef ARFDS_BUILD_KIND
#define ARFDS_BUILD_KIND "unknown"
#endif

namespace arfds {

const char* build_kind() { return ARFDS_BUILD_KIND; }

}  // namespace arfds
