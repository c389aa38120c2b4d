// Counts global operator new while `counting` is set: include in exactly one file of a
// test program (it replaces the program's operator new and delete).
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace arfds::test {
inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_allocs{0};

}  // namespace arfds::test

void* operator new(std::size_t n) {
  if (arfds::test::g_counting.load(std::memory_order_relaxed))
    arfds::test::g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
