// Trim: values of chosen signals (controls, forced within bounds) that make chosen outputs
// of the diagram equal their targets at an operating point, by Levenberg-Marquardt on the
// diagram's own major-pass evaluation, the Jacobian by central differences.
#pragma once

#include <string>
#include <vector>

#include "linear/operating_point.hpp"

namespace arfds::linear {

struct TrimFree {
  std::string signal;
  double lo = -1e300, hi = 1e300, initial = 0.0;
};
struct TrimEquation {
  std::string signal;
  double target = 0.0;
  double tolerance = 1e-9;  // |output - target| that counts as met
};
struct TrimSpec {
  std::vector<TrimFree> free;
  std::vector<TrimEquation> equations;
  std::vector<std::pair<std::string, double>> force;  // signals held at given values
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
