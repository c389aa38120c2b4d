// Linear analysis (linear/) differentiates a step of a run with respect to the discrete
// state that blocks carry from one step to the next in their work areas (an actuator's
// position, a convolution filter's x(t_k) and stored input terms). A block type that has
// such state registers a function naming those doubles; a block of any other type keeps
// its discrete state fixed at the operating point. Registered from static initialisers,
// like block types; nothing on the per-step path reads this table.
#pragma once

#include <cstddef>
#include <map>
#include <string>

#include "engine/kernel/block.hpp"
#include "engine/kernel/context.hpp"

namespace arfds {

// Writes up to `max` pointers into the block's work area to `out`; returns how many the
// block has.
using DiscreteStateFn = std::size_t (*)(const Block& block, Context& ctx, double** out, std::size_t max);

inline std::map<std::string, DiscreteStateFn>& discrete_state_table() {
  static std::map<std::string, DiscreteStateFn> t;
  return t;
}

struct DiscreteStateRegistrar {
  DiscreteStateRegistrar(const std::string& type, DiscreteStateFn fn) { discrete_state_table()[type] = fn; }
};

}  // namespace arfds
