// One scenario run: a Simulation plus what a scenario attaches to it -- timed
// and conditional commands, stop conditions located between steps by linear
// interpolation, the recorder, and the run modes (reset, hold, operate,
// single-step, real-time pacing). Knows nothing about Lua: the scripting layer
// (engine/host/lua_scenario.cpp) wraps script functions as the callbacks here.
//
// Between two steps (after the major pass at t_n) a run does, in order:
//   1. stop conditions: each gives a distance g(t_n); g <= 0 stops. The
//      crossing is placed at t* = t_{n-1} + h g_{n-1}/(g_{n-1} - g_n) and the
//      chosen signals are interpolated linearly to t* (the interface state).
//   2. record a CSV row if due (RecordSchedule).
//   3. commands: at(t) and every(dt), then on_change(signal), then when(cond)
//      (edge-triggered), each kind in the order declared; stop() from a command
//      ends the run here. Then a front end's between_steps hook
//      (RunHooks), which may also stop the run.
//   4. the last step not after t_max ends the run ("t_max").
//   5. pacing (real time), single-step prompt, progress report; then step.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/host/recorder.hpp"
#include "engine/kernel/simulation.hpp"

namespace arfds {

class ScenarioRun;

// What the command line adds to every run of a scenario.
struct RunHooks {
  bool realtime = false;     // pace steps at the step rate (wall clock)
  bool single_step = false;  // prompt before every step (also when the model's run option single_step is non-zero)
  // Single-step prompt: return false to stop the run ("user").
  std::function<bool(const ScenarioRun&)> prompt;
  // Called between steps (throttle it yourself).
  std::function<void(const ScenarioRun&)> progress;
  bool check_only = false;  // `arfds check`: start and hold only, no integration
  // A front end that steers runs live (`arfds console`). before_reset: at reset(), before
  // the run parameters are applied (set parameters here; they win over the script's).
  // between_steps: after the commands at t_n (step 3), before the end checks; it may set
  // inputs, override or release signals, log, stop() the run, or block (hold). Commands
  // from outside thus take effect between steps only, never inside one.
  std::function<void(ScenarioRun&)> before_reset;
  std::function<void(ScenarioRun&)> between_steps;
  // After a stop (any reason but a fault), at the last step's state, before the files are
  // committed: the front end's last look at the run.
  std::function<void(const ScenarioRun&)> after_stop;
  // Wall-clock limit (`arfds run --time-limit S`): go() checks it every 1024
  // steps and throws TimeLimitError(time_limit_message(time_limit_s)).
  std::optional<std::chrono::steady_clock::time_point> deadline;
  double time_limit_s = 0.0;
  // What the run writes to its files, as it writes it, whether or not it writes files
  // (front ends that keep results in memory: python/). row: the recorded signals
  // (record()'s order) at t_s; event: each event-log entry.
  std::function<void(const ScenarioRun&, double t_s, const double* values)> row;
  std::function<void(const ScenarioRun&, double t_s, const std::string& kind, const std::string& text,
                     const std::vector<std::pair<std::string, double>>& values)>
      event;
  // `arfds run --set NAME=VALUE[UNIT]`: parameters set in every run as it starts (after
  // the script's own values), converted to the parameter's unit (engine/kernel/units.hpp).
  struct SetParam {
    std::string name, given;  // given: the text after '=' as typed
    double value = 0.0;
    std::string unit;  // "" = in the parameter's unit
  };
  std::vector<SetParam> set_params;
};

struct RunResult {
  // A stop condition's name, "t_max", "user", stop()'s reason, or "fault" (a
  // NaN/Inf: go() wrote the files up to the last finite state, then rethrew).
  std::string stop_reason;
  double t_s = 0.0;         // stop time (the crossing's, for a stop condition)
  bool interpolated = false;
  std::int64_t steps = 0;
  std::int64_t overruns = 0;  // real-time steps that finished after their deadline
  std::vector<std::pair<std::string, double>> values;  // chosen signals at t_s
  // Tables looked up outside their breakpoints (Block::summarize of every block).
  std::vector<Finding> table_clamps;
  bool paused = false;  // advance() reached its limit: the run goes on at the next go()/advance()
  std::string to_json() const;
};

// One line for a Finding: "block 'aero.cl': table 'CL' (CL.csv): 12 lookups
// clamped, first at t = 3 s; mach [-] above 30 by up to 2.5".
std::string describe_finding(const Finding& f);

// " (did you mean: ...)" with the model's signals and parameters near `name`, or "".
std::string name_suggestions(const Diagram& d, const std::string& name);
// The manifest's "table_clamps" array.
std::string findings_json(const std::vector<Finding>& f);

class ScenarioRun {
 public:
  using Command = std::function<void()>;

  ScenarioRun(std::shared_ptr<const Diagram> diagram, std::string name);
  ~ScenarioRun();

  const std::string& name() const { return name_; }
  Simulation& sim() { return sim_; }
  const Simulation& sim() const { return sim_; }
  const Diagram& diagram() const { return sim_.diagram(); }

