// Counts global operator new while `counting` is set: include in exactly one file of a
// test program (it replaces the program's operator new and delete). Under
// AddressSanitizer, which has its own operator new, nothing is replaced and
// kAllocCounting is false: the no-allocation tests then say they were skipped.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define ARFDS_ALLOC_COUNTING 0
#else
#define ARFDS_ALLOC_COUNTING 1
#endif

namespace arfds::test {
inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_allocs{0};
inline constexpr bool kAllocCounting = ARFDS_ALLOC_COUNTING;
}  // namespace arfds::test

#if ARFDS_ALLOC_COUNTING
void* operator new(std::size_t n) {
  if (arfds::test::g_counting.load(std::memory_order_relaxed))
    arfds::test::g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif
