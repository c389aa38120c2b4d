// Sampling non-feedthrough inputs at the end of the major pass.
//
// A block whose output() does not depend on an input (MODLAG, unit_delay)
// declares that input non-feedthrough, which breaks algebraic loops but lets
// the scheduler evaluate the block before the input's producer: read in
// output(), the value could be the previous pass's. derivatives() runs after
// every block's output() of a pass, so these blocks declare one inert
// continuous state (derivative 0) and capture the input in derivatives() at the
// major pass. (Engine request in the block-library report: a proper
// end-of-major-pass hook would replace this.)
#pragma once

#include "engine/block_setup.hpp"

namespace arfds {
inline void declare_major_sampler(BlockSetup& s) { s.continuous_states(1); }
}  // namespace arfds
