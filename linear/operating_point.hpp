// An operating point of a run for linear analysis: a Simulation flown from its initial
// conditions to a time on its trajectory (the continuous state and every block's discrete
// memory at that step), with chosen signals held at their values there (the guidance
// commands, for the autopilot's loops), kept as a snapshot to come back to after each
// perturbed evaluation.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

namespace arfds::linear {

// Bad input or an analysis that cannot be done: the message says what and where.
class LinearError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "SIGNAL<VALUE" or "SIGNAL>VALUE": the trajectory ends when every condition holds.
struct StopCondition {
  std::uint32_t signal = 0;
  std::string name;
  bool below = true;
  double value = 0.0;
};
StopCondition parse_stop(const Diagram& d, const std::string& text);

struct OperatingPointSpec {
  std::vector<std::pair<std::string, double>> params;  // run parameters NAME=VALUE
  std::optional<double> at_s;                          // time on the trajectory (default: t0)
  std::vector<std::string> stop;                       // conditions ending the trajectory
  std::vector<std::string> hold;                       // signals forced to their value there
};

// The times of a sweep along the trajectory: from, from + every, ... up to `to` (within
// 1e-9 of a period), counted from `from` so they do not drift. Throws LinearError unless
// every > 0, to >= from, there are at most max_points times, and each is later than the
// one before (an `every` below the resolution of the times gives equal ones).
std::vector<double> sweep_times(double from, double to, double every, std::size_t max_points);
// A sweep's most points, in `arfds margins` and run:report{margins}: each is a
// linearisation per loop, so this is hours of work already.
constexpr std::size_t kMaxSweepPoints = 100000;

// The signal `name` of `d`, which must exist and be real (not integer or boolean).
std::uint32_t real_signal(const Diagram& d, const std::string& name, const char* role);

class OperatingPoint {
 public:
  // Flies `d` from its initial conditions to spec.at_s. Throws LinearError for an unknown
  // parameter or signal, a time before t0 or past the trajectory's end, or a numerical fault.
  OperatingPoint(std::shared_ptr<const Diagram> d, const OperatingPointSpec& spec);
  // Flies on from this operating point to `t_s` (later), holding the same signals at
  // their new values (margins along the trajectory).
  void advance_to(double t_s);

  Simulation& sim() { return sim_; }
  const Diagram& diagram() const { return sim_.diagram(); }
  double time() const { return sim_.time(); }
  // Back to the operating point (continuous state, memories, held values).
  void restore() { sim_.restore(snap_); }
  const Simulation::Snapshot& snapshot() const { return snap_; }
  bool is_held(std::uint32_t id) const {
    for (auto h : hold_)
      if (h == id) return true;
    return false;
  }

 private:
  void fly_to(double t_s);
  void hold_and_snap();
  Simulation sim_;
  std::vector<StopCondition> stop_;
  std::vector<std::uint32_t> hold_;
  Simulation::Snapshot snap_;
};

}  // namespace arfds::linear
