#pragma once
// Four trigonometric evaluations at once, for models that need several independent angles
// per pass (the rigid body's Euler angles and flight-path angles, the guidance's targeting
// angles).
//
// On x86-64 with glibc, where the CPU has AVX2 and FMA, these call glibc's vector math
// library (libmvec, the 4-lane AVX2 variants of atan2, sin and cos): one call costs about
// what one scalar libm call does. glibc documents those variants to within 4 ulp of the
// exact result; libm's scalar functions are correctly rounded in practice, and the tests
// (tests/engine/test_batch_math.cpp) bound the difference. Elsewhere, and on CPUs without
// AVX2, each lane is one libm call. The path is picked once per process from the CPU, so a
// given machine gives the same bits on every run; a machine without AVX2 gives results a few
// ulp apart (docs/architecture.md, "Batched trigonometry").
#include <array>

namespace arfds::batch_math {

using Lanes = std::array<double, 4>;

namespace detail {
// The path this process uses, picked on first use. The lanes go in registers (see
// batch_math.cpp), the results to memory.
struct Impl {
  void (*atan2)(double, double, double, double, double, double, double, double, double*);
  void (*sincos)(double, double, double, double, double*, double*);
};
const Impl& impl();
}  // namespace detail

// out[i] = atan2(y[i], x[i]).
inline void atan2(const Lanes& y, const Lanes& x, Lanes& out) {
  detail::impl().atan2(y[0], y[1], y[2], y[3], x[0], x[1], x[2], x[3], out.data());
}
// s[i] = sin(a[i]), c[i] = cos(a[i]).
inline void sincos(const Lanes& a, Lanes& s, Lanes& c) {
  detail::impl().sincos(a[0], a[1], a[2], a[3], s.data(), c.data());
}

// True when this process uses the libmvec path.
bool vectorised();

// Both paths, for tests that compare them. The vector ones exist only where
// vector_available() is true.
bool vector_available();
void atan2_scalar(const Lanes& y, const Lanes& x, Lanes& out);
void sincos_scalar(const Lanes& a, Lanes& s, Lanes& c);
void atan2_vector(const Lanes& y, const Lanes& x, Lanes& out);
void sincos_vector(const Lanes& a, Lanes& s, Lanes& c);

}  // namespace arfds::batch_math
