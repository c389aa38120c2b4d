// Lowered outputs: a generic block whose output() is one arithmetic step on its inputs
// (a sum, a gain, a limiter...) can describe that step as a LoweredOp (Block::lower). The
// pass plan then runs a run of such blocks as one engine entry, a tape: interpreted by
// run_ops below, or as straight-line code compiled from the plan (engine/kernel/compiled_tapes.hpp,
// `arfds codegen`), where the signal indices are literals and values stay in registers
// between blocks (docs/architecture.md, "Compiled pass plans").
//
// The arithmetic of each operation is one kernel in namespace `lowered`; the blocks' own
// output() calls the same kernels, so a block, its interpreted operation and its compiled
// operation give the same bits.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace arfds {

namespace lowered {
// acc = bias, then acc += c_i * u_i in input order (sum, 1-3 inputs).
inline double affine1(double bias, double c0, double u0) {
  double acc = bias;
  acc += c0 * u0;
  return acc;
}
inline double affine2(double bias, double c0, double u0, double c1, double u1) {
  double acc = bias;
  acc += c0 * u0;
  acc += c1 * u1;
  return acc;
}
inline double affine3(double bias, double c0, double u0, double c1, double u1, double c2, double u2) {
  double acc = bias;
  acc += c0 * u0;
  acc += c1 * u1;
  acc += c2 * u2;
  return acc;
}
// acc = k, then acc *= u_i in input order (product, 1-2 inputs).
inline double prod1(double k, double u0) {
  double acc = k;
  acc *= u0;
  return acc;
}
inline double prod2(double k, double u0, double u1) {
  double acc = k;
  acc *= u0;
  acc *= u1;
  return acc;
}
inline double gain(double k, double u) { return k * u; }
// Listing LIMIT (000006-000016): VARI < VMIN -> VMIN, VARI > VMAX -> VMAX. NaN passes.
inline double limit(double v, double vmin, double vmax) {
  if (v < vmin) return vmin;
  if (v > vmax) return vmax;
  return v;
}
// a/b with |b| floored at eps (the sign of b kept; b = 0 counts as positive).
inline double divide(double a, double b, double eps) {
  if (std::fabs(b) < eps) b = b < 0.0 ? -eps : eps;
  return a / b;
}
inline double select(double cond, double a, double b) { return cond != 0.0 ? a : b; }
inline double prod3(double k, double u0, double u1, double u2) {
  double acc = k;
  acc *= u0;
  acc *= u1;
  acc *= u2;
  return acc;
}
// Booleans are 1.0 / 0.0; an input is true when it is not 0.
inline double truth(bool r) { return r ? 1.0 : 0.0; }
inline double lt(double a, double b) { return truth(a < b); }
inline double le(double a, double b) { return truth(a <= b); }
inline double gt(double a, double b) { return truth(a > b); }
inline double ge(double a, double b) { return truth(a >= b); }
inline double eq(double a, double b) { return truth(a == b); }
inline double ne(double a, double b) { return truth(a != b); }
inline double and2(double a, double b) { return truth(a != 0.0 && b != 0.0); }
inline double and3(double a, double b, double c) { return truth(a != 0.0 && b != 0.0 && c != 0.0); }
inline double or2(double a, double b) { return truth(a != 0.0 || b != 0.0); }
inline double or3(double a, double b, double c) { return truth(a != 0.0 || b != 0.0 || c != 0.0); }
inline double xor2(double a, double b) { return truth((a != 0.0) != (b != 0.0)); }
inline double xor3(double a, double b, double c) { return truth(((a != 0.0) != (b != 0.0)) != (c != 0.0)); }
inline double not1(double a) { return truth(a == 0.0); }
// max / min in input order; a NaN input propagates.
inline double max2(double a, double b) { return b > a || b != b ? b : a; }
inline double max3(double a, double b, double c) { return max2(max2(a, b), c); }
inline double min2(double a, double b) { return b < a || b != b ? b : a; }
inline double min3(double a, double b, double c) { return min2(min2(a, b), c); }
inline double abs(double u) { return std::fabs(u); }
// |y| <= bound (bound < 0 is treated as 0): the f(delta_e) aileron limit 005211-005236.
inline double variable_limit(double v, double bound) {
  const double b = bound > 0.0 ? bound : 0.0;
  return limit(v, -b, b);
}
// Dead zone of half-width w that subtracts it outside (like ERPHLM = ABPHI - 3 at 004315).
inline double deadband(double u, double w) {
  if (u > w) return u - w;
  if (u < -w) return u + w;
  return u == u ? 0.0 : u;  // NaN passes
}
// Trigonometry with the block's unit scales: fn(u * in_scale) * out_scale (1.0 for radians,
// a multiplication by 1.0 being exact).
inline double sin(double u, double si, double so) { return std::sin(u * si) * so; }
inline double cos(double u, double si, double so) { return std::cos(u * si) * so; }
inline double tan(double u, double si, double so) { return std::tan(u * si) * so; }
inline double asin(double u, double si, double so) { return std::asin(u * si) * so; }
inline double acos(double u, double si, double so) { return std::acos(u * si) * so; }
inline double atan(double u, double si, double so) { return std::atan(u * si) * so; }
inline double atan2(double a, double b, double si, double so) { return std::atan2(a * si, b) * so; }
inline double sqrt(double u) { return std::sqrt(u); }
inline double exp(double u) { return std::exp(u); }
inline double log(double u) { return std::log(u); }
inline double log10(double u) { return std::log10(u); }
}  // namespace lowered

