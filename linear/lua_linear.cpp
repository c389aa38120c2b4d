// model:trim{...} and model:linearize{...} in Lua scenarios (docs/linear.md, "From Lua"),
// provided to the engine's scenario API (engine/host/lua_scenario.hpp, set_lua_model_method).
// Each flies its own run of the model to the operating point; the scenario's runs are
// untouched. Results are plain tables.
#include <lua.hpp>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "engine/kernel/error.hpp"
#include "engine/host/lua_scenario.hpp"
#include "linear/analysis.hpp"
#include "linear/output.hpp"
#include "linear/trim.hpp"

namespace arfds::linear {

namespace {

// `what` is the method ("trim"), of the model unless it names its receiver ("run:...").
[[noreturn]] void fail(const std::string& what, const std::string& msg) {
  throw RunError((what.rfind("run:", 0) == 0 ? "" : "model:") + what + ": " + msg);
}

void check_keys(lua_State* L, int t, const std::string& what, const std::set<std::string>& known) {
  lua_pushnil(L);
  while (lua_next(L, t)) {
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TSTRING) {
      lua_pop(L, 1);
      fail(what, "option keys must be names");
    }
    const std::string k = lua_tostring(L, -1);
    if (!known.count(k)) {
      lua_pop(L, 1);
      fail(what, "unknown option '" + k + "'");
    }
  }
}

double number_at(lua_State* L, int idx, const std::string& what, const std::string& name) {
  if (!lua_isnumber(L, idx)) fail(what, name + " must be a number");
  return lua_tonumber(L, idx);
}

std::string string_at(lua_State* L, int idx, const std::string& what, const std::string& name) {
  if (lua_type(L, idx) != LUA_TSTRING) fail(what, name + " must be a string");
  return lua_tostring(L, idx);
}

// t[key] as a list of strings (absent: empty).
std::vector<std::string> strings(lua_State* L, int t, const char* key, const std::string& what) {
  std::vector<std::string> v;
  lua_getfield(L, t, key);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    return v;
  }
  if (!lua_istable(L, -1)) fail(what, std::string(key) + " must be a list of signal names");
  const auto n = lua_rawlen(L, -1);
  for (lua_Integer i = 1; i <= static_cast<lua_Integer>(n); ++i) {
    lua_rawgeti(L, -1, i);
    v.push_back(string_at(L, -1, what, std::string(key) + "[" + std::to_string(i) + "]"));
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  return v;
}

// The operating point: at, params, stop, hold.
OperatingPointSpec op_spec(lua_State* L, int t, const std::string& what) {
  OperatingPointSpec s;
  lua_getfield(L, t, "at");
  if (!lua_isnil(L, -1)) s.at_s = number_at(L, -1, what, "at");
  lua_pop(L, 1);
  lua_getfield(L, t, "params");
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1)) fail(what, "params must be a table {NAME = value}");
    lua_pushnil(L);
    while (lua_next(L, -2)) {
      if (lua_type(L, -2) != LUA_TSTRING) fail(what, "params keys must be parameter names");
      const std::string k = lua_tostring(L, -2);
      const double v = lua_isboolean(L, -1) ? (lua_toboolean(L, -1) ? 1.0 : 0.0) : number_at(L, -1, what, "params." + k);
      s.params.emplace_back(k, v);
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  s.stop = strings(L, t, "stop", what);
  s.hold = strings(L, t, "hold", what);
  return s;
}

