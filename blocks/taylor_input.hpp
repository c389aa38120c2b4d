// The forcing-function terms u, u', u'' a convolution block feeds equation D6,
// sampled at each major pass, with u' and u'' from backward differences of past
// major-pass values when they are not connected (as the listing forms
// CON1(4,6) = (AY - CON1(3,6))*HI at 005772). With no history yet the missing
// derivative terms are 0.
#pragma once

namespace arfds::conv {

struct TaylorInput {
  double u_base = 0, ud_base = 0, udd_base = 0;  // terms at t_{k-1} (start of the step being closed)
  double u_now = 0, ud_now = 0, udd_now = 0;     // terms at t_k (this major pass)
  double u1 = 0, u2 = 0;                         // u(t_{k-1}), u(t_{k-2})
  int n_hist = 0;                                // major passes committed, capped at 2

  // At the major pass. ud/udd: pointers to connected derivative values or null.
  void sample(double u, const double* ud, const double* udd, double inv_h) {
    u_now = u;
    ud_now = ud ? *ud : (n_hist >= 1 ? (u - u1) * inv_h : 0.0);
    udd_now = udd ? *udd : (n_hist >= 2 ? (u - 2.0 * u1 + u2) * inv_h * inv_h : 0.0);
  }
  // In update(): the sampled terms become the start terms of the next step.
  void commit() {
    u_base = u_now;
    ud_base = ud_now;
    udd_base = udd_now;
    u2 = u1;
    u1 = u_now;
    if (n_hist < 2) ++n_hist;
  }
};

}  // namespace arfds::conv
