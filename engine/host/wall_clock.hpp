// Wall-clock limits given in seconds as steady_clock durations.
#pragma once

#include <algorithm>
#include <chrono>

namespace arfds {

// `seconds` (>= 0) as a steady_clock duration. Past 1e9 s (31 years) the nanosecond count
// would overflow, which is undefined (a --case-time-limit of 1e300 failed every case at
// once): a limit that long is 1e9 s, as good as none.
inline std::chrono::steady_clock::duration wall_seconds(double seconds) {
  const double s = std::clamp(seconds, 0.0, 1e9);
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace arfds
