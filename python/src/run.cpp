#include "python/src/run.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <exception>
#include <limits>
#include <mutex>

#include "engine/kernel/error.hpp"
#include "python/src/errors.hpp"

namespace arfds::py {

namespace {

// ---- SIGINT during engine work -------------------------------------------------------------
// Python's own SIGINT handler only notes the signal; the Python code that raises
// KeyboardInterrupt runs in the main thread, and not while it waits for the engine with the
// GIL released. While any engine work watches (a go(), step(), run_scenario() or
// montecarlo(), in any thread), this handler takes SIGINT: it counts it -- the work polls the
// count between steps and stops. When the main thread is itself in such work, that work hands
// the signal to Python when it has stopped (raise_keyboard_interrupt), so that no Python
// command it calls meanwhile is interrupted; otherwise the handler calls the one it replaced
// (Python's) at once, and the main thread raises KeyboardInterrupt as usual.
std::atomic<std::uint64_t> g_sigints{0};
std::atomic<int> g_main_watchers{0};
std::mutex g_sig_mutex;
struct sigaction g_old_action;
int g_watchers = 0;

extern "C" void on_sigint(int sig, siginfo_t* info, void* ctx) {
  g_sigints.fetch_add(1, std::memory_order_relaxed);
  if (g_main_watchers.load(std::memory_order_relaxed) > 0) return;
  const struct sigaction& o = g_old_action;
  if (o.sa_flags & SA_SIGINFO) {
    if (o.sa_sigaction) o.sa_sigaction(sig, info, ctx);
  } else if (o.sa_handler != SIG_DFL && o.sa_handler != SIG_IGN && o.sa_handler) {
    o.sa_handler(sig);
  }
}

}  // namespace

static bool in_main_thread() {
  auto threading = pyb::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

SigintWatchScope::SigintWatchScope(bool on) : on_(on) {
  if (!on_) return;
  main_ = in_main_thread();
  std::lock_guard<std::mutex> lock(g_sig_mutex);
  start_ = g_sigints.load();
  if (main_) ++g_main_watchers;
  if (g_watchers++ == 0) {
    sigaction(SIGINT, nullptr, &g_old_action);
    struct sigaction a {};
    a.sa_sigaction = on_sigint;
    // The flags of the handler replaced (Python's: no SA_RESTART, so a blocking call in the
    // main thread returns EINTR and Python sees the signal).
    a.sa_flags = (g_old_action.sa_flags & ~SA_RESETHAND) | SA_SIGINFO;
    sigemptyset(&a.sa_mask);
    sigaction(SIGINT, &a, nullptr);
  }
}

SigintWatchScope::~SigintWatchScope() { end(); }

void SigintWatchScope::end() {
  if (!on_ || ended_) return;
  ended_ = true;
  std::lock_guard<std::mutex> lock(g_sig_mutex);
  if (main_) --g_main_watchers;
  if (--g_watchers == 0) sigaction(SIGINT, &g_old_action, nullptr);
}

bool SigintWatchScope::tripped() const { return on_ && g_sigints.load(std::memory_order_relaxed) != start_; }

bool watch_sigint() {
  auto signal = pyb::module_::import("signal");
  return signal.attr("getsignal")(SIGINT).is(signal.attr("default_int_handler"));
}

void raise_keyboard_interrupt() {
  if (in_main_thread()) {
    // The signal, handed to Python: its handler raises KeyboardInterrupt here.
    PyErr_SetInterruptEx(SIGINT);
    if (PyErr_CheckSignals() != 0) throw pyb::error_already_set();
  }
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw pyb::error_already_set();
}

namespace {

double finite_arg(pyb::handle v, const std::string& what) {
  if (!PyFloat_Check(v.ptr()) && !PyLong_Check(v.ptr()) && !PyBool_Check(v.ptr()))
    throw pyb::type_error(what + " must be a number, not " + std::string(pyb::str(v.get_type().attr("__name__"))));
  const double d = number_as_double(v, what);
  if (!std::isfinite(d)) throw pyb::value_error(what + " must be finite, not " + std::string(pyb::str(v)));
  return d;
}

}  // namespace

double number_as_double(pyb::handle v, const std::string& what) {
  const double d = PyFloat_AsDouble(v.ptr());  // an int past 1.8e308 (2**2000) sets OverflowError
  if (d == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    throw pyb::value_error(what + " is too large for a double");
  }
  return d;
}

PyRun::PyRun(std::shared_ptr<const Diagram> d, std::string name)
    : run_(std::make_unique<ScenarioRun>(std::move(d), std::move(name))) {
  hooks_.row = [this](const ScenarioRun&, double t, const double* v) {
    rows_.push_back(t);
    rows_.insert(rows_.end(), v, v + rec_names_.size());
  };
  hooks_.event = [this](const ScenarioRun&, double t, const std::string& kind, const std::string& text,
                        const std::vector<std::pair<std::string, double>>& values) {
    events_.push_back(Event{t, kind, text, values});
  };
  hooks_.progress = [this](const ScenarioRun&) {
    if (watch_ && watch_->tripped()) {
      interrupted_ = true;
      run_->stop("interrupted");
    }
  };
  run_->set_hooks(&hooks_);
}

PyRun::~PyRun() = default;

ScenarioRun* PyRun::mine(const char* method) const {
  if (flying_.load() && !commanding())
    throw RunError("run '" + run_->name() + "' is flying in another thread: " + method +
                   "() would use it under the flight (call it from the run's commands, or after go() returns)");
  return run_.get();
}

// Engine work on the run with the GIL released: one thread at a time (a second go() or
// step() from a command, or any of them from another thread, is refused).
class PyRun::Exclusive {
 public:
  Exclusive(PyRun& r, const char* method) : r_(r) {
    bool idle = false;
    if (!r.flying_.compare_exchange_strong(idle, true))
      throw RunError("run '" + r.name() + "' is already flying: " + method +
                     "() cannot start (go() or step() from a command, or from another thread)");
    r.flyer_ = std::this_thread::get_id();
  }
  ~Exclusive() {
    r_.flyer_ = std::thread::id();
    r_.flying_ = false;
  }
  Exclusive(const Exclusive&) = delete;
  Exclusive& operator=(const Exclusive&) = delete;

 private:
  PyRun& r_;
};

// The outcome of an operate that a command's exception ended.
void PyRun::errored() {
  last_ = RunResult{};
  last_.stop_reason = "error";
  last_.t_s = run_->time();
  last_.steps = run_->sim().steps_taken();
  result_ = pyb::none();
}

// Called from the flying thread's own commands (with the GIL taken back)?
bool PyRun::commanding() const { return flying_.load() && flyer_.load() == std::this_thread::get_id(); }

std::uint32_t PyRun::signal_id(const std::string& name) const {
  const auto s = run_->diagram().find_signal(name);
  if (!s) throw pyb::key_error("unknown signal '" + name + "' in model '" + run_->diagram().name() + "'");
  return *s;
}

pyb::handle PyRun::keep(pyb::object fn) {
  if (!PyCallable_Check(fn.ptr()))
    throw pyb::type_error("expected a function, not " + std::string(pyb::str(fn.get_type().attr("__name__"))));
  keep_.push_back(std::move(fn));
  return keep_.back();
}

void PyRun::call(pyb::handle fn) {
  pyb::gil_scoped_acquire gil;
  fn(self_);
}

void PyRun::record(const std::vector<std::string>& signals, std::optional<double> every) {
  mine("record");
  for (const auto& s : signals) signal_id(s);
  if (every && (!std::isfinite(*every) || *every < 0.0))
    throw pyb::value_error("record(every=...) must be >= 0 s and finite (0 = every step)");
  run_->record(signals, every);
  rec_names_ = signals;
  rec_units_.clear();
  for (const auto& s : signals) {
    const std::string& u = run_->diagram().signals()[signal_id(s)].unit;
    rec_units_.push_back(u.empty() ? "-" : u);  // as record.csv's header writes it
  }
}

void PyRun::report(const std::vector<std::string>& signals) {
  mine("report");
  for (const auto& s : signals) signal_id(s);
  run_->report(signals);
}

void PyRun::set(const std::string& name, double v) {
  mine("set");
  if (!run_->diagram().find_param(name) && !run_->diagram().find_signal(name))
    throw pyb::key_error("unknown parameter or input '" + name + "' in model '" + run_->diagram().name() + "'");
  if (!std::isfinite(v)) throw pyb::value_error("'" + name + "' must be finite");
  run_->set(name, v);
}

double PyRun::get(const std::string& name) const {
  mine("get");
  if (auto s = run_->diagram().find_signal(name)) return run_->sim().signal(*s);
  if (auto p = run_->diagram().find_param(name)) return run_->sim().param(*p);
  throw pyb::key_error("unknown signal or parameter '" + name + "' in model '" + run_->diagram().name() + "'");
}

void PyRun::override_signal(const std::string& name, double v) {
  mine("override");
  signal_id(name);
  if (!std::isfinite(v)) throw pyb::value_error("override '" + name + "': value must be finite");
  run_->override_signal(name, v);
}

void PyRun::release(const std::string& name) {
  mine("release");
  signal_id(name);
  run_->release_signal(name);
}

void PyRun::at(double t, pyb::object fn) {
  mine("at");
  if (!std::isfinite(t)) throw pyb::value_error("at(t, fn): t must be finite");
  const pyb::handle f = keep(std::move(fn));
  run_->at(t, [this, f] { call(f); });
}

void PyRun::every(double dt, pyb::object fn) {
  mine("every");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw pyb::value_error("every(dt, fn): dt must be > 0 s and finite");
  const pyb::handle f = keep(std::move(fn));
  run_->every(dt, [this, f] { call(f); });
}

// {"signal": NAME, "below"|"above": v [, "scale": k]} or {"all": [{...}, ...]}.
std::vector<ScenarioRun::StopTerm> PyRun::terms(pyb::handle spec, const std::string& what,
                                                bool with_scale) const {
  if (!pyb::isinstance<pyb::dict>(spec))
    throw pyb::type_error(what + ": expected a function or a dict {'signal': name, 'below'|'above': value}");
  const auto d = pyb::reinterpret_borrow<pyb::dict>(spec);
  auto one = [&](const pyb::dict& t, const std::string& where) {
    for (auto kv : t) {
      const std::string k = pyb::str(kv.first);
      if (k != "signal" && k != "below" && k != "above" && !(with_scale && k == "scale"))
        throw pyb::value_error(what + where + ": unknown key '" + k + "' (signal, below, above" +
                               (with_scale ? ", scale" : "") + ")");
    }
    if (!t.contains("signal") || !pyb::isinstance<pyb::str>(t["signal"]))
      throw pyb::type_error(what + where + ": 'signal' must be a signal name");
    ScenarioRun::StopTerm term;
    term.signal = t["signal"].cast<std::string>();
    signal_id(term.signal);
    const bool below = t.contains("below"), above = t.contains("above");
    if (below == above) throw pyb::value_error(what + where + ": give exactly one of below, above");
    term.dir = below ? ScenarioRun::Crossing::Below : ScenarioRun::Crossing::Above;
    term.threshold = finite_arg(t[below ? "below" : "above"], what + where + " threshold");
    if (t.contains("scale")) {
      term.scale = finite_arg(t["scale"], what + where + " scale");
      if (!(term.scale > 0.0)) throw pyb::value_error(what + where + ": scale must be > 0");
    }
    return term;
  };
  std::vector<ScenarioRun::StopTerm> out;
  if (d.contains("all")) {
    if (d.size() != 1) throw pyb::value_error(what + ": {'all': [...]} takes no other keys");
    const pyb::object all = d["all"];
    if (!pyb::isinstance<pyb::list>(all) && !pyb::isinstance<pyb::tuple>(all))
      throw pyb::type_error(what + ": 'all' must be a list of thresholds");
    std::size_t i = 0;
    for (auto t : all) {
      ++i;
      if (!pyb::isinstance<pyb::dict>(t)) throw pyb::type_error(what + " all[" + std::to_string(i - 1) + "]: expected a dict");
      out.push_back(one(pyb::reinterpret_borrow<pyb::dict>(t), " all[" + std::to_string(i - 1) + "]"));
    }
    if (out.empty()) throw pyb::value_error(what + ": 'all' is empty");
  } else {
    out.push_back(one(d, ""));
  }
  return out;
}

void PyRun::when(pyb::object cond, pyb::object fn) {
  mine("when");
  if (PyCallable_Check(cond.ptr())) {
    const pyb::handle c = keep(std::move(cond));
    const pyb::handle f = keep(std::move(fn));
    run_->when(
        [this, c] {
          pyb::gil_scoped_acquire gil;
          return pyb::bool_(c(self_)).cast<bool>();
        },
        [this, f] { call(f); });
    return;
  }
  auto ts = terms(cond, "when", false);
  const pyb::handle f = keep(std::move(fn));
  run_->when_signals(ts, [this, f] { call(f); });
}

void PyRun::on_change(const std::string& signal, pyb::object fn) {
  mine("on_change");
  signal_id(signal);
  const pyb::handle f = keep(std::move(fn));
  run_->on_change(signal, [this, f](double now, std::optional<double> old) {
    pyb::gil_scoped_acquire gil;
    f(self_, now, old ? pyb::object(pyb::float_(*old)) : pyb::object(pyb::none()));
  });
}

void PyRun::stop_when(const std::string& name, pyb::object cond) {
  mine("stop_when");
  if (name.empty()) throw pyb::value_error("stop_when: the condition needs a name");
  if (PyCallable_Check(cond.ptr())) {
    const pyb::handle c = keep(std::move(cond));
    run_->stop_when(name, [this, c, name] {
      pyb::gil_scoped_acquire gil;
      const pyb::object g = c(self_);
      if (PyBool_Check(g.ptr())) return g.ptr() == Py_True ? 0.0 : 1.0;
      if (PyFloat_Check(g.ptr()) || PyLong_Check(g.ptr())) return g.cast<double>();
      throw pyb::type_error("stop condition '" + name + "' must return a bool or a number, not " +
                            std::string(pyb::str(g.get_type().attr("__name__"))));
    });
    return;
  }
  run_->stop_when_all(name, terms(cond, "stop_when '" + name + "'", true));
}

void PyRun::log(const std::string& text, pyb::object values) {
  mine("log");
  std::vector<std::pair<std::string, double>> vals;
  if (!values.is_none()) {
    if (!pyb::isinstance<pyb::dict>(values)) throw pyb::type_error("log(text, values): values must be a dict {name: number}");
    for (auto kv : pyb::reinterpret_borrow<pyb::dict>(values))
      vals.emplace_back(pyb::str(kv.first), finite_arg(kv.second, "log value '" + std::string(pyb::str(kv.first)) + "'"));
    std::sort(vals.begin(), vals.end());
  }
  run_->log("script", text, vals);
}

void PyRun::set_output(const std::string& dir) { mine("set_output")->set_output(dir, ""); }

void PyRun::reset() {
  // From the run's own commands, in place (the engine says what it allows there).
  std::optional<Exclusive> own;
  if (!commanding()) own.emplace(*this, "reset");
  pyb::gil_scoped_release nogil;
  run_->reset();
}

void PyRun::hold() {
  // From the run's own commands, in place (the engine says what it allows there).
  std::optional<Exclusive> own;
  if (!commanding()) own.emplace(*this, "hold");
  if (run_->finished()) throw RunError("run '" + name() + "' has finished; make a new run with model.run()");
  if (run_->paused()) return;  // operate paused at a check: the outputs are the current state's
  pyb::gil_scoped_release nogil;
  run_->hold();
}

void PyRun::step(long n) {
  if (n < 0) throw pyb::value_error("step(n): n must be >= 0");
  operate(std::numeric_limits<double>::infinity(), n, false);
}

pyb::object PyRun::go(double t_max) {
  if (std::isnan(t_max)) throw pyb::value_error("go(t_max): t_max must be a number, not NaN");
  operate(t_max, -1, false);
  return result();
}

pyb::object PyRun::finish() {
  if (mine("finish")->finished()) return result();
  if (!run_->paused()) throw RunError("run '" + name() + "': finish() ends a run that go() or step() paused; it has not flown");
  operate(run_->time(), -1, true);
  return result();
}

pyb::object PyRun::result() {
  mine("result");
  if (result_.is_none() && (run_->paused() || run_->finished())) result_ = make_result(run_->finished());
  return result_;
}

pyb::dict PyRun::summary_of(const RunResult& r) const {
  pyb::dict s;
  s["run"] = name();
  s["interrupted"] = interrupted_;
  s["stop_reason"] = r.stop_reason;
  s["paused"] = r.paused;
  s["t"] = r.t_s;
  s["interpolated"] = r.interpolated;
  s["steps"] = r.steps;
  s["overruns"] = r.overruns;
  pyb::dict vals;
  for (const auto& [k, v] : r.values) vals[pyb::str(k)] = v;
  s["values"] = vals;
  if (r.paused) {
    s["table_clamps"] = pyb::none();  // counted when the run ends
  } else {
    pyb::list clamps;
    for (const auto& f : r.table_clamps) clamps.append(describe_finding(f));
    s["table_clamps"] = clamps;
  }
  return s;
}

// The Result of the run as it is now. A finished run's rows are handed over (no copy); a
// paused run's are copied, with the current state's row last when the schedule has none at
// this time (as a run ending here would have it); the run's own rows go on unchanged.
pyb::object PyRun::make_result(bool final) {
  const std::size_t ncols = 1 + rec_names_.size();
  std::vector<double>* data;
  if (final) {
    data = new std::vector<double>(std::move(rows_));
    rows_.clear();
  } else {
    data = new std::vector<double>(rows_);
    const bool due = !rec_names_.empty() && (data->empty() || (*data)[data->size() - ncols] < last_.t_s);
    if (due && last_.values.size() >= rec_names_.size()) {
      data->push_back(last_.t_s);
      for (std::size_t i = 0; i < rec_names_.size(); ++i) data->push_back(last_.values[i].second);
    }
  }
  pyb::capsule owner(data, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  const auto nrows = static_cast<pyb::ssize_t>(data->size() / ncols);
  pyb::array_t<double> arr({nrows, static_cast<pyb::ssize_t>(ncols)},
                           {static_cast<pyb::ssize_t>(ncols * sizeof(double)), static_cast<pyb::ssize_t>(sizeof(double))},
                           data->data(), owner);
  pyb::list columns, units;
  columns.append("t");
  units.append("s");
  for (std::size_t i = 0; i < rec_names_.size(); ++i) {
    columns.append(rec_names_[i]);
    units.append(rec_units_[i]);
  }
  pyb::list events;
  for (const auto& e : events_) {
    pyb::dict v;
    for (const auto& [k, x] : e.values) v[pyb::str(k)] = x;
    events.append(pyb::make_tuple(e.t, e.kind, e.text, v));
  }
  if (final) events_.clear();
  return pyb::module_::import("arfds._results").attr("Result")(arr, columns, units, events, summary_of(last_));
}

void PyRun::operate(double t_max, long max_steps, bool finish) {
  const Exclusive own(*this, finish ? "finish" : max_steps >= 0 ? "step" : "go");
  if (run_->finished()) throw RunError("run '" + name() + "' has finished; make a new run with model.run()");
  self_ = pyb::cast(this, pyb::return_value_policy::reference);
  result_ = pyb::none();
  RunResult r;
  std::exception_ptr err;
  bool tripped = false;
  {
    SigintWatchScope watch(watch_sigint());
    watch_ = &watch;
    pyb::gil_scoped_release nogil;
    try {
      r = finish ? run_->go(t_max) : run_->advance(t_max, max_steps);
    } catch (...) {
      err = std::current_exception();
    }
    watch_ = nullptr;
    watch.end();  // first: a SIGINT from here on goes to Python's handler, none is lost
    tripped = watch.tripped();
  }
  self_ = pyb::none();
  if (err) {
    try {
      std::rethrow_exception(err);
    } catch (const NumericalFault& e) {
      last_ = RunResult{};
      last_.stop_reason = "fault";
      last_.t_s = run_->time();
      result_ = make_result(true);
      pyb::dict s = result_.attr("summary");
      s["fault"] = text(e.what());
      s["steps"] = run_->sim().steps_taken();
      raise(run_fault(e.what(), result_));
    } catch (...) {
      // Anything else (a command's own exception, a stop condition's wrong type, an engine
      // error) ends the operate: its Result says so and where (it said stop_reason '' at
      // t = 0 before).
      errored();
      throw;
    }
  }
  last_ = std::move(r);
  if (tripped) {
    result_ = make_result(run_->finished());
    raise_keyboard_interrupt();  // run.result holds the history up to the stop
  }
}

}  // namespace arfds::py
