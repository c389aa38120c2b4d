// Picks a block's implementation by its number of inputs: Fixed<N> (unrolled, indices inside
// the object) for N = 1..MaxN, General beyond. The variadic blocks (sum, product, logic) use
// it so the major pass runs their common 1-4-input junctions without a loop over a vector;
// each Fixed<N> computes what General does, in the same order. Load time only.
#pragma once

#include <cstddef>
#include <memory>
#include <utility>

#include "engine/kernel/block.hpp"

namespace arfds {

// Fixed<N> is constructed from the arguments as lvalues, General from them forwarded.
template <template <std::size_t> class Fixed, std::size_t MaxN, class General, class... Args>
std::unique_ptr<Block> make_by_arity(std::size_t n_inputs, Args&&... args) {
  std::unique_ptr<Block> made;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((n_inputs == I + 1 && (made = std::make_unique<Fixed<I + 1>>(args...), true)) || ...);
  }(std::make_index_sequence<MaxN>{});
  if (!made) made = std::make_unique<General>(std::forward<Args>(args)...);
  return made;
}

}  // namespace arfds