void push_matrix(lua_State* L, const Eigen::MatrixXd& m) {
  lua_createtable(L, static_cast<int>(m.rows()), 0);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    lua_createtable(L, static_cast<int>(m.cols()), 0);
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      lua_pushnumber(L, m(i, j));
      lua_rawseti(L, -2, j + 1);
    }
    lua_rawseti(L, -2, i + 1);
  }
}
void push_vector(lua_State* L, const Eigen::VectorXd& v) {
  lua_createtable(L, static_cast<int>(v.size()), 0);
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
}
void push_strings(lua_State* L, const std::vector<std::string>& v) {
  lua_createtable(L, static_cast<int>(v.size()), 0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    lua_pushstring(L, v[i].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}
void set_number(lua_State* L, const char* k, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, k);
}

int options_table(lua_State* L, const std::string& what) {
  if (!lua_istable(L, 2)) fail(what, "takes a table of options: model:" + what + "{...}");
  return 2;
}

int lua_trim(lua_State* L, const std::shared_ptr<const Diagram>& d, bool check_only) {
  const std::string what = "trim";
  const int t = options_table(L, what);
  check_keys(L, t, what, {"at", "params", "stop", "hold", "free", "equations", "force", "max_iterations"});
  const OperatingPointSpec s = op_spec(L, t, what);
  TrimSpec ts;
  lua_getfield(L, t, "free");
  if (!lua_istable(L, -1)) fail(what, "free must be a list of {signal, lo, hi[, initial]}");
  for (lua_Integer i = 1; i <= static_cast<lua_Integer>(lua_rawlen(L, -1)); ++i) {
    lua_rawgeti(L, -1, i);
    const std::string where = "free[" + std::to_string(i) + "]";
    if (!lua_istable(L, -1)) fail(what, where + " must be {signal, lo, hi[, initial]}");
    TrimFree f;
    lua_rawgeti(L, -1, 1);
    f.signal = string_at(L, -1, what, where + "[1] (the signal)");
    lua_rawgeti(L, -2, 2);
    f.lo = number_at(L, -1, what, where + "[2] (lower bound)");
    lua_rawgeti(L, -3, 3);
    f.hi = number_at(L, -1, what, where + "[3] (upper bound)");
    lua_rawgeti(L, -4, 4);
    f.initial = lua_isnil(L, -1) ? 0.5 * (f.lo + f.hi) : number_at(L, -1, what, where + "[4] (initial value)");
    lua_pop(L, 5);
    ts.free.push_back(f);
  }
  lua_pop(L, 1);
  lua_getfield(L, t, "equations");
  if (!lua_istable(L, -1)) fail(what, "equations must be a list of names or {signal, target[, tolerance]}");
  for (lua_Integer i = 1; i <= static_cast<lua_Integer>(lua_rawlen(L, -1)); ++i) {
    lua_rawgeti(L, -1, i);
    const std::string where = "equations[" + std::to_string(i) + "]";
    TrimEquation e;
    if (lua_type(L, -1) == LUA_TSTRING) {
      e.signal = lua_tostring(L, -1);
      lua_pop(L, 1);
    } else {
      if (!lua_istable(L, -1)) fail(what, where + " must be a name or {signal, target[, tolerance]}");
      lua_rawgeti(L, -1, 1);
      e.signal = string_at(L, -1, what, where + "[1] (the signal)");
      lua_rawgeti(L, -2, 2);
      if (!lua_isnil(L, -1)) e.target = number_at(L, -1, what, where + "[2] (target)");
      lua_rawgeti(L, -3, 3);
      if (!lua_isnil(L, -1)) e.tolerance = number_at(L, -1, what, where + "[3] (tolerance)");
      lua_pop(L, 4);
    }
    ts.equations.push_back(e);
  }
  lua_pop(L, 1);
  lua_getfield(L, t, "force");
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1)) fail(what, "force must be a table {SIGNAL = value}");
    lua_pushnil(L);
    while (lua_next(L, -2)) {
      if (lua_type(L, -2) != LUA_TSTRING) fail(what, "force keys must be signal names");
      const std::string k = lua_tostring(L, -2);
      ts.force.emplace_back(k, number_at(L, -1, what, "force." + k));
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  lua_getfield(L, t, "max_iterations");
  if (!lua_isnil(L, -1)) {
    const double n = number_at(L, -1, what, "max_iterations");
    if (!(n >= 1 && n <= 1e6)) fail(what, "max_iterations must be 1 .. 1e6");
    ts.max_iterations = static_cast<int>(n);
  }
  lua_pop(L, 1);
  lua_newtable(L);
  if (check_only) return 1;  // `arfds check`: the options only
  TrimResult r;
  double time = 0;
  try {
    OperatingPoint op(d, s);
    r = trim(op, ts);
    time = op.time();
  } catch (const LinearError& e) {
    fail(what, e.what());
  }
  lua_pushboolean(L, r.converged);
  lua_setfield(L, -2, "converged");
  lua_pushinteger(L, r.iterations);
  lua_setfield(L, -2, "iterations");
  set_number(L, "condition", r.condition);
  set_number(L, "t", time);
  lua_pushstring(L, r.message.c_str());
  lua_setfield(L, -2, "message");
  lua_newtable(L);
  for (std::size_t j = 0; j < ts.free.size(); ++j) set_number(L, ts.free[j].signal.c_str(), r.values[j]);
  lua_setfield(L, -2, "values");
  lua_newtable(L);
  for (std::size_t j = 0; j < ts.free.size(); ++j) {
    lua_pushboolean(L, r.at_bound[j]);
    lua_setfield(L, -2, ts.free[j].signal.c_str());
  }
  lua_setfield(L, -2, "at_bound");
  lua_newtable(L);
  for (std::size_t i = 0; i < ts.equations.size(); ++i) set_number(L, ts.equations[i].signal.c_str(), r.residuals[i]);
  lua_setfield(L, -2, "residuals");
  return 1;
}

