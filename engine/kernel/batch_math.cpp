#include "engine/kernel/batch_math.hpp"

#include <cmath>
#include <stdexcept>

// GCC only: clang 14 passes the __m256d arguments of these declarations in memory (the
// pre-AVX convention) even from AVX2 code, which libmvec does not read; it takes the scalar path.
#if defined(ARFDS_HAVE_LIBMVEC) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ARFDS_LIBMVEC 1
#include <immintrin.h>
#else
#define ARFDS_LIBMVEC 0
#endif

namespace arfds::batch_math {

namespace {
// The scalar path: one libm call a lane.
void atan2_lanes(double y0, double y1, double y2, double y3, double x0, double x1, double x2,
                 double x3, double* out) {
  out[0] = std::atan2(y0, x0);
  out[1] = std::atan2(y1, x1);
  out[2] = std::atan2(y2, x2);
  out[3] = std::atan2(y3, x3);
}
void sincos_lanes(double a0, double a1, double a2, double a3, double* s, double* c) {
  const double a[4] = {a0, a1, a2, a3};
  for (int i = 0; i < 4; ++i) {
    s[i] = std::sin(a[i]);
    c[i] = std::cos(a[i]);
  }
}
}  // namespace

void atan2_scalar(const Lanes& y, const Lanes& x, Lanes& out) {
  atan2_lanes(y[0], y[1], y[2], y[3], x[0], x[1], x[2], x[3], out.data());
}
void sincos_scalar(const Lanes& a, Lanes& s, Lanes& c) {
  sincos_lanes(a[0], a[1], a[2], a[3], s.data(), c.data());
}

#if ARFDS_LIBMVEC
// glibc's x86-64 vector function ABI names: "d" is the AVX2 ISA class, N4 four lanes,
// v one vector argument. Declared and called only in code compiled for AVX2, so the
// 256-bit arguments go in ymm registers on both sides.
#pragma GCC push_options
#pragma GCC target("avx2,fma")
extern "C" {
__m256d _ZGVdN4vv_atan2(__m256d, __m256d);
__m256d _ZGVdN4v_sin(__m256d);
__m256d _ZGVdN4v_cos(__m256d);
}

namespace {
// The lanes come in registers (eight doubles are xmm0-xmm7) and are packed there: the
// caller has just computed them, and a 256-bit load over four 64-bit stores could not take
// its data from the store buffer (it waits for the stores to reach the cache).
__attribute__((target("avx2,fma"))) void atan2_avx2(double y0, double y1, double y2, double y3,
                                                    double x0, double x1, double x2, double x3,
                                                    double* out) {
  const __m256d y = _mm256_set_pd(y3, y2, y1, y0), x = _mm256_set_pd(x3, x2, x1, x0);
  _mm256_storeu_pd(out, _ZGVdN4vv_atan2(y, x));
}
__attribute__((target("avx2,fma"))) void sincos_avx2(double a0, double a1, double a2, double a3,
                                                     double* s, double* c) {
  const __m256d v = _mm256_set_pd(a3, a2, a1, a0);
  _mm256_storeu_pd(s, _ZGVdN4v_sin(v));
  _mm256_storeu_pd(c, _ZGVdN4v_cos(v));
}
}  // namespace
#pragma GCC pop_options

bool vector_available() {
  static const bool yes = [] {
    __builtin_cpu_init();  // in case the first use is from another static initialiser
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return yes;
}
void atan2_vector(const Lanes& y, const Lanes& x, Lanes& out) {
  if (!vector_available()) throw std::logic_error("batch_math: no AVX2 on this CPU");
  atan2_avx2(y[0], y[1], y[2], y[3], x[0], x[1], x[2], x[3], out.data());
}
void sincos_vector(const Lanes& a, Lanes& s, Lanes& c) {
  if (!vector_available()) throw std::logic_error("batch_math: no AVX2 on this CPU");
  sincos_avx2(a[0], a[1], a[2], a[3], s.data(), c.data());
}
#else
bool vector_available() { return false; }
void atan2_vector(const Lanes&, const Lanes&, Lanes&) {
  throw std::logic_error("batch_math: built without libmvec");
}
void sincos_vector(const Lanes&, Lanes&, Lanes&) {
  throw std::logic_error("batch_math: built without libmvec");
}
#endif

bool vectorised() { return ARFDS_LIBMVEC && vector_available(); }

namespace detail {
const Impl& impl() {
#if ARFDS_LIBMVEC
  static const Impl i = vectorised() ? Impl{atan2_avx2, sincos_avx2}
                                     : Impl{atan2_lanes, sincos_lanes};
#else
  static const Impl i{atan2_lanes, sincos_lanes};
#endif
  return i;
}
}  // namespace detail

}  // namespace arfds::batch_math
