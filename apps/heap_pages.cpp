#include "apps/heap_pages.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace arfds {

void use_large_heap_pages() {
#if defined(__linux__) && defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  if (const char* e = std::getenv("ARFDS_HEAP_PAGES"); e && std::strcmp(e, "0") == 0) return;
  constexpr std::size_t kReserve = std::size_t{64} << 20, kHuge = std::size_t{2} << 20;
  // Blocks up to 32 MiB from the heap (not each its own mmap, faulted in afresh), the
  // heap grown 64 MiB at a time and never trimmed back while the process runs.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TOP_PAD, static_cast<int>(kReserve));
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // The reservation must be untouched when it is advised: a 2 MB range with one 4 KB page
  // already faulted in stays 4 KB pages (about 500 faults more, the first 2 MB of heap a
  // load fills). The probe below makes malloc grow the heap; malloc writes the probe's chunk
  // header at the break and the top chunk's header just past the probe. So the break is
  // first moved to kProbe + 4 KB below a 2 MB boundary: both writes land below it, and the
  // reservation is advised from the boundary. (malloc takes the break moved under it for
  // another program's sbrk and starts its top afresh there.)
  constexpr std::size_t kProbe = std::size_t{256} << 10, kPage = 4096;
  const auto brk0 = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t boundary = (brk0 + kProbe + 2 * kPage + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t pad = boundary - kProbe - kPage - brk0;
  if (pad && sbrk(static_cast<intptr_t>(pad)) == reinterpret_cast<void*>(-1)) return;
  // Makes the heap grow by the reservation now (volatile: a malloc/free pair with nothing
  // between is otherwise removed by the compiler).
  void* volatile p = std::malloc(kProbe);
  std::free(p);
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (after > boundary + kHuge) madvise(reinterpret_cast<void*>(boundary), (after - boundary) & ~(kHuge - 1), MADV_HUGEPAGE);
#endif
}

}  // namespace arfds
