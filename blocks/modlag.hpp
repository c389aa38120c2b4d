// MODLAG: first-order actuator lag with rate and position limits, integrated
// by local linearisation and an exact exponential over the step. Transcribed
// from listing subroutine MODLAG (000012-000122); called at 006166-006204 as
//   CALL MODLAG(PASTL, DELEL, 10., RLIMITL, OLIMITE, U1, X1)
// with U = command at t_k, Y = deflection (in: y_k, out: y_{k+1}), GAIN 1/s,
// RLIMIT = {min, max} rate, DLIMIT = {min, max} deflection, UPAST = command at
// t_{k-1}, XK = deflection at t_k.
//
// Scan decisions: the listing's `IF(ERROR>=RLIMIT(1))1,1,3` etc. are arithmetic
// IFs whose '-' was read as '>=': the original is IF(ERROR-RLIMIT(1))1,1,3
// (three labels only make sense for an arithmetic IF), i.e. ERROR <= RLIMIT(1)
// clamps to the lower rate, ERROR >= RLIMIT(2) to the upper; likewise for
// XK and Y against DLIMIT.
#pragma once

#include <cmath>

namespace arfds {

struct ModlagLimits {
  double rate_min, rate_max;  // units/s (RLIMIT(1), RLIMIT(2))
  double pos_min, pos_max;    // units   (DLIMIT(1), DLIMIT(2))
};

// Returns Y at t_k + h.
inline double modlag_step(double u, double y, double gain_per_s, const ModlagLimits& lim,
                          double upast, double xk, double h_s) {
  const double error = gain_per_s * (u - y);  // 000012
  const double ud = (u - upast) / h_s;        // 000014: backward-difference input rate
  double xdot, phwre, phwrt;                  // rate, d(rate)/d(error), d(rate)/dt
  if (error <= lim.rate_min) {                // 000016-000025
    xdot = lim.rate_min;
    phwre = phwrt = 0.0;
  } else if (error >= lim.rate_max) {         // 000025-000034
    xdot = lim.rate_max;
    phwre = phwrt = 0.0;
  } else {                                    // 000034-000036
    xdot = error;
    phwre = 1.0;
    phwrt = gain_per_s * ud;
  }
  // 000041-000053: partial of the position limiter with respect to x.
  const double pgwrx = (xk <= lim.pos_min || xk >= lim.pos_max) ? 0.0 : 1.0;
  const double a = -gain_per_s * phwre * pgwrx;  // 000055
  double p, q;                                   // 000060-000074
  if (a == 0.0) {
    p = h_s;
    q = h_s * h_s / 2.0;
  } else {
    p = (std::exp(a * h_s) - 1.0) / a;
    q = (p - h_s) / a;
  }
  const double xkp1 = xk + p * xdot + q * phwrt;  // 000076
  // 000110-000121: deflection limit on the output.
  if (xkp1 <= lim.pos_min) return lim.pos_min;
  if (xkp1 >= lim.pos_max) return lim.pos_max;
  return xkp1;
}

}  // namespace arfds
