#include "linear/operating_point.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace arfds::linear {

namespace {
std::string num(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}
}  // namespace

std::vector<double> sweep_times(double from, double to, double every, std::size_t max_points) {
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(every) || !(every > 0) || to < from)
    throw LinearError("a sweep needs finite times, every > 0 and to >= from");
  // Counted before any is made: (to - from) / every can be 1e300.
  const double span = (to - from) / every;
  if (!(span + 1.0 <= static_cast<double>(max_points)))
    throw LinearError("a sweep from " + num(from) + " s to " + num(to) + " s every " + num(every) + " s has more than " +
                      std::to_string(max_points) + " points");
  const auto n = static_cast<std::size_t>(std::floor(span + 1e-9)) + 1;
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = from + every * static_cast<double>(i);
    if (i && !(t[i] > t[i - 1]))
      throw LinearError("a sweep every " + num(every) + " s from " + num(from) +
                        " s: the interval is below the resolution of the times (two points at " + num(t[i]) + " s)");
  }
  return t;
}

std::uint32_t real_signal(const Diagram& d, const std::string& name, const char* role) {
  const auto id = d.find_signal(name);
  if (!id) throw LinearError(std::string(role) + " signal '" + name + "' does not exist in diagram '" + d.name() + "'");
  if (d.signals()[*id].type != SigType::Real)
    throw LinearError(std::string(role) + " signal '" + name + "' is not real (integer or boolean): it cannot be linearised");
  return *id;
}

StopCondition parse_stop(const Diagram& d, const std::string& text) {
  const auto k = text.find_first_of("<>");
  if (k == std::string::npos || k == 0 || k + 1 >= text.size())
    throw LinearError("stop condition '" + text + "': write SIGNAL<VALUE or SIGNAL>VALUE");
  StopCondition c;
  c.name = text.substr(0, k);
  c.below = text[k] == '<';
  const std::string v = text.substr(k + 1);
  char* end = nullptr;
  c.value = std::strtod(v.c_str(), &end);
  if (*end || !std::isfinite(c.value)) throw LinearError("stop condition '" + text + "': '" + v + "' is not a finite number");
  c.signal = real_signal(d, c.name, "stop condition");
  return c;
}

OperatingPoint::OperatingPoint(std::shared_ptr<const Diagram> d, const OperatingPointSpec& spec) : sim_(std::move(d)) {
  const Diagram& dg = sim_.diagram();
  for (const auto& [name, value] : spec.params) {
    if (!dg.find_param(name)) throw LinearError("parameter '" + name + "' does not exist in diagram '" + dg.name() + "'");
    if (!std::isfinite(value)) throw LinearError("parameter '" + name + "' must be finite");
    sim_.set_param(name, value);
  }
  for (const auto& s : spec.stop) stop_.push_back(parse_stop(dg, s));
  for (const auto& s : spec.hold) hold_.push_back(real_signal(dg, s, "held"));
  // The run options the model's `run_options:` section maps (as ScenarioRun does).
  RunOptions& o = sim_.options();
  const RunOptionParams& m = dg.run_option_params();
  if (auto id = m.steps_per_second) o.steps_per_second = sim_.param(*id);
  if (auto id = m.scheme) {
    const double k = sim_.param(*id);
    if (k != 1.0 && k != 2.0 && k != 3.0 && k != 4.0)
      throw LinearError(dg.params().all()[*id].name + " must be 1, 2, 3 or 4 (the model's run option 'scheme')");
    o.scheme = static_cast<Scheme>(static_cast<int>(k));
  }
  if (auto id = m.predictor_only) o.predictor_only = sim_.param(*id) != 0.0;
  if (auto id = m.t0) o.t0_s = sim_.param(*id);
  try {
    sim_.start();
  } catch (const std::exception& e) {
    throw LinearError(std::string("the run cannot start: ") + e.what());
  }
  fly_to(spec.at_s.value_or(sim_.time()));
  hold_and_snap();
}

void OperatingPoint::fly_to(double t_s) {
  if (!std::isfinite(t_s)) throw LinearError("the operating-point time must be finite");
  const double h = sim_.context().h;
  if (t_s < sim_.time() - 1e-9 * h)
    throw LinearError("t = " + num(t_s) + " s is before the run's current time " + num(sim_.time()) + " s");
  const double n_end = std::floor((t_s - sim_.time()) / h + 1e-9) + static_cast<double>(sim_.steps_taken());
  if (n_end > 1e9) throw LinearError("t = " + num(t_s) + " s is more than 1e9 steps away");
  auto stopped = [&] {
    if (stop_.empty()) return false;
    for (const auto& c : stop_) {
      const double v = sim_.signal(c.signal);
      if (c.below ? !(v < c.value) : !(v > c.value)) return false;
    }
    return true;
  };
  try {
    sim_.evaluate();
    while (static_cast<double>(sim_.steps_taken()) < n_end) {
      if (stopped())
        throw LinearError("t = " + num(t_s) + " s is past the end of the trajectory (its stop condition holds at t = " +
                          num(sim_.time()) + " s)");
      sim_.step();
      sim_.evaluate();
    }
  } catch (const LinearError&) {
    throw;
  } catch (const std::exception& e) {
    throw LinearError("flying to t = " + num(t_s) + " s: " + e.what());
  }
}

void OperatingPoint::hold_and_snap() {
  for (auto id : hold_) sim_.override_signal(id, sim_.computed_value(id));
  sim_.reevaluate();
  snap_ = sim_.snapshot();
  // Every perturbed evaluation must start from the same per-run state.
  if (!snap_.uncopied.empty()) {
    std::string names;
    for (const auto& n : snap_.uncopied) names += (names.empty() ? "'" : ", '") + n + "'";
    throw LinearError("block " + names + " keeps state in a per-run object that a snapshot cannot copy (Block::save_object): "
                      "perturbed runs would not start from the same state");
  }
}

void OperatingPoint::advance_to(double t_s) {
  sim_.restore(snap_);
  for (auto id : hold_) sim_.release_signal(id);
  sim_.reevaluate();
  fly_to(t_s);
  hold_and_snap();
}

}  // namespace arfds::linear
