// arfds.Run: one ScenarioRun driven from Python. Python callables become the run's commands
// and stop conditions (called with the GIL taken); go() flies with the GIL released and keeps
// the recorded rows in memory (RunHooks::row), handed to NumPy without a copy.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "engine/host/scenario_run.hpp"

namespace arfds::py {

namespace pyb = pybind11;

// A Python float or int as a double; ValueError "WHAT is too large for a double" for an
// int past the largest double (pybind11's own cast raised a RuntimeError naming nothing).
double number_as_double(pyb::handle v, const std::string& what);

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
  void stop(const std::string& reason) { mine("stop")->stop(reason); }
  void log(const std::string& text, pyb::object values);
  void set_output(const std::string& dir);

  void reset();
  void hold();
  void step(long n);
  pyb::object go(double t_max);
  pyb::object finish();
  pyb::object result();
  double time() const { return mine("time")->time(); }
  bool finished() const { return mine("finished")->finished(); }
  bool paused() const { return mine("paused")->paused(); }
  bool started() const { return mine("started")->sim().started(); }

 private:
  // The run, for `method`: refused (ScenarioError) while the run flies in another thread,
  // whose engine work reads and changes it with the GIL released. The flying thread's own
  // commands (called back with the GIL) may use it.
  ScenarioRun* mine(const char* method) const;
  class Exclusive;  // the run taken by this thread for engine work (go, step, reset, hold)
  bool commanding() const;  // called from the flying thread's own commands
  void errored();           // last_ for an operate a command's exception ended
  std::uint32_t signal_id(const std::string& name) const;  // KeyError for an unknown name
  std::vector<ScenarioRun::StopTerm> terms(pyb::handle spec, const std::string& what, bool with_scale) const;
  pyb::handle keep(pyb::object fn);  // hold a reference for the run's life; borrowed handle back
  void call(pyb::handle fn);         // fn(run), with the GIL
  // Operate: the engine's advance (pause at the limit) or go (finish); the GIL released,
  // SIGINT watched. Keeps the outcome in last_; a finished run's Result in result_.
  void operate(double t_max, long max_steps, bool finish);
  pyb::object make_result(bool final);
  pyb::dict summary_of(const RunResult& r) const;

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
  const class SigintWatchScope* watch_ = nullptr;  // the operate in progress watches SIGINT
  std::atomic<bool> flying_{false};
  std::atomic<std::thread::id> flyer_{};  // the thread flying it, while flying_
  RunResult last_;           // the engine's outcome of the last operate
  bool interrupted_ = false;  // the run was stopped by SIGINT
  pyb::object result_ = pyb::none();  // the Result of the run as it is now (None: to be made)
};

// Whether SIGINT should stop engine work started now, in this thread (any thread): Python's
// default SIGINT handler is in place (a handler of the user's own, or SIG_IGN, is left alone).
// Needs the GIL.
bool watch_sigint();
// While it lives (when `on`), a SIGINT sets a flag that the engine work of this scope polls
// between steps (tripped()), and is then passed on to the handler it found (Python's, which
// raises KeyboardInterrupt in the main thread). Scopes in several threads share one
// handler; the last to end puts the previous one back.
class SigintWatchScope {
 public:
  explicit SigintWatchScope(bool on);
  ~SigintWatchScope();
  SigintWatchScope(const SigintWatchScope&) = delete;
  SigintWatchScope& operator=(const SigintWatchScope&) = delete;
  bool on() const { return on_; }
  bool tripped() const;  // a SIGINT since this scope began (also after end())
  void end();            // stop watching now (the destructor does it otherwise)

 private:
  bool on_;
  bool main_ = false;  // in the main thread
  bool ended_ = false;
  std::uint64_t start_ = 0;
};
// After engine work stopped by a SIGINT: raise KeyboardInterrupt in this thread (in the
// main thread through Python's own handler, as a Ctrl-C there does). Needs the GIL.
[[noreturn]] void raise_keyboard_interrupt();

}  // namespace arfds::py
