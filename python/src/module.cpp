// The compiled part of the Python module `arfds` (imported as arfds._arfds; python/arfds
// wraps it): Model (a loaded diagram), Run (python/src/run.hpp), and the scenario and
// Monte Carlo entry points, each releasing the GIL while the engine works.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/host/montecarlo/driver.hpp"
#include "engine/host/scenario_host.hpp"
#include "python/src/errors.hpp"
#include "python/src/run.hpp"

namespace pyb = pybind11;
using namespace arfds;
using arfds::py::PyRun;

namespace {

struct PyModel {
  std::shared_ptr<const Diagram> diagram;
  int runs = 0;
};

bool valid_run_name(const std::string& s) {
  if (s.empty() || s == "." || s == "..") return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

// A diagram with every problem of its file listed: Diagram::load stops at the first one,
// Diagram::check collects the block-level ones.
std::shared_ptr<const Diagram> load_diagram(const std::filesystem::path& file) {
  pyb::gil_scoped_release nogil;
  try {
    return Diagram::load(file);
  } catch (const LoadErrors&) {
    throw;
  } catch (const LoadError&) {
    Diagram::check(file);  // throws LoadErrors when there is more to say
    throw;
  }
}

Scheme scheme_of(pyb::handle s) {
  if (pyb::isinstance<pyb::str>(s)) {
    const auto v = s.cast<std::string>();
    if (v == "RK2") return Scheme::RK2;
    if (v == "RK4") return Scheme::RK4;
    if (v == "AM2") return Scheme::AM2;
    if (v == "AM4") return Scheme::AM4;
    throw pyb::value_error("scheme must be 'RK2', 'RK4', 'AM2' or 'AM4' (or ISKEM 1-4), not '" + v + "'");
  }
  if (PyLong_Check(s.ptr()) && !PyBool_Check(s.ptr())) {
    int overflow = 0;  // 2**63 is not a C long: a ValueError like any other number, not a cast error
    const long k = PyLong_AsLongAndOverflow(s.ptr(), &overflow);
    if (overflow == 0 && k >= 1 && k <= 4) return static_cast<Scheme>(k);
    throw pyb::value_error("scheme must be 'RK2', 'RK4', 'AM2' or 'AM4' (or ISKEM 1-4), not " + std::string(pyb::str(s)));
  }
  throw pyb::type_error("scheme must be a string such as 'RK2' or an ISKEM number 1-4");
}

std::unique_ptr<PyRun> make_run(PyModel& m, std::optional<std::string> name, std::optional<double> sps,
                                pyb::object scheme, std::optional<bool> predictor_only, std::optional<double> t0,
                                std::optional<pyb::dict> params, std::optional<std::filesystem::path> out) {
  const std::string nm = name ? *name : "run" + std::to_string(++m.runs);
  if (!valid_run_name(nm)) throw pyb::value_error("run name '" + nm + "': letters, digits, '_', '-' or '.'");
  auto r = std::make_unique<PyRun>(m.diagram, nm);
  if (sps) {
    if (!std::isfinite(*sps) || !(*sps > 0.0)) throw pyb::value_error("steps_per_second must be > 0 and finite");
    if (*sps > 1e6) throw pyb::value_error("steps_per_second must be at most 1e6");
    r->run().set_steps_per_second(*sps);
  }
  if (!scheme.is_none()) r->run().set_scheme(scheme_of(scheme));
  if (predictor_only) r->run().set_predictor_only(*predictor_only);
  if (t0) {
    if (!std::isfinite(*t0)) throw pyb::value_error("t0 must be finite");
    r->run().set_t0(*t0);
  }
  if (params) {
    for (auto kv : *params) {
      if (!pyb::isinstance<pyb::str>(kv.first)) throw pyb::type_error("params keys must be parameter names (str)");
      const std::string pn = kv.first.cast<std::string>();
      const pyb::handle v = kv.second;
      if (!PyFloat_Check(v.ptr()) && !PyLong_Check(v.ptr()))
        throw pyb::type_error("params['" + pn + "'] must be a number, not " +
                              std::string(pyb::str(v.get_type().attr("__name__"))));
      if (!m.diagram->find_param(pn) && !m.diagram->find_signal(pn))
        throw pyb::key_error("unknown parameter '" + pn + "' in model '" + m.diagram->name() + "'");
      r->set(pn, arfds::py::number_as_double(v, "params['" + pn + "']"));
    }
  }
  if (out) r->set_output(std::filesystem::absolute(*out).string());
  return r;
}

pyb::list check_model(const PyModel& m) {
  pyb::list problems;
  {
    try {
      pyb::gil_scoped_release nogil;
      Diagram::check(m.diagram->file());
    } catch (const LoadErrors& e) {
      for (const auto& x : e.all()) problems.append(arfds::py::text(x.what()));
      return problems;
    } catch (const LoadError& e) {
      problems.append(arfds::py::text(e.what()));
      return problems;
    }
  }
  // Run start: initial conditions computed and the outputs evaluated at them (no integration).
  try {
    ScenarioRun r(m.diagram, "check");
    pyb::gil_scoped_release nogil;
    r.hold();
  } catch (const RunError& e) {
    problems.append(arfds::py::text(e.what()));
  }
  return problems;
}

// ---- Lua scenarios and studies ------------------------------------------------------------

pyb::dict scenario(const std::filesystem::path& script, const std::filesystem::path& out, bool quiet,
                   double time_limit_s) {
  if (!std::isfinite(time_limit_s) || time_limit_s < 0.0) throw pyb::value_error("time_limit must be >= 0 s");
  ScenarioOptions o;
  o.out_dir = out;
  o.quiet = quiet;
  o.time_limit_s = time_limit_s;
  // Ctrl-C: the run being flown stops between two steps (the script fails with that error).
  arfds::py::SigintWatchScope scope(arfds::py::watch_sigint());
  o.hooks.progress = [&scope](const ScenarioRun&) {
    if (scope.tripped()) throw RunError("interrupted (SIGINT)");
  };
  ScenarioOutcome r;
  {
    pyb::gil_scoped_release nogil;
    r = run_scenario(script, o);
  }
  scope.end();
  if (scope.tripped()) arfds::py::raise_keyboard_interrupt();  // the script failed; no output kept
  pyb::dict d;
  d["exit_code"] = r.exit_code;
  d["error"] = r.error;
  d["problems"] = r.problems;
  d["results_json"] = r.results_json;
  d["out_dir"] = r.out_dir.string();
  d["partial_output"] = r.partial_output;
  d["interrupted"] = scope.tripped();
  pyb::list runs;
  for (const auto& s : r.runs) {
    pyb::dict x;
    x["name"] = s.name;
    x["out_dir"] = s.out_dir.string();
    x["stop_reason"] = s.result.stop_reason;
    x["t"] = s.result.t_s;
    x["interpolated"] = s.result.interpolated;
    x["steps"] = s.result.steps;
    x["overruns"] = s.result.overruns;
    pyb::dict vals;
    for (const auto& [k, v] : s.result.values) vals[pyb::str(k)] = v;
    x["values"] = vals;
    pyb::list clamps;
    for (const auto& f : s.result.table_clamps) clamps.append(describe_finding(f));
    x["table_clamps"] = clamps;
    runs.append(x);
  }
  d["runs"] = runs;
  return d;
}

pyb::dict montecarlo(const std::filesystem::path& script, std::uint64_t runs, std::uint64_t seed, unsigned jobs,
                     const std::filesystem::path& out, std::vector<std::uint64_t> only, bool quiet) {
  if (runs == 0) throw pyb::value_error("montecarlo: runs must be >= 1");
  mc::StudyOptions o;
  o.script = script;
  o.out_dir = out;
  o.runs = runs;
  o.seed = seed;
  o.jobs = jobs;
  o.only = std::move(only);
  o.quiet = quiet;
  for (auto k : o.only)
    if (k >= runs) throw pyb::value_error("montecarlo: only=" + std::to_string(k) + " is not a run index (0 .. runs-1)");
  // Ctrl-C: the cases in flight stop between two steps, the workers end, no result files.
  arfds::py::SigintWatchScope scope(arfds::py::watch_sigint());
  if (scope.on()) o.cancelled = [&scope] { return scope.tripped(); };
  mc::StudyOutcome r;
  {
    pyb::gil_scoped_release nogil;
    r = mc::run_study(o, nullptr);
  }
  scope.end();
  if (scope.tripped()) arfds::py::raise_keyboard_interrupt();
  pyb::dict d;
  d["exit_code"] = r.exit_code;
  d["error"] = r.error;
  d["ran"] = r.ran;
  d["resumed"] = r.resumed;
  d["failures"] = r.failures;
  d["rows"] = r.rows;
  d["complete"] = r.complete;
  d["wall_s"] = r.wall_s;
  return d;
}

}  // namespace

PYBIND11_MODULE(_arfds, m) {
  m.doc() = "The compiled core of arfds (use the package `arfds`, which wraps it).";
  arfds::py::register_errors();
  m.attr("version") = ARFDS_VERSION;

  pyb::class_<PyModel>(m, "Model", "A loaded diagram (arfds.load): its parameters and signals, and runs of it.")
      .def_property_readonly("name", [](const PyModel& x) { return x.diagram->name(); }, "The diagram's name.")
      .def_property_readonly("file", [](const PyModel& x) { return x.diagram->file(); }, "The diagram file.")
      .def_property_readonly(
          "parameters",
          [](const PyModel& x) {
            auto P = pyb::module_::import("arfds._results").attr("Parameter");
            pyb::dict d;
            for (const auto& p : x.diagram->params().all()) d[pyb::str(p.name)] = P(p.default_value, p.unit, p.meaning);
            return d;
          },
          "Every run parameter: name -> Parameter(value, unit, meaning), value the diagram's default.")
      .def_property_readonly(
          "signals",
          [](const PyModel& x) {
            pyb::dict d;
            for (const auto& n : x.diagram->signal_names()) {
              const std::string& u = x.diagram->signals()[*x.diagram->find_signal(n)].unit;
              d[pyb::str(n)] = u.empty() ? "-" : u;
            }
            return d;
          },
          "Every signal name a run knows (ports, short names, exports): name -> unit ('-' when none, as record.csv writes it).")
      .def("check", &check_model,
           "Every problem of the diagram file (each 'file:line:column: error: ...'), then of a run's start\n"
           "(initial conditions and the outputs at them). An empty list: nothing wrong.")
      .def("run", &make_run, pyb::arg("name") = pyb::none(), pyb::arg("steps_per_second") = pyb::none(),
           pyb::arg("scheme") = pyb::none(), pyb::arg("predictor_only") = pyb::none(), pyb::arg("t0") = pyb::none(),
           pyb::arg("params") = pyb::none(), pyb::arg("out") = pyb::none(),
           "run(name=None, steps_per_second=None, scheme=None, predictor_only=None, t0=None, params=None, out=None)\n\n"
           "A new run of this model (not started). steps_per_second (IDELT) and scheme ('RK2', 'RK4', 'AM2',\n"
           "'AM4' or ISKEM 1-4) default to the model's parameters; params: {name: value} for run parameters\n"
           "and free inputs; out: a folder for record.csv, events.jsonl and manifest.json as `arfds run`\n"
           "writes them (None: results in memory only).")
      .def("__repr__", [](const PyModel& x) { return "<arfds.Model '" + x.diagram->name() + "' from " + x.diagram->file() + ">"; });

  m.def("load", [](const std::filesystem::path& file) { return PyModel{load_diagram(file), 0}; }, pyb::arg("file"),
        "load(file) -> Model\n\nLoad a YAML diagram (and every file it includes). Raises DiagramError listing every problem.");

  pyb::class_<PyRun>(m, "Run", "One run of a model: configure, add commands and stop conditions, then go().")
      .def_property_readonly("name", &PyRun::name)
      .def_property_readonly("time", &PyRun::time, "The run's time now (s).")
      .def_property_readonly("started", &PyRun::started, "Reset (initial conditions computed) yet?")
      .def_property_readonly("finished", &PyRun::finished,
                             "The run has ended: a stop condition, stop(), Ctrl-C, a fault, or finish().")
      .def_property_readonly("paused", &PyRun::paused,
                             "go() or step() reached its limit: the run carries on at the next go() or step().")
      .def_property_readonly("result", &PyRun::result,
                             "The run's Result as it is now (None before it has flown): the history so far while paused.")
      .def("record", &PyRun::record, pyb::arg("signals"), pyb::arg("every") = pyb::none(),
           "record(signals, every=None)\n\nKeep these signals' history. every: None = the model's CNGRATE/OFTEN\n"
           "schedule (else every step), 0 = every step, dt > 0 = at multiples of dt s.")
      .def("report", &PyRun::report, pyb::arg("signals"), "report(signals): also give these signals' values at the stop.")
      .def("set", &PyRun::set, pyb::arg("name"), pyb::arg("value"),
           "set(name, value): a run parameter (before the start) or a free input signal (any time).")
      .def("get", &PyRun::get, pyb::arg("name"), "get(name) -> float: a signal's value now, else a parameter's.")
      .def("__getitem__", &PyRun::get, pyb::arg("name"), "run[name]: the same as get(name).")
      .def("override", &PyRun::override_signal, pyb::arg("signal"), pyb::arg("value"),
           "override(signal, value): force a computed signal to value from now on, until release().")
      .def("release", &PyRun::release, pyb::arg("signal"), "release(signal): end an override.")
      .def("at", &PyRun::at, pyb::arg("t"), pyb::arg("fn"), "at(t, fn): call fn(run) at the first step at or after t s.")
      .def("every", &PyRun::every, pyb::arg("dt"), pyb::arg("fn"), "every(dt, fn): call fn(run) every dt s from now.")
      .def("when", &PyRun::when, pyb::arg("cond"), pyb::arg("fn"),
           "when(cond, fn): call fn(run) each time cond goes from false to true. cond: a function of the run\n"
           "returning a bool, or thresholds checked in C++: {'signal': 'h_ft', 'below': 7e4} ('above' for going\n"
           "up), {'all': [{...}, {...}]} when every one holds.")
      .def("on_change", &PyRun::on_change, pyb::arg("signal"), pyb::arg("fn"),
           "on_change(signal, fn): call fn(run, new, old) when the signal's value changes (old None at first).")
      .def(
          "stop_when",
          [](PyRun& r, const std::string& name, pyb::object cond, pyb::kwargs kw) {
            if (cond.is_none()) cond = pyb::dict(kw);
            else if (kw.size()) throw pyb::type_error("stop_when: give a condition or keywords, not both");
            r.stop_when(name, cond);
          },
          pyb::arg("name"), pyb::arg("cond") = pyb::none(),
          "stop_when(name, cond) or stop_when(name, signal=..., below=...|above=..., scale=...)\n\n"
          "Stop the run when cond's distance reaches <= 0; the crossing is placed by linear interpolation.\n"
          "cond: a function of the run returning a number (the distance) or a bool (no interpolation);\n"
          "{'signal': 'h_ft', 'below': 0}; or {'all': [{...}, {..., 'scale': 47}]} (every one crossed,\n"
          "the distance the largest scaled term). Thresholds are checked in C++ (no Python call per step).")
      .def("stop", &PyRun::stop, pyb::arg("reason") = "stop", "stop(reason='stop'): from a command: end the run at this check.")
      .def("log", &PyRun::log, pyb::arg("text"), pyb::arg("values") = pyb::none(),
           "log(text, values=None): an event ('script') in the run's event log, with {name: number} values.")
      .def("reset", &PyRun::reset, "reset(): the run's start: initial conditions computed, nothing integrated.")
      .def("hold", &PyRun::hold, "hold(): evaluate every output at the current state (resets first if needed).")
      .def("step", &PyRun::step, pyb::arg("n") = 1,
           "step(n=1)\n\nOperate n steps, as go() does (commands, stop conditions, recording), then pause. go() and\n"
           "step() carry on from there: any sequence of them flies the run one go() would (the same history).\n"
           "Returns None (run.result builds the Result when asked).")
      .def("go", &PyRun::go, pyb::arg("t_max"),
           "go(t_max) -> Result\n\nOperate until a stop condition, stop(), or the last step not after t_max s. At t_max the\n"
           "run pauses (run.paused): go() or step() again carries on, finish() ends it (the files of out=).\n"
           "Releases the GIL (other threads may fly other runs); Ctrl-C, in any thread, stops it between two\n"
           "steps and raises KeyboardInterrupt (run.result holds the history so far). A NaN/Inf raises RunFault.")
      .def("finish", &PyRun::finish,
           "finish() -> Result\n\nEnd a paused run at its current time, as a go() ending there would: the stop event\n"
           "('t_max'), the last row, and the files of out= written. On a finished run: its Result.")
      .def("__repr__", [](const PyRun& r) { return "<arfds.Run '" + r.name() + "' t=" + std::to_string(r.time()) + " s>"; });

  m.def("_run_scenario", &scenario, pyb::arg("script"), pyb::arg("out"), pyb::arg("quiet"), pyb::arg("time_limit"));
  m.def("_montecarlo", &montecarlo, pyb::arg("script"), pyb::arg("runs"), pyb::arg("seed"), pyb::arg("jobs"),
        pyb::arg("out"), pyb::arg("only"), pyb::arg("quiet"));
}
