// Compiled tapes: straight-line C++ for the runs of lowered operations of a pass plan
// (engine/kernel/lowered.hpp), written by `arfds codegen` and built into the program. A run's tape
// uses its compiled function when one was registered for exactly its operations (the same
// codes, indices and constants); any other tape -- an edited diagram, a plan a parameter
// or an override changed, a user's own model -- is interpreted by run_ops. Both give the
// same bits: the generated code calls the same kernels in the same order.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/kernel/lowered.hpp"

namespace arfds {

using CompiledTapeFn = void (*)(double* sig, const double* params);

struct CompiledTape {
  const LoweredOp* ops;
  std::size_t n_ops;
  CompiledTapeFn fn;
};

// Registers compiled tapes (from a generated file's static initialiser).
struct CompiledTapeRegistrar {
  CompiledTapeRegistrar(const CompiledTape* tapes, std::size_t n);
};

// The compiled function for exactly these operations, or null.
CompiledTapeFn find_compiled_tape(const std::vector<LoweredOp>& ops);

// The C++ source of a generated file holding `tapes` (`what` goes into its header comment).
// Tapes whose constants are not finite are left out (interpreted).
std::string compiled_tapes_source(const std::vector<std::vector<LoweredOp>>& tapes,
                                  const std::string& what);

}  // namespace arfds
