#include "engine/host/montecarlo/study.hpp"

#include <lua.hpp>

#include <algorithm>

#include "engine/kernel/error.hpp"
#include "engine/host/recorder.hpp"

namespace arfds::mc {

namespace {

double num_field(lua_State* L, int t, const char* key, const std::string& what, bool required = true,
                 double dflt = 0.0) {
  lua_getfield(L, t, key);
  if (lua_isnil(L, -1) && !required) {
    lua_pop(L, 1);
    return dflt;
  }
  if (lua_type(L, -1) != LUA_TNUMBER) {
    lua_pop(L, 1);
    throw RunError(what + ": '" + key + "' must be a number");
  }
  const double v = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return v;
}

std::vector<double> num_list(lua_State* L, int t, const std::string& what) {
  std::vector<double> v;
  if (!lua_istable(L, t)) throw RunError(what + " must be a list of numbers");
  const auto n = static_cast<lua_Integer>(lua_rawlen(L, t));
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_rawgeti(L, t, i);
    if (lua_type(L, -1) != LUA_TNUMBER) {
      lua_pop(L, 1);
      throw RunError(what + "[" + std::to_string(i) + "] must be a number");
    }
    v.push_back(lua_tonumber(L, -1));
    lua_pop(L, 1);
  }
  return v;
}

std::vector<std::string> str_list(lua_State* L, int t, const char* key, const std::string& what) {
  std::vector<std::string> v;
  lua_getfield(L, t, key);
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    return v;
  }
  if (!lua_istable(L, -1)) {
    lua_pop(L, 1);
    throw RunError(what + "." + key + " must be a list of names");
  }
  const auto n = static_cast<lua_Integer>(lua_rawlen(L, -1));
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_rawgeti(L, -1, i);
    if (lua_type(L, -1) != LUA_TSTRING) {
      lua_pop(L, 2);
      throw RunError(what + "." + key + "[" + std::to_string(i) + "] must be a name");
    }
    v.emplace_back(lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  return v;
}

// A distribution table: {dist = "normal", mean =, sd =} | {dist = "uniform", lo =, hi =} |
// {dist = "truncated_normal", mean =, sd =, lo =, hi =} | {dist = "choice", values = {...},
// weights = {...}} | {dist = "constant", value =} -- or a bare number (constant).
Distribution read_dist(lua_State* L, int t, const std::string& what) {
  Distribution d;
  if (lua_type(L, t) == LUA_TNUMBER) {
    d.kind = Distribution::Kind::Constant;
    d.mean = lua_tonumber(L, t);
    return d;
  }
  if (!lua_istable(L, t)) throw RunError(what + " must be a distribution table (montecarlo.normal(...), ...)");
  lua_getfield(L, t, "dist");
  const std::string kind = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
  lua_pop(L, 1);
  static const std::vector<std::pair<std::string, std::vector<std::string>>> fields = {
      {"normal", {"dist", "mean", "sd"}},
      {"uniform", {"dist", "lo", "hi"}},
      {"truncated_normal", {"dist", "mean", "sd", "lo", "hi"}},
      {"choice", {"dist", "values", "weights"}},
      {"constant", {"dist", "value"}}};
  auto it = std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return f.first == kind; });
  if (it == fields.end())
    throw RunError(what + ": dist must be \"normal\", \"uniform\", \"truncated_normal\", \"choice\" or \"constant\"");
  lua_pushnil(L);
  while (lua_next(L, t)) {
    const std::string key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
    lua_pop(L, 1);
    if (std::find(it->second.begin(), it->second.end(), key) == it->second.end()) {
      lua_pop(L, 1);
      throw RunError(what + ": unknown field '" + key + "' for a " + kind + " distribution");
    }
  }
  if (kind == "normal") {
    d.kind = Distribution::Kind::Normal;
    d.mean = num_field(L, t, "mean", what);
    d.sd = num_field(L, t, "sd", what);
  } else if (kind == "uniform") {
    d.kind = Distribution::Kind::Uniform;
    d.lo = num_field(L, t, "lo", what);
    d.hi = num_field(L, t, "hi", what);
  } else if (kind == "truncated_normal") {
    d.kind = Distribution::Kind::TruncatedNormal;
    d.mean = num_field(L, t, "mean", what);
    d.sd = num_field(L, t, "sd", what);
    d.lo = num_field(L, t, "lo", what);
    d.hi = num_field(L, t, "hi", what);
  } else if (kind == "choice") {
    d.kind = Distribution::Kind::Choice;
    lua_getfield(L, t, "values");
    try {
      d.values = num_list(L, lua_gettop(L), what + ".values");
    } catch (...) {
      lua_pop(L, 1);
      throw;
    }
    lua_pop(L, 1);
    lua_getfield(L, t, "weights");
    if (!lua_isnil(L, -1)) {
      try {
        d.weights = num_list(L, lua_gettop(L), what + ".weights");
      } catch (...) {
        lua_pop(L, 1);
        throw;
      }
    }
    lua_pop(L, 1);
  } else {
    d.kind = Distribution::Kind::Constant;
    d.mean = num_field(L, t, "value", what);
  }
  try {
    d.validate();
  } catch (const RunError& e) {
    throw RunError(what + ": " + e.what());
  }
  return d;
}