// The operations, one line each: the code and its value, written over the operands IN_A,
// IN_B, IN_C (signals a, b, c), PAR_0, PAR_1 (the run's parameters p0, p1) and K_0..K_3 (the
// block's constants k). run_ops below evaluates the expression; `arfds codegen` writes it
// with the operands as literals (engine/kernel/compiled_tapes.cpp). A new operation is a kernel above,
// a line here and a Block::lower that emits it.
#define ARFDS_LOWERED_OPS(X)                                         \
  X(Affine1, lowered::affine1(K_3, K_0, IN_A))                       \
  X(Affine2, lowered::affine2(K_3, K_0, IN_A, K_1, IN_B))            \
  X(Affine3, lowered::affine3(K_3, K_0, IN_A, K_1, IN_B, K_2, IN_C)) \
  X(Prod1, lowered::prod1(K_0, IN_A))                                \
  X(Prod2, lowered::prod2(K_0, IN_A, IN_B))                          \
  X(Prod3, lowered::prod3(K_0, IN_A, IN_B, IN_C))                    \
  X(Gain, lowered::gain(PAR_0, IN_A))                                \
  X(Limit, lowered::limit(IN_A, PAR_0, PAR_1))                       \
  X(VariableLimit, lowered::variable_limit(IN_A, IN_B))              \
  X(Deadband, lowered::deadband(IN_A, PAR_0))                        \
  X(Divide, lowered::divide(IN_A, IN_B, PAR_0))                      \
  X(Select, lowered::select(IN_C, IN_A, IN_B))                       \
  X(Copy, IN_A)                                                      \
  X(Lt, lowered::lt(IN_A, IN_B))                                     \
  X(Le, lowered::le(IN_A, IN_B))                                     \
  X(Gt, lowered::gt(IN_A, IN_B))                                     \
  X(Ge, lowered::ge(IN_A, IN_B))                                     \
  X(Eq, lowered::eq(IN_A, IN_B))                                     \
  X(Ne, lowered::ne(IN_A, IN_B))                                     \
  X(And2, lowered::and2(IN_A, IN_B))                                 \
  X(And3, lowered::and3(IN_A, IN_B, IN_C))                           \
  X(Or2, lowered::or2(IN_A, IN_B))                                   \
  X(Or3, lowered::or3(IN_A, IN_B, IN_C))                             \
  X(Xor2, lowered::xor2(IN_A, IN_B))                                 \
  X(Xor3, lowered::xor3(IN_A, IN_B, IN_C))                           \
  X(Not, lowered::not1(IN_A))                                        \
  X(Max2, lowered::max2(IN_A, IN_B))                                 \
  X(Max3, lowered::max3(IN_A, IN_B, IN_C))                           \
  X(Min2, lowered::min2(IN_A, IN_B))                                 \
  X(Min3, lowered::min3(IN_A, IN_B, IN_C))                           \
  X(Abs, lowered::abs(IN_A))                                         \
  X(Sin, lowered::sin(IN_A, K_0, K_1))                               \
  X(Cos, lowered::cos(IN_A, K_0, K_1))                               \
  X(Tan, lowered::tan(IN_A, K_0, K_1))                               \
  X(Asin, lowered::asin(IN_A, K_0, K_1))                             \
  X(Acos, lowered::acos(IN_A, K_0, K_1))                             \
  X(Atan, lowered::atan(IN_A, K_0, K_1))                             \
  X(Atan2, lowered::atan2(IN_A, IN_B, K_0, K_1))                     \
  X(Sqrt, lowered::sqrt(IN_A))                                       \
  X(Exp, lowered::exp(IN_A))                                         \
  X(Log, lowered::log(IN_A))                                         \
  X(Log10, lowered::log10(IN_A))

// One lowered output: y = f(inputs a, b, c; parameters p0, p1 of the run; constants k).
struct LoweredOp {
  enum Code : std::uint8_t {
#define ARFDS_LOWERED_CODE(name, expr) name,
    ARFDS_LOWERED_OPS(ARFDS_LOWERED_CODE)
#undef ARFDS_LOWERED_CODE
  };
  Code code = Copy;
  std::uint32_t y = 0, a = 0, b = 0, c = 0;  // signal indices
  std::uint32_t p0 = 0, p1 = 0;              // parameter indices
  double k[4] = {0.0, 0.0, 0.0, 0.0};        // constants of the block's configuration
};

// Equal operations: the same code and indices, and constants equal bit for bit.
inline bool same_op(const LoweredOp& x, const LoweredOp& y) {
  return x.code == y.code && x.y == y.y && x.a == y.a && x.b == y.b && x.c == y.c &&
         x.p0 == y.p0 && x.p1 == y.p1 && std::memcmp(x.k, y.k, sizeof x.k) == 0;
}

// Runs n operations in order on the signal store s with the run's parameters p.
inline void run_ops(const LoweredOp* ops, std::size_t n, double* s, const double* p) {
#define IN_A s[o.a]
#define IN_B s[o.b]
#define IN_C s[o.c]
#define PAR_0 p[o.p0]
#define PAR_1 p[o.p1]
#define K_0 o.k[0]
#define K_1 o.k[1]
#define K_2 o.k[2]
#define K_3 o.k[3]
#define ARFDS_LOWERED_CASE(name, expr) \
  case LoweredOp::name: s[o.y] = expr; break;
  for (std::size_t i = 0; i < n; ++i) {
    const LoweredOp& o = ops[i];
    switch (o.code) { ARFDS_LOWERED_OPS(ARFDS_LOWERED_CASE) }
  }
#undef ARFDS_LOWERED_CASE
#undef IN_A
#undef IN_B
#undef IN_C
#undef PAR_0
#undef PAR_1
#undef K_0
#undef K_1
#undef K_2
#undef K_3
}

}  // namespace arfds
