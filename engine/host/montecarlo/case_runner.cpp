#include "engine/host/montecarlo/case_runner.hpp"

#include <lua.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/kernel/input_file.hpp"
#include "engine/host/lua_scenario.hpp"
#include "engine/host/lua_sandbox.hpp"
#include "engine/host/wall_clock.hpp"

namespace arfds::mc {

namespace fs = std::filesystem;

std::string run_name(std::uint64_t run) {
  char b[32];
  std::snprintf(b, sizeof b, "run%06llu", static_cast<unsigned long long>(run));
  return b;
}

namespace {

// Peaks and time outside limits, gathered between steps from the run's
// signals (ids resolved once per run: no string lookup on the step path).
struct Tracker {
  const StudySpec* spec = nullptr;
  const ScenarioRun* run = nullptr;
  std::int64_t last_step = -1;
  std::vector<std::int64_t> peak_id, abs_id, out_id;
  std::vector<double> peak, abs_peak, out_time;

  void reset() {
    run = nullptr;
    last_step = -1;
    peak.assign(spec->peak.size(), std::nan(""));
    abs_peak.assign(spec->peak_abs.size(), std::nan(""));
    out_time.assign(spec->outside.size(), std::nan(""));
  }
  static std::int64_t id(const Diagram& d, const std::string& s) {
    auto i = d.find_signal(s);
    return i ? static_cast<std::int64_t>(*i) : -1;
  }
  void begin(const ScenarioRun& r) {
    reset();
    run = &r;
    const Diagram& d = r.diagram();
    peak_id.clear();
    abs_id.clear();
    out_id.clear();
    for (const auto& s : spec->peak) peak_id.push_back(id(d, s));
    for (const auto& s : spec->peak_abs) abs_id.push_back(id(d, s));
    for (const auto& o : spec->outside) out_id.push_back(id(d, o.signal));
    for (std::size_t i = 0; i < out_id.size(); ++i)
      if (out_id[i] >= 0) out_time[i] = 0.0;
  }
  // Every step's state before the step (the progress hook), and the last one at the stop
  // (after_stop: without it a peak missed the final step, below the final value). The stop's
  // state ends no interval, so it adds no time outside.
  void observe(const ScenarioRun& r, bool count_time = true) {
    const Simulation& sim = r.sim();
    // A new run (or a new run at a recycled address: its step count restarts).
    if (&r != run || sim.steps_taken() < last_step) begin(r);
    last_step = sim.steps_taken();
    for (std::size_t i = 0; i < peak_id.size(); ++i) {
      if (peak_id[i] < 0) continue;
      const double v = sim.signal(static_cast<std::uint32_t>(peak_id[i]));
      if (std::isnan(peak[i]) || v > peak[i]) peak[i] = v;
    }
    for (std::size_t i = 0; i < abs_id.size(); ++i) {
      if (abs_id[i] < 0) continue;
      const double v = std::abs(sim.signal(static_cast<std::uint32_t>(abs_id[i])));
      if (std::isnan(abs_peak[i]) || v > abs_peak[i]) abs_peak[i] = v;
    }
    if (!count_time) return;
    const double h = sim.context().h;
    for (std::size_t i = 0; i < out_id.size(); ++i) {
      if (out_id[i] < 0) continue;
      const double v = sim.signal(static_cast<std::uint32_t>(out_id[i]));
      if (v <= spec->outside[i].min || v >= spec->outside[i].max) out_time[i] += h;
    }
  }
};

std::string first_line(const std::string& s) {
  std::string l = s.substr(0, s.find('\n'));
  if (l.size() > 300) l = l.substr(0, 300) + "...";
  return l;
}

}  // namespace

struct CaseRunner::Impl {
  LuaHost host;
  lua_State* L = nullptr;
  int study_ref = LUA_NOREF;
  Tracker tracker;
  double case_time_limit_s = 0.0;
  std::function<bool()> cancelled;
  ~Impl() {
    if (L) lua_close(L);
  }
};

CaseRunner::CaseRunner(const fs::path& script, const fs::path& work_dir, const ModelMap& models, bool quiet)
    : p_(std::make_unique<Impl>()) {
  LuaHost& h = p_->host;
  std::error_code ec;
  (void)ec;
  if (const std::string what = input_file_problem(script.string()); !what.empty())
    throw StudyLoadError(script.string() + ": error: cannot open the scenario file: " + what, 3);
  h.script = fs::canonical(script);
  h.paths.script_dir = h.script.parent_path();
  fs::create_directories(work_dir);
  h.paths.out_dir = fs::canonical(work_dir);
  h.final_out = h.paths.out_dir;
  h.models = models;
  h.hooks.progress = [this](const ScenarioRun& r) {
    if (p_->cancelled && p_->cancelled()) throw RunError("interrupted");
    p_->tracker.observe(r);
  };
  h.hooks.after_stop = [this](const ScenarioRun& r) { p_->tracker.observe(r, false); };
  p_->L = new_sandboxed_state(h.paths);
  lua_State* L = p_->L;
  open_arfds_api(L, &h);
  open_montecarlo_api(L);
  if (quiet) {
    lua_pushcfunction(L, [](lua_State*) { return 0; });
    lua_setglobal(L, "print");
  }
  lua_pushcfunction(L, lua_traceback_handler);
  if (luaL_loadfilex(L, h.script.c_str(), "t") != LUA_OK)
    throw StudyLoadError(lua_tostring(L, -1) ? lua_tostring(L, -1) : "cannot load the scenario", 3);
  if (const int st = lua_pcall(L, 0, 1, 1); st != LUA_OK)
    throw StudyLoadError(sandbox_error_text(L, st, "the scenario failed"), h.input_error ? 3 : 1);
  if (!lua_istable(L, -1))
    throw StudyLoadError(h.script.string() +
                             ": error: a Monte Carlo scenario returns its study table "
                             "{dispersions = ..., success = ..., case = function(c) ... end}",
                         3);
  p_->study_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  lua_settop(L, 0);
}

CaseRunner::~CaseRunner() = default;

void CaseRunner::set_case_time_limit(double seconds) { p_->case_time_limit_s = seconds; }

void CaseRunner::set_cancel(std::function<bool()> cancelled) { p_->cancelled = std::move(cancelled); }

const ModelMap& CaseRunner::models() const { return p_->host.models; }

StudySpec CaseRunner::read_spec() const {
  lua_State* L = p_->L;
  lua_rawgeti(L, LUA_REGISTRYINDEX, p_->study_ref);
  StudySpec s;
  const std::string where = p_->host.script.string() + ": error: ";
  try {
    s = read_study(L, -1);
  } catch (const std::exception& e) {
    lua_pop(L, 1);
    throw StudyLoadError(where + e.what(), 3);
  }
  lua_pop(L, 1);
  const auto& ms = p_->host.models;
  auto any = [&](auto pred) {
    return std::any_of(ms.begin(), ms.end(), [&](const auto& m) { return pred(*m.second); });
  };
  for (const auto& d : s.dispersions) {
    const bool known = any([&](const Diagram& g) {
      if (g.find_param(d.name)) return true;
      auto sig = g.find_signal(d.name);
      return sig && g.signals()[*sig].producer < 0;
    });
    if (!known)
      throw StudyLoadError(where + "dispersion '" + d.name +
                               "' is neither a parameter nor a free input of any model the scenario loads",
                           3);
  }
  std::vector<std::string> sigs = s.final_signals;
  sigs.insert(sigs.end(), s.peak.begin(), s.peak.end());
  sigs.insert(sigs.end(), s.peak_abs.begin(), s.peak_abs.end());
  for (const auto& o : s.outside) sigs.push_back(o.signal);
  for (const auto& n : sigs)
    if (!any([&](const Diagram& g) { return g.find_signal(n).has_value(); }))
      throw StudyLoadError(where + "metric signal '" + n + "' is not a signal of any model the scenario loads", 3);
  // Each column's unit: the parameter's or the signal's, from the first model that has it.
  auto param_unit = [&](const std::string& n) {
    for (const auto& [k, g] : ms) {
      if (auto id = g->find_param(n)) return g->params().info(*id).unit;
      if (auto sig = g->find_signal(n)) return g->signals()[*sig].unit;
    }
    return std::string();
  };
  auto signal_unit = [&](const std::string& n) {
    for (const auto& [k, g] : ms)
      if (auto sig = g->find_signal(n)) return g->signals()[*sig].unit;
    return std::string();
  };
  for (const auto& d : s.dispersions) s.input_units.push_back(param_unit(d.name));
  s.metric_units = {"s", ""};  // t_s, steps (a count)
  for (const auto& n : s.final_signals) s.metric_units.push_back(signal_unit(n));
  for (const auto& n : s.peak) s.metric_units.push_back(signal_unit(n));
  for (const auto& n : s.peak_abs) s.metric_units.push_back(signal_unit(n));
  for (std::size_t i = 0; i < s.outside.size(); ++i) s.metric_units.push_back("s");
  return s;
}

Row CaseRunner::run(const StudySpec& spec, std::uint64_t seed, std::uint64_t k, const fs::path& history_dir) {
  Impl& p = *p_;
  lua_State* L = p.L;
  LuaHost& h = p.host;
  p.tracker.spec = &spec;
  p.tracker.reset();
  h.runs.clear();
  h.run_params.clear();
  h.run_names.clear();
  h.run_counter = 0;

  sandbox_reset_budget(L);  // the instruction budget is per case
  h.paths.output.used = 0;  // and the output budget
  OutputBudgetScope output_budget(&h.paths.output);
  // So is the wall clock: the Lua hook and run:go both check this deadline.
  h.hooks.deadline.reset();
  h.paths.limits.deadline.reset();
  if (p.case_time_limit_s > 0.0) {
    const auto deadline = std::chrono::steady_clock::now() + wall_seconds(p.case_time_limit_s);
    h.hooks.deadline = deadline;
    h.hooks.time_limit_s = p.case_time_limit_s;
    h.paths.limits.deadline = deadline;
    h.paths.limits.time_limit_s = p.case_time_limit_s;
  }

  Row row;
  row.run = k;
  row.values = draw_inputs(spec.dispersions, seed, k);
  const bool history = !history_dir.empty();

  // math.random inside a case is seeded from (seed, run) too, so it reproduces.
  Stream rs(seed, k, "math.random");
  lua_getglobal(L, "math");
  lua_getfield(L, -1, "randomseed");
  lua_pushinteger(L, static_cast<lua_Integer>(rs.next_u64() >> 1));
  lua_pushinteger(L, static_cast<lua_Integer>(rs.next_u64() >> 1));
  lua_call(L, 2, 0);
  lua_pop(L, 1);

  lua_pushcfunction(L, lua_traceback_handler);
  const int handler = lua_gettop(L);
  lua_rawgeti(L, LUA_REGISTRYINDEX, p.study_ref);
  lua_getfield(L, -1, "case");
  lua_remove(L, -2);
  lua_createtable(L, 0, 6);
  lua_pushinteger(L, static_cast<lua_Integer>(k));
  lua_setfield(L, -2, "index");
  lua_pushstring(L, run_name(k).c_str());
  lua_setfield(L, -2, "name");
  lua_pushinteger(L, static_cast<lua_Integer>(seed));
  lua_setfield(L, -2, "seed");
  lua_pushboolean(L, history);
  lua_setfield(L, -2, "history");
  lua_createtable(L, 0, static_cast<int>(spec.dispersions.size()));
  for (std::size_t i = 0; i < spec.dispersions.size(); ++i) {
    lua_pushnumber(L, row.values[i]);
    lua_setfield(L, -2, spec.dispersions[i].name.c_str());
  }
  lua_setfield(L, -2, "params");
  lua_createtable(L, static_cast<int>(spec.final_signals.size()), 0);
  for (std::size_t i = 0; i < spec.final_signals.size(); ++i) {
    lua_pushstring(L, spec.final_signals[i].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  lua_setfield(L, -2, "report");
  const int status = lua_pcall(L, 1, 0, handler);
  const bool ok = status == LUA_OK;
  std::string error;
  if (!ok) error = sandbox_error_text(L, status, "error in the case function");
  lua_settop(L, 0);

  const double nan = std::nan("");
  const ScenarioRunSummary* last = h.runs.empty() ? nullptr : &h.runs.back();
  auto final_value = [&](const std::string& n) {
    if (!last) return nan;
    for (const auto& [name, v] : last->result.values)
      if (name == n) return v;
    return nan;
  };
  row.values.push_back(last ? last->result.t_s : nan);
  row.values.push_back(last ? static_cast<double>(last->result.steps) : nan);
  bool missing = false;
  for (const auto& s : spec.final_signals) {
    row.values.push_back(final_value(s));
    missing = missing || (last && std::isnan(row.values.back()));
  }
  for (double v : p.tracker.peak) row.values.push_back(v);
  for (double v : p.tracker.abs_peak) row.values.push_back(v);
  for (double v : p.tracker.out_time) row.values.push_back(v);

  if (!ok) {
    row.ok = false;
    row.reason = "error: " + first_line(error);
  } else if (!last) {
    row.ok = false;
    row.reason = "error: the case function ran no run (it must call run:go)";
  } else if (std::find(spec.success.begin(), spec.success.end(), last->result.stop_reason) == spec.success.end()) {
    row.ok = false;
    row.reason = "stop: " + last->result.stop_reason;
  } else if (missing) {
    row.ok = false;
    row.reason = "error: a final metric signal is not in the run's result (report it: run:report(c.report))";
  } else {
    row.ok = true;
    row.reason = last->result.stop_reason;
    // success.limits: the first metric outside its limits fails the run (by name order).
    const auto columns = spec.metric_columns();
    const std::size_t first_metric = spec.dispersions.size();
    for (const auto& lim : spec.limits) {
      const auto at = std::find(columns.begin(), columns.end(), lim.metric) - columns.begin();
      const double v = row.values[first_metric + static_cast<std::size_t>(at)];
      std::string why;
      if (std::isnan(v)) why = "limit: " + lim.metric + " is NaN";
      else if (v > lim.max) why = "limit: " + lim.metric + " > " + format_double(lim.max);
      else if (v < lim.min) why = "limit: " + lim.metric + " < " + format_double(lim.min);
      if (!why.empty()) {
        row.ok = false;
        row.reason = why;
        break;
      }
    }
  }

  // Free the case's runs (each holds a Simulation) so memory stays flat, then
  // keep or drop their files.
  h.runs.clear();
  h.run_params.clear();
  lua_gc(L, LUA_GCCOLLECT);
  std::error_code ec;
  if (history) {
    // Every run folder the case left, also that of a run that raised an error
    // (it is not in h.runs, and its history is the one most wanted).
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(h.paths.out_dir, ec))
      if (e.is_directory(ec)) left.push_back(e.path().filename().string());
    std::sort(left.begin(), left.end());
    for (const auto& n : left) {
      const fs::path from = h.paths.out_dir / n;
      const fs::path to = left.size() == 1 ? history_dir : history_dir / n;
      fs::create_directories(to.parent_path());
      fs::remove_all(to, ec);
      fs::rename(from, to);
    }
  }
  for (const auto& e : fs::directory_iterator(h.paths.out_dir, ec)) fs::remove_all(e.path(), ec);
  return row;
}

}  // namespace arfds::mc
