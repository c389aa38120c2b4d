// Lowered outputs: a generic block whose output() is one arithmetic step on its inputs
// (a sum, a gain, a limiter...) can describe that step as a LoweredOp (Block::lower). The
// pass plan then runs a run of such blocks as one engine entry, a tape: interpreted by
// run_ops below, or as straight-line code compiled from the plan (engine/compiled_tapes.hpp,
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
}  // namespace lowered

// One lowered output: y = f(inputs a, b, c; parameters p0, p1 of the run; constants k).
struct LoweredOp {
  enum Code : std::uint8_t {
    Affine1,  // y = affine1(k3, k0, a)
    Affine2,  // y = affine2(k3, k0, a, k1, b)
    Affine3,  // y = affine3(k3, k0, a, k1, b, k2, c)
    Prod1,    // y = prod1(k0, a)
    Prod2,    // y = prod2(k0, a, b)
    Gain,     // y = gain(p0, a)
    Limit,    // y = limit(a, p0, p1)
    Divide,   // y = divide(a, b, p0)
    Select,   // y = select(c, a, b)
    Copy,     // y = a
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
  for (std::size_t i = 0; i < n; ++i) {
    const LoweredOp& o = ops[i];
    switch (o.code) {
      case LoweredOp::Affine1: s[o.y] = lowered::affine1(o.k[3], o.k[0], s[o.a]); break;
      case LoweredOp::Affine2: s[o.y] = lowered::affine2(o.k[3], o.k[0], s[o.a], o.k[1], s[o.b]); break;
      case LoweredOp::Affine3:
        s[o.y] = lowered::affine3(o.k[3], o.k[0], s[o.a], o.k[1], s[o.b], o.k[2], s[o.c]);
        break;
      case LoweredOp::Prod1: s[o.y] = lowered::prod1(o.k[0], s[o.a]); break;
      case LoweredOp::Prod2: s[o.y] = lowered::prod2(o.k[0], s[o.a], s[o.b]); break;
      case LoweredOp::Gain: s[o.y] = lowered::gain(p[o.p0], s[o.a]); break;
      case LoweredOp::Limit: s[o.y] = lowered::limit(s[o.a], p[o.p0], p[o.p1]); break;
      case LoweredOp::Divide: s[o.y] = lowered::divide(s[o.a], s[o.b], p[o.p0]); break;
      case LoweredOp::Select: s[o.y] = lowered::select(s[o.c], s[o.a], s[o.b]); break;
      case LoweredOp::Copy: s[o.y] = s[o.a]; break;
    }
  }
}

}  // namespace arfds
