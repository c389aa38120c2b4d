// Trim: values of chosen signals (controls, forced within bounds) and continuous states that
// make chosen outputs and state derivatives of the diagram equal their targets at an
// operating point, by Levenberg-Marquardt on the diagram's own major-pass evaluation, the
// Jacobian by central differences.
//
// Names: a signal ("autopilot.dele_deg"); a continuous state "BLOCK.x[I]" (the block's I-th
// state, as linear models name them) as a free or forced value; "d/dt:BLOCK.x[I]" as an
// equation, the derivative the block computes for that state.
#pragma once

#include <string>
#include <vector>

#include "linear/operating_point.hpp"

namespace arfds::linear {

struct TrimFree {
  std::string signal;  // a signal or a continuous state BLOCK.x[I]
  double lo = -1e300, hi = 1e300, initial = 0.0;
};
struct TrimEquation {
  std::string signal;  // a signal, or d/dt:BLOCK.x[I] for a state derivative
  double target = 0.0;
  double tolerance = 1e-9;  // |output - target| that counts as met
};
struct TrimSpec {
  std::vector<TrimFree> free;
  std::vector<TrimEquation> equations;
  std::vector<std::pair<std::string, double>> force;  // signals or states held at given values
  int max_iterations = 50;
};
struct TrimResult {
  bool converged = false;
  std::vector<double> values;     // per free signal
  std::vector<double> residuals;  // per equation: output - target
  std::vector<bool> at_bound;     // per free signal
  int iterations = 0;
  double condition = 0.0;  // of the Jacobian at the solution (largest / smallest singular value)
  std::string message;     // on failure: the equation not met and by how much
};

// Throws LinearError for bad input (unknown or non-real signals, empty or inverted bounds,
// non-finite numbers) and for a singular Jacobian at the start (naming the free signal
// that moves no equation). A trim that does not converge returns converged = false.
TrimResult trim(OperatingPoint& op, const TrimSpec& spec);

}  // namespace arfds::linear
