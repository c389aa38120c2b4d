#include "daveml/tape.hpp"

#include <cmath>
#include <limits>

namespace arfds::daveml {

double run_tape(const Op* ops, std::uint32_t n, const double* vars, double* stack) {
  double* sp = stack;  // next free slot
  std::uint32_t pc = 0;
  while (pc < n) {
    const Op& op = ops[pc++];
    switch (op.code) {
      case OpCode::Var: *sp++ = vars[op.a]; break;
      case OpCode::Const: *sp++ = op.k; break;
#define ARFDS_BIN(CODE, EXPR)  \
  case OpCode::CODE: {         \
    const double b = *--sp;    \
    const double a = sp[-1];   \
    sp[-1] = (EXPR);           \
    break;                     \
  }
      ARFDS_BIN(Add, a + b)
      ARFDS_BIN(Sub, a - b)
      ARFDS_BIN(Mul, a * b)
      ARFDS_BIN(Div, a / b)
      ARFDS_BIN(Pow, std::pow(a, b))
      ARFDS_BIN(Atan2, std::atan2(a, b))
      ARFDS_BIN(Min, std::fmin(a, b))
      ARFDS_BIN(Max, std::fmax(a, b))
      ARFDS_BIN(Lt, a < b ? 1.0 : 0.0)
      ARFDS_BIN(Le, a <= b ? 1.0 : 0.0)
      ARFDS_BIN(Gt, a > b ? 1.0 : 0.0)
      ARFDS_BIN(Ge, a >= b ? 1.0 : 0.0)
      ARFDS_BIN(Eq, a == b ? 1.0 : 0.0)
      ARFDS_BIN(Ne, a != b ? 1.0 : 0.0)
      ARFDS_BIN(And, (a != 0.0 && b != 0.0) ? 1.0 : 0.0)
      ARFDS_BIN(Or, (a != 0.0 || b != 0.0) ? 1.0 : 0.0)
      ARFDS_BIN(Xor, ((a != 0.0) != (b != 0.0)) ? 1.0 : 0.0)
#undef ARFDS_BIN
#define ARFDS_UN(CODE, EXPR) \
  case OpCode::CODE: {       \
    const double a = sp[-1]; \
    sp[-1] = (EXPR);         \
    break;                   \
  }
      ARFDS_UN(Neg, -a)
      ARFDS_UN(Abs, std::fabs(a))
      ARFDS_UN(Sin, std::sin(a))
      ARFDS_UN(Cos, std::cos(a))
      ARFDS_UN(Tan, std::tan(a))
      ARFDS_UN(Asin, std::asin(a))
      ARFDS_UN(Acos, std::acos(a))
      ARFDS_UN(Atan, std::atan(a))
      ARFDS_UN(Sinh, std::sinh(a))
      ARFDS_UN(Cosh, std::cosh(a))
      ARFDS_UN(Tanh, std::tanh(a))
      ARFDS_UN(Sqrt, std::sqrt(a))
      ARFDS_UN(Exp, std::exp(a))
      ARFDS_UN(Ln, std::log(a))
      ARFDS_UN(Log10, std::log10(a))
      ARFDS_UN(Floor, std::floor(a))
      ARFDS_UN(Ceil, std::ceil(a))
      ARFDS_UN(Not, a == 0.0 ? 1.0 : 0.0)
#undef ARFDS_UN
      case OpCode::JumpIfFalse:
        if (*--sp == 0.0) pc = op.a;
        break;
      case OpCode::Jump: pc = op.a; break;
    }
  }
  return sp > stack ? sp[-1] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace arfds::daveml