// ---- the montecarlo.* constructors ------------------------------------------------

void push_dist(lua_State* L, const char* kind) {
  lua_newtable(L);
  lua_pushstring(L, kind);
  lua_setfield(L, -2, "dist");
}
int l_normal(lua_State* L) {
  const double m = luaL_checknumber(L, 1), s = luaL_checknumber(L, 2);
  push_dist(L, "normal");
  lua_pushnumber(L, m);
  lua_setfield(L, -2, "mean");
  lua_pushnumber(L, s);
  lua_setfield(L, -2, "sd");
  return 1;
}
int l_uniform(lua_State* L) {
  const double a = luaL_checknumber(L, 1), b = luaL_checknumber(L, 2);
  push_dist(L, "uniform");
  lua_pushnumber(L, a);
  lua_setfield(L, -2, "lo");
  lua_pushnumber(L, b);
  lua_setfield(L, -2, "hi");
  return 1;
}
int l_truncated_normal(lua_State* L) {
  const double m = luaL_checknumber(L, 1), s = luaL_checknumber(L, 2);
  const double a = luaL_checknumber(L, 3), b = luaL_checknumber(L, 4);
  push_dist(L, "truncated_normal");
  lua_pushnumber(L, m);
  lua_setfield(L, -2, "mean");
  lua_pushnumber(L, s);
  lua_setfield(L, -2, "sd");
  lua_pushnumber(L, a);
  lua_setfield(L, -2, "lo");
  lua_pushnumber(L, b);
  lua_setfield(L, -2, "hi");
  return 1;
}
int l_choice(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  if (!lua_isnoneornil(L, 2)) luaL_checktype(L, 2, LUA_TTABLE);
  push_dist(L, "choice");
  lua_pushvalue(L, 1);
  lua_setfield(L, -2, "values");
  if (!lua_isnoneornil(L, 2)) {
    lua_pushvalue(L, 2);
    lua_setfield(L, -2, "weights");
  }
  return 1;
}
int l_constant(lua_State* L) {
  const double v = luaL_checknumber(L, 1);
  push_dist(L, "constant");
  lua_pushnumber(L, v);
  lua_setfield(L, -2, "value");
  return 1;
}

}  // namespace

std::vector<std::string> StudySpec::input_columns() const {
  std::vector<std::string> v;
  for (const auto& d : dispersions) v.push_back(d.name);
  return v;
}

std::vector<std::string> StudySpec::metric_columns() const {
  std::vector<std::string> v = {"t_s", "steps"};
  for (const auto& s : final_signals) v.push_back(s);
  for (const auto& s : peak) v.push_back("peak:" + s);
  for (const auto& s : peak_abs) v.push_back("peak_abs:" + s);
  for (const auto& o : outside) v.push_back("time_outside:" + o.label + "_s");
  return v;
}

