// What a linear model says: its modes (eigenvalues with natural frequency, damping and the
// states each moves), frequency responses, the zero-order-hold equivalent of a continuous
// model, and the gain and phase margins of a loop.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "linear/linearize.hpp"

namespace arfds::linear {

using cd = std::complex<double>;

struct Mode {
  cd eigenvalue;        // s (continuous) or z (discrete)
  cd s;                 // the equivalent continuous root, 1/s (log(z)/h for a discrete model)
  double wn_rad_s = 0;  // natural frequency |s|
  double zeta = 0;      // damping ratio -Re(s)/|s| (1 for a real negative root, -1 real positive)
  bool deadbeat = false;  // z = 0
  // The states the mode moves most: index and |component| / largest |component|.
  std::vector<std::pair<std::size_t, double>> shape;
};
// Sorted by natural frequency; complex pairs reported once (Im > 0).
std::vector<Mode> modes(const LinearModel& m, std::size_t shape_terms = 4);

// G(w) = C (sI - A)^-1 B + D at s = jw (continuous) or z = exp(jwh) (discrete), one input
// to one output.
cd frequency_response(const LinearModel& m, std::size_t in, std::size_t out, double w_rad_s);

// The same for many frequencies: A reduced once to Hessenberg form H = Q^T A Q, each
// frequency then an O(n^2) solve.
class FrequencyEvaluator {
 public:
  FrequencyEvaluator(const LinearModel& m, std::size_t in, std::size_t out);
  cd operator()(double w_rad_s) const;

 private:
  Eigen::MatrixXd H_;
  Eigen::VectorXd b_, c_;
  double d_ = 0, h_s_ = 0;
  mutable Eigen::MatrixXcd M_;
  mutable Eigen::VectorXcd y_;
};

// The zero-order-hold equivalent of a continuous model at interval h (matrix exponential).
LinearModel c2d_zoh(const LinearModel& m, double h_s);

struct Crossing {
  double w_rad_s = 0;
  double value = 0;  // phase margin (deg) at a gain crossover; gain margin (dB) at a phase crossover
};
struct Margins {
  std::vector<Crossing> gain_crossovers;   // |L| = 1: phase margin = 180 + arg L (deg)
  std::vector<Crossing> phase_crossovers;  // arg L = -180: gain margin = -20 log10 |L| (dB)
  // The smallest margins (+inf when there is no crossover): the gain increase to the
  // nearest phase crossover above 0 dB, the gain reduction to the nearest below (-inf when
  // none: a loop not conditionally stable), the phase margin smallest in size.
  double gain_margin_db = 0, gm_w_rad_s = 0, gain_reduction_margin_db = 0, gmr_w_rad_s = 0;
  double phase_margin_deg = 0, pm_w_rad_s = 0;
  bool active = true;  // |L| > 1e-6 somewhere: false inside a dead band or an inactive regime
  // Roots growing faster than 1 %/s (Re s > 0.01 1/s, |z| > exp(0.01 h)) of the open loop
  // (the loop broken) and of the closed loop (u = y); slower ones are trajectory modes.
  int unstable_open = 0, unstable_closed = 0;
  bool closed_loop_stable = false;  // unstable_closed == 0
  double w_min = 0, w_max = 0;      // the band searched
};
// The loop broken at input `in` whose return is output `out` (negative feedback
// convention: L = -G, closed loop u = y). Searched on `points` log-spaced frequencies
// between w_min and w_max (w_max capped at the Nyquist frequency of a discrete model),
// crossings refined by bisection.
Margins loop_margins(const LinearModel& m, std::size_t in, std::size_t out, double w_min = 1e-3,
                     double w_max = 1e3, int points = 400);

}  // namespace arfds::linear
