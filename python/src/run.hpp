// arfds.Run: one ScenarioRun driven from Python. Python callables become the run's commands
// and stop conditions (called with the GIL taken); go() flies with the GIL released and keeps
// the recorded rows in memory (RunHooks::row), handed to NumPy without a copy.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/scenario_run.hpp"

namespace arfds::py {

namespace pyb = pybind11;

class PyRun {
 public:
  PyRun(std::shared_ptr<const Diagram> d, std::string name);
  ~PyRun();

  ScenarioRun& run() { return *run_; }
  const std::string& name() const { return run_->name(); }

  void record(const std::vector<std::string>& signals, std::optional<double> every);
  void report(const std::vector<std::string>& signals);
  void set(const std::string& name, double v);
  double get(const std::string& name) const;
  void override_signal(const std::string& name, double v);
  void release(const std::string& name);
  void at(double t, pyb::object fn);
  void every(double dt, pyb::object fn);
  void when(pyb::object cond, pyb::object fn);
  void on_change(const std::string& signal, pyb::object fn);
  void stop_when(const std::string& name, pyb::object cond);
  void stop(const std::string& reason) { run_->stop(reason); }
  void log(const std::string& text, pyb::object values);
  void set_output(const std::string& dir);

  void reset();
  void hold();
  void step(long n);
  pyb::object go(double t_max);
  pyb::object result() const { return result_; }
  double time() const { return run_->time(); }
  bool finished() const { return run_->finished(); }
  bool started() const { return run_->sim().started(); }

 private:
  std::uint32_t signal_id(const std::string& name) const;  // KeyError for an unknown name
  std::vector<ScenarioRun::StopTerm> terms(pyb::handle spec, const std::string& what, bool with_scale) const;
  pyb::handle keep(pyb::object fn);  // hold a reference for the run's life; borrowed handle back
  void call(pyb::handle fn);         // fn(run), with the GIL
  pyb::object make_result(bool interrupted);

  std::unique_ptr<ScenarioRun> run_;
  RunHooks hooks_;
  std::vector<pyb::object> keep_;  // Python callables the commands call (owned here)
  pyb::object self_;               // this run as Python sees it (borrowed, set at go)
  std::vector<std::string> rec_names_;
  std::vector<std::string> rec_units_;
  std::vector<double> rows_;  // t, recorded signals...; one row after another
  struct Event {
    double t;
    std::string kind, text;
    std::vector<std::pair<std::string, double>> values;
  };
  std::vector<Event> events_;
  bool main_thread_ = false;  // this go() watches SIGINT
  std::atomic<bool> flying_{false};
  pyb::object result_ = pyb::none();
};

// SIGINT while a go() runs on the main thread: a flag the run checks between steps.
bool sigint_tripped();
// Takes SIGINT (sets the flag) while it lives, when `on`; then puts the previous handler
// back (the caller hands a SIGINT that came to Python, which raises KeyboardInterrupt).
class SigintWatchScope {
 public:
  explicit SigintWatchScope(bool on);
  ~SigintWatchScope();
  SigintWatchScope(const SigintWatchScope&) = delete;
  SigintWatchScope& operator=(const SigintWatchScope&) = delete;

 private:
  bool on_;
};

}  // namespace arfds::py
