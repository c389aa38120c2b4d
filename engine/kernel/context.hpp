// Per-run mutable values. Everything a run changes lives here, sized once when
// the run starts; the per-step path never allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace arfds {

// Work areas are aligned to this (blocks keep small POD structs there).
inline constexpr std::size_t kWorkAlign = 16;

struct AlignedBytes {
  std::vector<std::max_align_t> storage;  // max_align_t gives >= 16-byte alignment
  void resize(std::size_t bytes) {
    storage.assign((bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t), {});
  }
  unsigned char* data() { return reinterpret_cast<unsigned char*>(storage.data()); }
  const unsigned char* data() const {
    return reinterpret_cast<const unsigned char*>(storage.data());
  }
  std::size_t size() const { return storage.size() * sizeof(std::max_align_t); }
};

struct Context {
  double t = 0.0;       // simulated time of the current pass, s
  double h = 0.0;       // integration step, s
  std::int64_t step = 0;  // index of the current step (t_n = t0 + step*h)
  int pass = 0;         // 0 = major pass at the completed state
  bool major() const { return pass == 0; }

  std::vector<double> sig;     // every signal value, indexed by signal id
  std::vector<double> params;  // every run parameter, indexed by parameter id
  std::vector<double> x;       // continuous state (stage value during a pass)
  std::vector<double> xdot;    // derivatives written by blocks during a pass
  AlignedBytes work;           // blocks' discrete state and per-run constants
  // Per-run objects that cannot live in the work area (a compiled expression
  // parser bound to this run's signal addresses); created in Block::init().
  std::vector<std::shared_ptr<void>> objects;
};

}  // namespace arfds