  // ---- configuration (before start) ------------------------------------
  void set_steps_per_second(double v);
  void set_scheme(Scheme s);
  void set_predictor_only(bool v);
  void set_t0(double t0_s);
  // A run parameter (before start; between steps a live change, Simulation::set_param_live,
  // logged as a `param` event), or a free input signal (any time).
  void set(const std::string& name, double value);
  double get(const std::string& name) const;  // a signal, else a parameter
  void set_output(std::filesystem::path dir, std::string scenario_file);
  void set_hooks(const RunHooks* hooks) { hooks_ = hooks; }
  // Record these signals; every_s: nullopt = the model's run options
  // record_every_step_until / record_every when it maps them (else every step), 0 = every step, > 0 = at multiples of every_s.
  // columns: CSV headers, one per signal, in place of `name [unit]` (empty = none);
  // time_column: header of the time column in place of `t [s]` (empty = default).
  void record(const std::vector<std::string>& signals, std::optional<double> every_s,
              const std::vector<std::string>& columns = {}, const std::string& time_column = {});
  // Write history rows (record.csv, RunHooks::row), step rows and events only at times
  // after t_s: a recording begun during the run (`arfds console`, RECORD in HOLD or
  // OPERATE). Before start or between steps; +infinity records nothing.
  void record_after(double t_s) { record_after_ = t_s; }
  // Report these signals in the result (besides the recorded ones).
  void report(const std::vector<std::string>& signals);
  // Record these signals at every step (the strip-chart recorder, driven by the DACs
  // every pass in the listing) into `steps.f64` beside record.csv: rows of
  // little-endian IEEE doubles (t, then one per signal), columns named in the
  // manifest's "step_record". Binary, so that every step costs a copy, not a print.
  void record_every_step(const std::vector<std::string>& signals);
  // What the run report shows (run:report{strip = ..., xy = ...}), written to the
  // manifest's "report"; its signals are recorded every step.
  struct ReportLayout {
    struct Strip {
      std::string signal, label;
    };
    struct XY {
      std::string id, title, x;  // x = "t": against time
      std::vector<std::string> ys;
      bool has_point = false;  // a marked point (e.g. the runway)
      double point_x = 0.0, point_y = 0.0;
      std::string point_label;
    };
    std::vector<Strip> strip;
    std::vector<XY> xy;
  };
  void set_report_layout(const ReportLayout& layout);

  // ---- commands ---------------------------------------------------------------
  void at(double t_s, Command f);
  void every(double dt_s, Command f);
  void when(std::function<bool()> cond, Command f);
  void override_signal(const std::string& name, double value);
  void release_signal(const std::string& name);
  void stop_when(const std::string& name, std::function<double()> distance);
  enum class Crossing { Below, Above };
  // One threshold of a signal stop: distance = scale * (v - threshold) for Below,
  // scale * (threshold - v) for Above (scale > 0 weighs terms of a conjunction).
  struct StopTerm {
    std::string signal;
    Crossing dir = Crossing::Below;
    double threshold = 0.0;
    double scale = 1.0;
  };
  void stop_when_signal(const std::string& name, const std::string& signal, Crossing dir,
                        double threshold);
  // Stop when every term has crossed: the distance is the largest term's (no script
  // call per step), e.g. h < 70,000 ft and V < 1,500 ft/s.
  void stop_when_all(const std::string& name, const std::vector<StopTerm>& terms);
  // when() on signal thresholds, evaluated natively (no script call per step): true
  // when every term has crossed, v <= threshold (Below) or v >= threshold (Above).
  // A term's scale must be 1: nothing is interpolated, so it would mean nothing.
  void when_signals(const std::vector<StopTerm>& terms, Command f);
  // f(now, old) at each check where the signal's value differs from the one at the
  // previous check; at the first check, with old = nullopt. Compared natively: the
  // command runs only on a change (phase changes, jet firings, switch states).
  using ChangeCommand = std::function<void(double now, std::optional<double> old)>;
  void on_change(const std::string& signal, ChangeCommand f);
  void stop(const std::string& reason);  // from a command: end the run at this check
  void log(const std::string& kind, const std::string& text,
           const std::vector<std::pair<std::string, double>>& values = {});

  // ---- modes ---------------------------------------------------------------------
  void reset();  // start: initial conditions computed, nothing integrated
  void hold();   // evaluate outputs at the current state, nothing integrated
  // Operate until a stop; commits the output files. On a NumericalFault the
  // files are committed too (rows up to the last finite state, a `fault`
  // event, manifest stop_reason "fault" and "fault": message), then it rethrows.
  RunResult go(double t_max_s);
  // Operate as go() does, but at the limit -- the last step not after t_max_s, or
  // max_steps steps from here when max_steps >= 0 -- pause instead of finishing: the
  // check at that time is done (stop conditions, row, commands), no stop event, no
  // closing row, the files stay open (stop_reason "t_max" or "steps", paused = true).
  // The next go() or advance() carries on with the next step, as one go() would have
  // (the same rows, commands and crossings; one "operate" event per call). A stop
  // condition, stop() or a fault ends the run as in go().
  RunResult advance(double t_max_s, std::int64_t max_steps = -1);
  bool paused() const { return paused_; }
  bool finished() const { return finished_; }
  bool has_stop_conditions() const { return !stops_.empty(); }
  double time() const { return sim_.time(); }
  const std::vector<std::uint32_t>& chosen_signals() const { return chosen_; }
  // Parameters changed from the diagram's defaults, for listings.
  std::vector<std::pair<std::string, double>> changed_params() const;

