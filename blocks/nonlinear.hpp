// Static and memory nonlinearities of the entry autopilot (report appendix B,
// sketches a and b; listing LIMIT and the RCS jet logic 004104-004590).
// Pure math (engine/kernel/lowered.hpp holds the shared kernels); memory is passed in and out explicitly so the
// block wrappers can keep it in their per-run work areas.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/kernel/lowered.hpp"

namespace arfds::nl {

// Listing LIMIT (000006-000016): VARI < VMIN -> VMIN, VARI > VMAX -> VMAX. NaN passes.
// The kernel the lowered limiter operation uses too (engine/kernel/lowered.hpp).
inline double limit(double v, double vmin, double vmax) { return lowered::limit(v, vmin, vmax); }

// |y| <= bound (bound < 0 is treated as 0): the f(delta_e) aileron limit 005211-005236.
inline double variable_limit(double v, double bound) { return lowered::variable_limit(v, bound); }

// Dead zone of half-width w that subtracts it outside (like ERPHLM = ABPHI - 3 at 004315).
inline double deadband(double u, double w) { return lowered::deadband(u, w); }

// One step of a rate limiter: y moves towards u by at most rate*h.
inline double rate_limit(double y_prev, double u, double rate_per_s, double h_s) {
  const double d = rate_per_s * h_s;
  return limit(u, y_prev - d, y_prev + d);
}

// Hysteresis filter, appendix B sketch b, symmetric in sign. `state` is -1, 0, +1:
// engaged negative, off, engaged positive. Off -> engaged when |u| >= on (point
// b); engaged -> off when |u| <= off (point a), 0 <= off <= on. While engaged,
// type 1 outputs sign*level, type 2 outputs u.
struct HysteresisResult {
  double y;
  int state;
};
inline HysteresisResult hysteresis(int type, double on, double off, double level, int state,
                                   double u) {
  if (state > 0 && u <= off) state = 0;
  if (state < 0 && u >= -off) state = 0;
  if (state == 0) {
    if (u >= on) state = 1;
    else if (u <= -on) state = -1;
  }
  if (state == 0) return {0.0, 0};
  return {type == 1 ? state * level : u, state};
}

// Multi-level quantiser with latch: the RCS jet logic. For |e|:
//   |e| <= t[0]                  -> 0, latch released (004124: 601)
//   t[0] < |e| < t[1]            -> latch band: levels[0] in the latched direction if the
//                                   latch agrees with sign(e), else 0 and released (004142-004148)
//   t[1] <= |e| <= t[2]          -> levels[0]                               (004153)
//   t[k] < |e| <= t[k+1]         -> levels[k-1], k >= 2 (last band open)     (004150, 004451)
// with sign(e) <= 0 taken as negative (004153: IF(ERROLL)605,605,606). A firing
// band sets the latch to the sign fired. Roll 004112-004216: t = {0.05, 0.2, 1.0},
// levels = {2, 4}; pitch 004222-004264: t = {0.2, 0.25}, levels = {2}; yaw 004354-004590:
// t = {0.05, 0.2, 0.5, 1.0, 1.5}, levels = {1, 2, 3, 4}.
// Scan decision: 004134 prints "ROLN=ROLPL=0."; ROLPL is the previous-step copy (004100)
// and label 601 is the all-jets-off exit, so it is read as ROLN=ROLP=0.
struct QuantizerResult {
  double y;   // signed level
  int latch;  // -1, 0, +1
};
inline QuantizerResult quantize_latched(const double* t, const double* levels, std::size_t n_levels,
                                        int latch, double e) {
  const double a = std::fabs(e);
  if (!(a > t[0])) return {0.0, 0};  // also NaN -> off
  const int sgn = e <= 0.0 ? -1 : 1;
  if (a < t[1]) {
    if (latch != 0 && latch == sgn) return {sgn * levels[0], sgn};
    return {0.0, 0};
  }
  std::size_t k = 0;  // level index: a > t[k+1] moves up
  while (k + 1 < n_levels && a > t[k + 2]) ++k;
  return {sgn * levels[k], sgn};
}

}  // namespace arfds::nl