std::string StudySpec::to_json() const {
  std::string s = "{\"dispersions\": {";
  for (std::size_t i = 0; i < dispersions.size(); ++i)
    s += (i ? ", " : "") + json::quote(dispersions[i].name) + ": " + json::quote(dispersions[i].dist.describe());
  auto list = [](const std::vector<std::string>& v) {
    std::string r = "[";
    for (std::size_t i = 0; i < v.size(); ++i) r += (i ? ", " : "") + json::quote(v[i]);
    return r + "]";
  };
  s += "}, \"final\": " + list(final_signals) + ", \"peak\": " + list(peak) + ", \"peak_abs\": " + list(peak_abs);
  s += ", \"time_outside\": {";
  for (std::size_t i = 0; i < outside.size(); ++i)
    s += (i ? ", " : "") + json::quote(outside[i].label) + ": {\"signal\": " + json::quote(outside[i].signal) +
         ", \"min\": " + json::number(outside[i].min) + ", \"max\": " + json::number(outside[i].max) + "}";
  s += "}, \"success\": " + list(success);
  if (!limits.empty()) {
    s += ", \"limits\": {";
    for (std::size_t i = 0; i < limits.size(); ++i)
      s += (i ? ", " : "") + json::quote(limits[i].metric) + ": {\"min\": " + json::number(limits[i].min) +
           ", \"max\": " + json::number(limits[i].max) + "}";
    s += "}";
  }
  return s + "}";
}

