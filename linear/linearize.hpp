// Linear models of a diagram about an operating point, by central differences of the
// diagram's own evaluation (linear/operating_point.hpp):
//  - continuous: dx/dt = A x + B u, y = C x + D u over the continuous states, from the
//    major pass's derivatives, every block's discrete memory held at the operating point;
//  - discrete: z(k+1) = A z(k) + B u(k), y(k) = C z(k) + D u(k) over the continuous states
//    and the blocks' discrete states (engine/kernel/discrete_state.hpp), one sample = `steps` steps
//    of the run's own integrator, inputs held over the sample.
// Inputs are signals forced to their operating value plus a perturbation; outputs are
// signals, read as their blocks compute them (for a forced signal, the value before the
// force: the return of a loop broken there).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "linear/operating_point.hpp"

namespace arfds::linear {

struct LinearModel {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> states, inputs, outputs;
  Eigen::VectorXd x0, u0, y0;  // the operating point
  double h_s = 0.0;            // 0: continuous; else the sample interval, s
  // Variables whose one-sided differences disagree: a limit, a switch, a dead band or a
  // table corner lies within the perturbation (the model is not valid there).
  std::vector<std::string> warnings;
  // Blocks whose memory from step to step is not a state of this model but held at the
  // operating point, each "PATH (TYPE): why" (discrete model; engine/kernel/discrete_state.hpp).
  std::vector<std::string> held;
  double t_s = 0.0;  // time of the operating point
};

struct LinearizeOptions {
  double rel_step = 1e-5;   // perturbation = rel_step * max(|value|, floor)
  double floor = 1.0;
  int steps_per_sample = 1;  // discrete model: integration steps per sample
};

// "BLOCK.x[I]" for each continuous state, in the diagram's state order.
std::vector<std::string> continuous_state_names(const Diagram& d);
// The index of continuous state `name` ("BLOCK.x[I]"), or -1 when it names none.
long continuous_state_index(const Diagram& d, const std::string& name);

LinearModel linearize_continuous(OperatingPoint& op, const std::vector<std::string>& inputs,
                                 const std::vector<std::string>& outputs, const LinearizeOptions& opt = {});
LinearModel linearize_discrete(OperatingPoint& op, const std::vector<std::string>& inputs,
                               const std::vector<std::string>& outputs, const LinearizeOptions& opt = {});

}  // namespace arfds::linear