 private:
  struct Stop {
    std::string name;
    std::function<double()> distance;  // script condition, or signal terms (all must cross)
    struct Term {
      std::uint32_t signal = 0;
      std::string signal_name;
      Crossing dir = Crossing::Below;
      double threshold = 0.0;
      double scale = 1.0;
    };
    std::vector<Term> terms;
    double prev = 0.0;
    bool has_prev = false;
  };
  struct Timed {
    double t_next;
    double dt;  // 0 = once
    std::int64_t count = 0;
    double t_first;
    Command f;
  };
  struct Conditional {
    std::function<bool()> cond;  // empty: the signal terms below
    std::vector<Stop::Term> terms;
    Command f;
    bool was_true = false;
  };
  struct Watch {
    std::uint32_t signal = 0;
    ChangeCommand f;
    double last = 0.0;
    bool has_last = false;
  };

  void log_at(double t_s, const std::string& kind, const std::string& text,
              const std::vector<std::pair<std::string, double>>& values);
  std::uint32_t signal_id(const std::string& name) const;
  void apply_switch_parameters();
  void open_outputs();
  void gather(std::vector<double>& into) const;
  double distance(Stop& s) const;
  bool holds(const Conditional& c) const;
  std::vector<Stop::Term> resolve_terms(const std::string& what, const std::vector<StopTerm>& terms) const;
  bool check_stops(RunResult& r);
  void finish_files(const RunResult& r, const std::string& fault = "");
  std::vector<Finding> collect_findings() const;
  void abandon_files();
  // A history row: to record.csv and RunHooks::row. A row at t is written once (rows_, last_row_t_).
  bool recording() const { return csv_.is_open() || (hooks_ && hooks_->row && !recorded_.empty()); }
  bool row_pending(double t) const { return recording() && (rows_ == 0 || last_row_t_ < t); }
  void write_row(double t, const double* values);

  std::string name_;
  Simulation sim_;
  const RunHooks* hooks_ = nullptr;
  std::optional<double> steps_per_second_, t0_;
  std::optional<Scheme> scheme_;
  std::optional<bool> predictor_only_;

  std::filesystem::path out_dir_;
  OutputDirClaim out_claim_;  // out_dir_, while this run's files are open (before them: released after)
  std::string scenario_file_;
  std::vector<std::uint32_t> recorded_, reported_, chosen_;  // chosen = recorded + reported + stop signals
  std::vector<std::string> recorded_names_, reported_names_, chosen_names_;  // as the scenario wrote them
  std::vector<std::string> record_columns_;  // record{columns=}, empty = `name [unit]`
  std::string record_time_column_;           // record{time_column=}, empty = `t [s]`
  RecordSchedule schedule_;
  std::optional<double> every_s_;
  CsvRecorder csv_;
  std::int64_t rows_ = 0;
  double last_row_t_ = 0.0;
  EventLog events_;
  std::vector<std::uint32_t> step_ids_;     // record_every_step, in order
  std::vector<std::string> step_names_;
  std::vector<double> step_cur_, step_prev_;
  std::vector<double> step_row_;  // rows not yet written: t, then the values
  std::size_t step_fill_ = 0;     // doubles used in step_row_
  AtomicFile steps_file_;
  std::int64_t step_rows_ = 0;
  double step_last_t_ = 0.0;
  std::string report_json_;  // set_report_layout, as JSON ("" = none)
  std::string set_json_;     // the --set overrides applied, as JSON ("" = none)
  void apply_command_line_sets();
  void gather_steps(std::vector<double>& into) const;
  void step_row(double t_s, const double* values);
  void flush_steps();

  std::vector<Stop> stops_;
  std::vector<Timed> timed_;
  std::vector<Conditional> conds_;
  std::vector<Watch> watches_;
  std::vector<double> cur_, prev_, tmp_;
  struct PendingEvent {
    double t;
    std::string kind, text;
    std::vector<std::pair<std::string, double>> values;
  };
  std::vector<PendingEvent> pending_;  // logged before the event file is open
  double t_max_s_ = 0.0;
  bool stop_requested_ = false;
  std::string stop_reason_;
  bool finished_ = false;
  bool evaluated_ = false;  // block outputs computed (hold() or go()): get() may read them
  bool in_go_ = false;
  bool paused_ = false;  // advance() stopped at its limit: the check at time() is done
  RunResult operate(double t_max_s, std::int64_t max_steps, bool pause_at_limit);
  std::optional<double> record_after_;  // record_after(): nothing is written at or before it
  bool gated(double t) const { return record_after_ && !(t > *record_after_); }
};

}  // namespace arfds