StudySpec read_study(lua_State* L, int idx) {
  idx = lua_absindex(L, idx);
  const int top = lua_gettop(L);
  struct Restore {
    lua_State* L;
    int top;
    ~Restore() { lua_settop(L, top); }
  } restore{L, top};
  if (!lua_istable(L, idx))
    throw RunError("a Monte Carlo scenario returns its study table {dispersions = ..., case = function(c) ... end}");
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    const std::string key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
    lua_pop(L, 1);
    if (key != "dispersions" && key != "metrics" && key != "success" && key != "case")
      throw RunError("study: unknown field '" + key + "' (known: dispersions, metrics, success, case)");
  }
  StudySpec s;
  lua_getfield(L, idx, "case");
  if (!lua_isfunction(L, -1)) throw RunError("study.case must be a function(c) that runs one case");
  lua_pop(L, 1);
  lua_getfield(L, idx, "dispersions");
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1)) throw RunError("study.dispersions must be a table {NAME = distribution}");
    const int t = lua_gettop(L);
    lua_pushnil(L);
    while (lua_next(L, t)) {
      if (lua_type(L, -2) != LUA_TSTRING) throw RunError("study.dispersions keys must be parameter names");
      const std::string name = lua_tostring(L, -2);
      s.dispersions.push_back({name, read_dist(L, lua_gettop(L), "dispersion '" + name + "'")});
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  std::sort(s.dispersions.begin(), s.dispersions.end(),
            [](const Dispersion& a, const Dispersion& b) { return a.name < b.name; });

  lua_getfield(L, idx, "metrics");
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1)) throw RunError("study.metrics must be a table");
    const int m = lua_gettop(L);
    lua_pushnil(L);
    while (lua_next(L, m)) {
      const std::string key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
      lua_pop(L, 1);
      if (key != "final" && key != "peak" && key != "peak_abs" && key != "time_outside")
        throw RunError("study.metrics: unknown field '" + key + "' (known: final, peak, peak_abs, time_outside)");
    }
    s.final_signals = str_list(L, m, "final", "study.metrics");
    s.peak = str_list(L, m, "peak", "study.metrics");
    s.peak_abs = str_list(L, m, "peak_abs", "study.metrics");
    for (const auto* list : {&s.final_signals, &s.peak, &s.peak_abs})  // each a column once
      for (std::size_t i = 0; i < list->size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          if ((*list)[i] == (*list)[j])
            throw RunError("study.metrics: '" + (*list)[i] + "' is listed twice in " +
                           (list == &s.final_signals ? "final" : list == &s.peak ? "peak" : "peak_abs"));
    lua_getfield(L, m, "time_outside");
    if (!lua_isnil(L, -1)) {
      if (!lua_istable(L, -1)) throw RunError("study.metrics.time_outside must be {label = {signal =, min =, max =}}");
      const int t = lua_gettop(L);
      lua_pushnil(L);
      while (lua_next(L, t)) {
        if (lua_type(L, -2) != LUA_TSTRING || !lua_istable(L, -1))
          throw RunError("study.metrics.time_outside must be {label = {signal =, min =, max =}}");
        OutsideMetric o;
        o.label = lua_tostring(L, -2);
        const std::string what = "study.metrics.time_outside." + o.label;
        // The label names a column of study.columns (tab-separated lines) and the CSVs: a tab
        // or newline in it broke the folder, and merge then dropped every row.
        if (o.label.empty() || o.label.find_first_of("\t\r\n,\"") != std::string::npos)
          throw RunError("study.metrics.time_outside: the label '" + o.label +
                         "' must be non-empty, without tabs, line breaks, commas or quotes");
        const int e = lua_gettop(L);
        lua_getfield(L, e, "signal");
        if (lua_type(L, -1) != LUA_TSTRING) throw RunError(what + ".signal must be a signal name");
        o.signal = lua_tostring(L, -1);
        lua_pop(L, 1);
        o.min = num_field(L, e, "min", what, false, -HUGE_VAL);
        o.max = num_field(L, e, "max", what, false, HUGE_VAL);
        if (!(o.min < o.max)) throw RunError(what + ": min < max required");
        s.outside.push_back(o);
        lua_pop(L, 1);
      }
      std::sort(s.outside.begin(), s.outside.end(),
                [](const OutsideMetric& a, const OutsideMetric& b) { return a.label < b.label; });
    }
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  lua_getfield(L, idx, "success");
  const int sc = lua_gettop(L);
  bool table_form = false;
  if (lua_istable(L, sc)) {  // (lua_getfield on a number would raise a Lua error)
    lua_getfield(L, sc, "stop");
    table_form = !lua_isnil(L, -1);
    lua_pop(L, 1);
  }
  if (!table_form) {
    lua_pop(L, 1);
    s.success = str_list(L, idx, "success", "study");
  } else {
    // success = {stop = {...}, limits = {metric = {min =, max =}}}
    lua_pushnil(L);
    while (lua_next(L, sc)) {
      const std::string key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
      lua_pop(L, 1);
      if (key != "stop" && key != "limits")
        throw RunError("study.success: unknown field '" + key + "' (known: stop, limits)");
    }
    s.success = str_list(L, sc, "stop", "study.success");
    lua_getfield(L, sc, "limits");
    if (!lua_isnil(L, -1)) {
      if (!lua_istable(L, -1)) throw RunError("study.success.limits must be {metric = {min =, max =}}");
      const int t = lua_gettop(L);
      const auto columns = s.metric_columns();
      lua_pushnil(L);
      while (lua_next(L, t)) {
        if (lua_type(L, -2) != LUA_TSTRING || !lua_istable(L, -1))
          throw RunError("study.success.limits must be {metric = {min =, max =}}");
        MetricLimit m;
        m.metric = lua_tostring(L, -2);
        const std::string what = "study.success.limits." + m.metric;
        if (std::find(columns.begin(), columns.end(), m.metric) == columns.end()) {
          std::string known;
          for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c;
          throw RunError(what + ": not a metric of the study (metrics: " + known + ")");
        }
        const int e = lua_gettop(L);
        lua_pushnil(L);
        while (lua_next(L, e)) {
          const std::string key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
          lua_pop(L, 1);
          if (key != "min" && key != "max") throw RunError(what + ": unknown field '" + key + "' (known: min, max)");
        }
        m.min = num_field(L, e, "min", what, false, -HUGE_VAL);
        m.max = num_field(L, e, "max", what, false, HUGE_VAL);
        if (!(m.min <= m.max)) throw RunError(what + ": min <= max required");
        s.limits.push_back(m);
        lua_pop(L, 1);
      }
      std::sort(s.limits.begin(), s.limits.end(),
                [](const MetricLimit& a, const MetricLimit& b) { return a.metric < b.metric; });
    }
    lua_pop(L, 2);
  }
  if (s.success.empty()) throw RunError("study.success must list the stop reasons that count as success, e.g. {\"interface\"}");
  return s;
}

void open_montecarlo_api(lua_State* L) {
  static const luaL_Reg fns[] = {{"normal", l_normal},   {"uniform", l_uniform},
                                 {"truncated_normal", l_truncated_normal},
                                 {"choice", l_choice},   {"constant", l_constant},
                                 {nullptr, nullptr}};
  luaL_newlib(L, fns);
  lua_setglobal(L, "montecarlo");
}

}  // namespace arfds::mc
