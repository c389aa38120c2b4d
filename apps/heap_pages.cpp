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
  // The break moved up to a 2 MB boundary first, so that the whole reservation can be huge
  // pages (malloc takes the gap for another program's sbrk and starts its top anew there).
  const auto brk0 = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t pad = ((brk0 + kHuge - 1) & ~(kHuge - 1)) - brk0;
  if (pad && sbrk(static_cast<intptr_t>(pad)) == reinterpret_cast<void*>(-1)) return;
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // Makes the heap grow by the reservation now (volatile: a malloc/free pair with nothing
  // between is otherwise removed by the compiler).
  void* volatile p = std::malloc(256 << 10);
  std::free(p);
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t from = (before + kHuge - 1) & ~(kHuge - 1);
  if (after > from + kHuge) madvise(reinterpret_cast<void*>(from), (after - from) & ~(kHuge - 1), MADV_HUGEPAGE);
#endif
}

}  // namespace arfds