int lua_linearize(lua_State* L, const std::shared_ptr<const Diagram>& d, bool check_only) {
  const std::string what = "linearize";
  const int t = options_table(L, what);
  check_keys(L, t, what, {"at", "params", "stop", "hold", "inputs", "outputs", "discrete", "sample_steps"});
  const OperatingPointSpec s = op_spec(L, t, what);
  const auto ins = strings(L, t, "inputs", what), outs = strings(L, t, "outputs", what);
  lua_getfield(L, t, "discrete");
  const bool discrete = lua_toboolean(L, -1);
  lua_pop(L, 1);
  LinearizeOptions lo;
  lua_getfield(L, t, "sample_steps");
  if (!lua_isnil(L, -1)) {
    const double k = number_at(L, -1, what, "sample_steps");
    if (!(k >= 1 && k <= 100000) || k != static_cast<double>(static_cast<int>(k))) fail(what, "sample_steps must be a whole number 1 .. 100000");
    lo.steps_per_sample = static_cast<int>(k);
  }
  lua_pop(L, 1);
  lua_newtable(L);
  if (check_only) return 1;
  LinearModel m;
  std::vector<Mode> md;
  try {
    OperatingPoint op(d, s);
    m = discrete ? linearize_discrete(op, ins, outs, lo) : linearize_continuous(op, ins, outs, lo);
    md = modes(m);
  } catch (const LinearError& e) {
    fail(what, e.what());
  }
  push_matrix(L, m.A);
  lua_setfield(L, -2, "A");
  push_matrix(L, m.B);
  lua_setfield(L, -2, "B");
  push_matrix(L, m.C);
  lua_setfield(L, -2, "C");
  push_matrix(L, m.D);
  lua_setfield(L, -2, "D");
  push_strings(L, m.states);
  lua_setfield(L, -2, "states");
  push_strings(L, m.inputs);
  lua_setfield(L, -2, "inputs");
  push_strings(L, m.outputs);
  lua_setfield(L, -2, "outputs");
  push_vector(L, m.x0);
  lua_setfield(L, -2, "x0");
  push_vector(L, m.u0);
  lua_setfield(L, -2, "u0");
  push_vector(L, m.y0);
  lua_setfield(L, -2, "y0");
  set_number(L, "h", m.h_s);
  set_number(L, "t", m.t_s);
  push_strings(L, m.warnings);
  lua_setfield(L, -2, "warnings");
  push_strings(L, m.held);
  lua_setfield(L, -2, "held");
  lua_createtable(L, static_cast<int>(md.size()), 0);
  for (std::size_t i = 0; i < md.size(); ++i) {
    lua_newtable(L);
    set_number(L, "re", md[i].eigenvalue.real());
    set_number(L, "im", md[i].eigenvalue.imag());
    set_number(L, "s_re", md[i].s.real());
    set_number(L, "s_im", md[i].s.imag());
    set_number(L, "wn", md[i].wn_rad_s);
    set_number(L, "zeta", md[i].zeta);
    lua_pushboolean(L, md[i].deadbeat);
    lua_setfield(L, -2, "deadbeat");
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  lua_setfield(L, -2, "modes");
  return 1;
}

// run:report{margins = {breaks = {...}, from, to, every, min_qbar, hold, stop,
// sample_steps, qbar_signal, mach_signal}}: the loops' margins along the run's trajectory (a
// run of the same model with the run's parameters), written to the run folder as
// margins.csv, margins.json and margins.svg, which the run report shows.
void lua_run_margins(lua_State* L, int t, const std::shared_ptr<const Diagram>& d,
                     const std::vector<std::pair<std::string, double>>& params, const std::filesystem::path& dir,
                     bool check_only) {
  const std::string what = "run:report{margins}";
  check_keys(L, t, what,
             {"breaks", "from", "to", "every", "min_qbar", "hold", "stop", "sample_steps", "qbar_signal", "mach_signal", "bode_at"});
  const auto breaks = strings(L, t, "breaks", what);
  if (breaks.empty()) fail(what, "give breaks = {SIGNAL, ...}");
  auto num = [&](const char* k, double dflt, bool required) {
    lua_getfield(L, t, k);
    if (lua_isnil(L, -1)) {
      lua_pop(L, 1);
      if (required) fail(what, std::string("give ") + k);
      return dflt;
    }
    const double v = number_at(L, -1, what, k);
    lua_pop(L, 1);
    return v;
  };
  auto str = [&](const char* k, const char* dflt) {
    lua_getfield(L, t, k);
    const std::string v = lua_isnil(L, -1) ? dflt : string_at(L, -1, what, k);
    lua_pop(L, 1);
    return v;
  };
  const double from = num("from", 0, true), to = num("to", 0, true), every = num("every", 0, true);
  const double min_qbar = num("min_qbar", -1e300, false);
  LinearizeOptions lo;
  const double k = num("sample_steps", 1, false);
  if (!(k >= 1 && k <= 100000) || k != static_cast<double>(static_cast<int>(k))) fail(what, "sample_steps must be a whole number 1 .. 100000");
  lo.steps_per_sample = static_cast<int>(k);
  std::vector<double> times;
  try {
    times = sweep_times(from, to, every, kMaxSweepPoints);
  } catch (const LinearError& e) {
    fail(what, e.what());
  }
  const std::string qsig = str("qbar_signal", "qbar_psf"), msig = str("mach_signal", "mach");
  OperatingPointSpec spec;
  spec.params = params;
  spec.stop = strings(L, t, "stop", what);
  spec.hold = strings(L, t, "hold", what);
  spec.at_s = from;
  // bode_at = {T, ...}: Bode and Nichols charts at the sweep points at those times.
  std::vector<double> bode_at;
  lua_getfield(L, t, "bode_at");
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1)) fail(what, "bode_at must be a list of times, s");
    for (lua_Integer i = 1; i <= static_cast<lua_Integer>(lua_rawlen(L, -1)); ++i) {
      lua_rawgeti(L, -1, i);
      bode_at.push_back(number_at(L, -1, what, "bode_at[" + std::to_string(i) + "]"));
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  if (check_only) return;
  std::vector<MarginRow> rows;
  try {
    for (const auto& b : breaks)
      if (d->signals()[real_signal(*d, b, "break")].producer < 0)
        throw LinearError("break signal '" + b + "' is a free input: no block computes it, so there is no loop to break there");
    const auto qid = real_signal(*d, qsig, "q-bar");
    const auto mid = real_signal(*d, msig, "Mach");
    std::filesystem::create_directories(dir);
    OperatingPoint op(d, spec);
    for (std::size_t i = 0; i < times.size(); ++i) {
      if (i) {
        try {
          op.advance_to(times[i]);
        } catch (const LinearError&) {
          break;  // the trajectory ended (or failed): the points before it are kept
        }
      }
      const double qbar = op.sim().signal(qid);
      if (qbar < min_qbar) continue;
      for (const auto& b : breaks) {
        LinearModel m;
        MarginRow r = margin_row(op, b, lo, qbar, mid, &m);
        for (double tb : bode_at)
          if (std::fabs(tb - r.t_s) <= 0.5 * every) {
            write_bode_files(dir, m, b, r.t_s);
            break;
          }
        rows.push_back(std::move(r));
      }
    }
    write_file_atomic(dir / "margins.csv", margins_csv(rows));
    write_file_atomic(dir / "margins.json", margins_json(rows));
    write_file_atomic(dir / "margins.svg", margins_svg(rows, d->name() + ": loop margins along the trajectory"));
  } catch (const LinearError& e) {
    fail(what, e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    fail(what, e.what());
  }
}

const struct Registrar {
  Registrar() {
    set_lua_model_method("trim", &lua_trim);
    set_lua_model_method("linearize", &lua_linearize);
    set_lua_run_margins(&lua_run_margins);
  }
} registrar;

}  // namespace

}  // namespace arfds::linear
