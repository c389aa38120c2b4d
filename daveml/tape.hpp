// An index-based expression tape: a DAVE-ML MathML calculation compiled at load into
// postfix operations on a value stack, with jumps for piecewise. Evaluation reads the
// model's variables by index and writes nothing but the stack: no strings, no allocation.
#pragma once

#include <cstdint>
#include <vector>

namespace arfds::daveml {

enum class OpCode : std::uint8_t {
  Var,      // push vars[a]
  Const,    // push k
  Add, Sub, Mul, Div, Pow, Atan2, Min, Max,   // binary: pop b, pop a, push a op b
  Lt, Le, Gt, Ge, Eq, Ne, And, Or, Xor,       // binary, 1.0 true / 0.0 false
  Neg, Abs, Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Sqrt, Exp, Ln, Log10,
  Floor, Ceil, Not,                           // unary
  JumpIfFalse,  // pop c; if c == 0 jump to a
  Jump,         // jump to a
};

struct Op {
  OpCode code;
  std::uint32_t a = 0;  // variable index or jump target
  double k = 0.0;       // constant
};

// One compiled calculation: ops[begin, end) of the model's tape.
struct Tape {
  std::vector<Op> ops;
  std::uint32_t max_depth = 0;  // stack slots it needs
};

// Runs ops[0, n) with the stack at `stack` (max_depth slots); returns the top.
double run_tape(const Op* ops, std::uint32_t n, const double* vars, double* stack);

}  // namespace arfds::daveml
