// libFuzzer harness: the long-format CSV table loader (TableND::load_csv) must
// never crash, hang or allocate without bound on any input; every rejection is
// a LoadError. A table that loads is evaluated inside, at and beyond its
// breakpoints (the clamped path) and must give finite values.
//
// load_csv reads a path, so each input goes to a per-process temporary file
// (in /dev/shm when it exists: no disk traffic at ~10^4 exec/s).
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "blocks/table_nd.hpp"
#include "engine/kernel/error.hpp"

namespace {

const std::string& temp_path() {
  static const std::string p = [] {
    namespace fs = std::filesystem;
    const fs::path dir = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    return (dir / ("arfds_fuzz_table_" + std::to_string(::getpid()) + ".csv")).string();
  }();
  return p;
}

struct RemoveAtExit {
  ~RemoveAtExit() { std::remove(temp_path().c_str()); }
} remove_at_exit;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  std::FILE* f = std::fopen(temp_path().c_str(), "wb");
  if (!f) std::abort();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const arfds::TableND t = arfds::TableND::load_csv(temp_path());
    double lo[arfds::TableND::kMaxDims], hi[arfds::TableND::kMaxDims], mid[arfds::TableND::kMaxDims];
    for (std::size_t k = 0; k < t.dims(); ++k) {
      const auto& b = t.breakpoints(k);
      // The next doubles beyond the ends (b - 1 == b for |b| > 2^53) and an
      // overflow-free midpoint.
      lo[k] = std::nextafter(b.front(), -HUGE_VAL);
      hi[k] = std::nextafter(b.back(), HUGE_VAL);
      mid[k] = 0.5 * b.front() + 0.5 * b.back();
    }
    std::uint64_t n = 0;
    const double v[3] = {t.eval_counted(lo, n), t.eval_counted(hi, n), t.eval(mid)};
    // Values are finite (the loader rejects others) and interpolation is a convex
    // combination, so results stay finite unless the values overflow in the
    // difference hi - lo (|v| near DBL_MAX): skip that legitimate case.
    bool huge = false;
    for (double x : t.values()) huge |= std::fabs(x) > 1e300;
    for (double x : v)
      if (!huge && !std::isfinite(x)) std::abort();
    if (n != 2) std::abort();  // both clamped lookups counted
  } catch (const arfds::LoadError&) {
  }
  return 0;
}
