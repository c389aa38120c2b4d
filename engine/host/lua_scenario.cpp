#include "engine/host/lua_scenario.hpp"
#include "engine/kernel/load_warnings.hpp"

#include <lua.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

namespace arfds {

namespace fs = std::filesystem;

namespace {

constexpr const char* kModelMeta = "arfds.Model";
constexpr const char* kRunMeta = "arfds.Run";
constexpr const char* kHostKey = "arfds.host";

LuaHost* host_of(lua_State* L) {
  lua_getfield(L, LUA_REGISTRYINDEX, kHostKey);
  auto* h = static_cast<LuaHost*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return h;
}

struct ModelUd {
  std::shared_ptr<const Diagram> diagram;
};

// A run as the script holds it: the C++ run plus the registry references of
// the script functions it will call.
struct LuaRun {
  std::unique_ptr<ScenarioRun> run;
  std::vector<int> refs;
  lua_State* active = nullptr;  // the thread running go(); the run is its argument 1
  fs::path final_dir;
  // r:get(name) resolved once per name: a stop condition calls it every step, and two
  // hash lookups of a std::string made from the Lua string cost more than the step's
  // guidance. A short list searched by length and bytes (scripts read a few names).
  struct NameRef {
    std::string name;
    bool is_param;
    std::uint32_t id;
  };
  std::vector<NameRef> names;
  static constexpr std::size_t kMaxNames = 32;
};
struct RunUd {
  LuaRun* r;
  std::size_t engine_bytes;  // charged to the sandbox's memory cap until __gc
};

// What a run holds on the C++ side, roughly (its simulation's per-signal, per-block
// and state arrays), for the memory cap and the collector's pace.
std::size_t run_engine_bytes(const Diagram& d) {
  return 16384 + 64 * d.signals().size() + 512 * d.blocks().size() + 96 * d.n_cstate() + 2 * d.work_bytes();
}

// Run f (C++ work that must not raise Lua errors); turn exceptions into a Lua
// error at the caller's file:line after every C++ local has been destroyed.
template <class F>
int protect(lua_State* L, F&& f) {
  int n = -1;
  try {
    n = f();
  } catch (const ScriptError& e) {
    lua_pushstring(L, e.what());
  } catch (const LoadError& e) {
    host_of(L)->input_error = true;
    luaL_where(L, 1);
    lua_pushstring(L, e.what());
    lua_concat(L, 2);
  } catch (const std::exception& e) {
    // A call the API refuses outside run:go (a wrong name, value or option) is an input
    // error (exit 3), as `arfds check` reports it; what fails while a run integrates is not.
    LuaHost* h = host_of(L);
    if (h->go_depth == 0 && !h->failed_in_go && dynamic_cast<const RunError*>(&e) &&
        !dynamic_cast<const NumericalFault*>(&e) && !dynamic_cast<const TimeLimitError*>(&e))
      h->input_error = true;
    if (h->go_depth == 0) h->failed_in_go = false;
    luaL_where(L, 1);
    lua_pushstring(L, e.what());
    lua_concat(L, 2);
  }
  if (n >= 0) return n;
  return lua_error(L);
}

// In `arfds check` a wrong name is noted and the script goes on, so one check
// lists every problem; in a run it is an error.
bool soft_fail(lua_State* L, const std::string& msg) {
  LuaHost* h = host_of(L);
  if (!h->check_only) throw RunError(msg);
  luaL_where(L, 1);
  h->problems.push_back(std::string(lua_tostring(L, -1)) + msg);
  lua_pop(L, 1);
  return false;
}

ModelUd* check_model(lua_State* L, int i) { return static_cast<ModelUd*>(luaL_checkudata(L, i, kModelMeta)); }
LuaRun* check_run(lua_State* L, int i) {
  // The run's methods carry its metatable as upvalue 1: comparing with it saves
  // luaL_checkudata's registry lookup by name, a third of a per-step r:get's cost.
  // Anything else (another function, a wrong argument) takes luaL_checkudata and its
  // message.
  RunUd* u = nullptr;
  if (lua_type(L, lua_upvalueindex(1)) == LUA_TTABLE && lua_getmetatable(L, i)) {
    if (lua_rawequal(L, -1, lua_upvalueindex(1))) u = static_cast<RunUd*>(lua_touserdata(L, i));
    lua_pop(L, 1);
  }
  if (!u) u = static_cast<RunUd*>(luaL_checkudata(L, i, kRunMeta));
  LuaRun* r = u->r;
  if (!r) luaL_argerror(L, i, "this run was not created (model:run failed)");
  return r;
}

bool has_signal(lua_State* L, const Diagram& d, const std::string& s) {
  if (d.find_signal(s)) return true;
  return soft_fail(L, "unknown signal '" + s + "' in model '" + d.name() + "'" + name_suggestions(d, s));
}

// ---- script callbacks ---------------------------------------------------------

// Call the registry function `ref` with the run and `nargs` more arguments that
// push_args pushes; leaves `nres` results.
template <class PushArgs>
void call_script_with(LuaRun* lr, int ref, int nres, int nargs, PushArgs&& push_args) {
  lua_State* L = lr->active;
  if (!L) throw RunError("a scenario command ran outside run:go()");
  lua_pushcfunction(L, lua_traceback_handler);
  const int h = lua_gettop(L);
  lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
  lua_pushvalue(L, 1);
  push_args(L);
  if (lua_pcall(L, 1 + nargs, nres, h) != LUA_OK) {
    std::string msg = lua_tostring(L, -1) ? lua_tostring(L, -1) : "error in a scenario command";
    lua_settop(L, h - 1);
    throw ScriptError(msg);
  }
  lua_remove(L, h);
}

void call_script(LuaRun* lr, int ref, int nres) {
  call_script_with(lr, ref, nres, 0, [](lua_State*) {});
}

int ref_function(lua_State* L, LuaRun* lr, int i) {
  luaL_checktype(L, i, LUA_TFUNCTION);
  lua_pushvalue(L, i);
  const int ref = luaL_ref(L, LUA_REGISTRYINDEX);
  lr->refs.push_back(ref);
  return ref;
}

ScenarioRun::Command command(LuaRun* lr, int ref) {
  return [lr, ref] { call_script(lr, ref, 0); };
}

// ---- Lua <-> C++ helpers -------------------------------------------------------

std::vector<std::string> string_list(lua_State* L, int idx, const char* what) {
  std::vector<std::string> v;
  if (lua_isnil(L, idx)) return v;
  if (!lua_istable(L, idx)) throw RunError(std::string(what) + " must be a list of signal names");
  const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, idx));
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_rawgeti(L, idx, i);
    if (lua_type(L, -1) != LUA_TSTRING) {
      lua_pop(L, 1);
      throw RunError(std::string(what) + "[" + std::to_string(i) + "] must be a signal name");
    }
    v.emplace_back(lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  // A key that is not 1..n would be ignored silently: refuse it.
  const int t = lua_absindex(L, idx);
  lua_pushnil(L);
  while (lua_next(L, t) != 0) {
    lua_pop(L, 1);  // value
    if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1 || lua_tointeger(L, -1) > n) {
      const std::string key = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : luaL_typename(L, -1);
      lua_pop(L, 1);
      throw RunError(std::string(what) + " must be a list of signal names, not a table with key '" + key + "'");
    }
  }
  return v;
}

void push_result(lua_State* L, const ScenarioRunSummary& s) {
  const RunResult& r = s.result;
  lua_newtable(L);
  lua_pushstring(L, s.name.c_str());
  lua_setfield(L, -2, "name");
  lua_pushstring(L, r.stop_reason.c_str());
  lua_setfield(L, -2, "stop_reason");
  lua_pushnumber(L, r.t_s);
  lua_setfield(L, -2, "t");
  lua_pushboolean(L, r.interpolated);
  lua_setfield(L, -2, "interpolated");
  lua_pushinteger(L, r.steps);
  lua_setfield(L, -2, "steps");
  lua_pushinteger(L, r.overruns);
  lua_setfield(L, -2, "overruns");
  lua_newtable(L);
  for (const auto& [k, v] : r.values) {
    lua_pushnumber(L, v);
    lua_setfield(L, -2, k.c_str());
  }
  lua_setfield(L, -2, "values");
  // Signals also at top level (result["h_ft"]) unless they collide with a field above.
  for (const auto& [k, v] : r.values) {
    lua_getfield(L, -1, k.c_str());
    const bool taken = !lua_isnil(L, -1);
    lua_pop(L, 1);
    if (taken) continue;
    lua_pushnumber(L, v);
    lua_setfield(L, -2, k.c_str());
  }
}

// ---- arfds.* -------------------------------------------------------------------

int l_load(lua_State* L) {
  const char* rel = luaL_checkstring(L, 1);
  auto* ud = static_cast<ModelUd*>(lua_newuserdatauv(L, sizeof(ModelUd), 0));
  new (ud) ModelUd{};
  luaL_setmetatable(L, kModelMeta);
  return protect(L, [&] {
    LuaHost* h = host_of(L);
    const fs::path p = sandbox_read_path(h->paths, rel);
    std::error_code ec;
    const fs::path key = fs::weakly_canonical(p, ec);
    auto it = h->models.find(key.string());
    if (it == h->models.end()) {
      it = h->models.emplace(key.string(), Diagram::load(p)).first;
      for (const auto& w : load_warnings(it->second)) {  // once per model file and script
        h->warnings.push_back(w);
        if (h->on_warning) h->on_warning(w);
      }
    }
    ud->diagram = it->second;
    return 1;
  });
}

// A list of {name, value, unit, meaning}: the model's defaults or a run's values.
int l_params(lua_State* L) {
  const Diagram* d = nullptr;
  const Simulation* sim = nullptr;
  if (auto* m = static_cast<ModelUd*>(luaL_testudata(L, 1, kModelMeta))) {
    d = m->diagram.get();
  } else {
    LuaRun* r = check_run(L, 1);
    d = &r->run->diagram();
    sim = &r->run->sim();
  }
  const auto& ps = d->params().all();
  lua_createtable(L, static_cast<int>(ps.size()), 0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    lua_createtable(L, 0, 4);
    lua_pushstring(L, ps[i].name.c_str());
    lua_setfield(L, -2, "name");
    lua_pushnumber(L, sim ? sim->param(static_cast<std::uint32_t>(i)) : ps[i].default_value);
    lua_setfield(L, -2, "value");
    lua_pushstring(L, ps[i].unit.c_str());
    lua_setfield(L, -2, "unit");
    lua_pushstring(L, ps[i].meaning.c_str());
    lua_setfield(L, -2, "meaning");
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

int l_signals(lua_State* L) {
  const Diagram& d = *check_model(L, 1)->diagram;
  const auto& ss = d.signals();
  lua_createtable(L, static_cast<int>(ss.size()), 0);
  for (std::size_t i = 0; i < ss.size(); ++i) {
    lua_createtable(L, 0, 4);
    lua_pushstring(L, ss[i].name.c_str());
    lua_setfield(L, -2, "name");
    lua_pushstring(L, ss[i].unit.c_str());
    lua_setfield(L, -2, "unit");
    lua_pushstring(L, std::string(to_string(ss[i].type)).c_str());
    lua_setfield(L, -2, "type");
    lua_pushboolean(L, ss[i].producer < 0);
    lua_setfield(L, -2, "free_input");
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
  return 1;
}

// ---- model:run{...} ------------------------------------------------------------

Scheme scheme_from(lua_State* L, int idx) {
  if (lua_type(L, idx) == LUA_TNUMBER) {
    const lua_Number k = lua_tonumber(L, idx);
    if (k == 1 || k == 2 || k == 3 || k == 4) return static_cast<Scheme>(static_cast<int>(k));
  } else if (lua_type(L, idx) == LUA_TSTRING) {
    const std::string s = lua_tostring(L, idx);
    if (s == "RK2") return Scheme::RK2;
    if (s == "RK4") return Scheme::RK4;
    if (s == "AM2") return Scheme::AM2;
    if (s == "AM4") return Scheme::AM4;
  }
  throw RunError("scheme must be \"RK2\", \"RK4\", \"AM2\" or \"AM4\" (or ISKEM 1-4)");
}

double number_field(lua_State* L, int idx, const std::string& what) {
  if (lua_type(L, idx) != LUA_TNUMBER) throw RunError(what + " must be a number");
  return lua_tonumber(L, idx);
}

bool valid_run_name(const std::string& s) {
  if (s.empty() || s.size() > 100 || s == "." || s == "..") return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

int l_model_run(lua_State* L) {
  ModelUd* m = check_model(L, 1);
  if (!lua_isnoneornil(L, 2)) luaL_checktype(L, 2, LUA_TTABLE);
  lua_settop(L, 2);
  auto* ud = static_cast<RunUd*>(lua_newuserdatauv(L, sizeof(RunUd), 0));
  ud->r = nullptr;
  ud->engine_bytes = 0;
  luaL_setmetatable(L, kRunMeta);
  {
    const std::size_t bytes = run_engine_bytes(*m->diagram);
    sandbox_charge_engine_bytes(L, bytes);  // may raise "not enough memory" (no C++ locals live)
    ud->engine_bytes = bytes;
  }
  const int opts = 2;
  return protect(L, [&] {
    LuaHost* h = host_of(L);
    std::string name;
    if (lua_istable(L, opts)) {
      lua_getfield(L, opts, "name");
      if (!lua_isnil(L, -1)) {
        std::size_t n = 0;
        const char* p = lua_type(L, -1) == LUA_TSTRING ? lua_tolstring(L, -1, &n) : nullptr;
        if (!p || !valid_run_name(std::string(p, n)))  // the whole string: a NUL is not cut off
          throw RunError("run name must be letters, digits, '_', '-' or '.'");
        name.assign(p, n);
      }
      lua_pop(L, 1);
    }
    if (name.empty()) name = "run" + std::to_string(++h->run_counter);
    if (!h->run_names.insert(name).second) throw RunError("two runs are named '" + name + "'");
    auto lr = std::make_unique<LuaRun>();
    lr->run = std::make_unique<ScenarioRun>(m->diagram, name);
    ScenarioRun& run = *lr->run;
    run.set_hooks(&h->hooks);
    run.set_output(h->paths.out_dir / name, h->script.string());
    lr->final_dir = h->final_out / name;
    if (lua_istable(L, opts)) {
      static const std::vector<std::string> known = {"name", "params", "steps_per_second", "scheme",
                                                     "predictor_only", "t0"};
      lua_pushnil(L);
      while (lua_next(L, opts)) {
        const std::string key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
        if (std::find(known.begin(), known.end(), key) == known.end())
          throw RunError("unknown run option '" + key +
                         "' (known: name, params, steps_per_second, scheme, predictor_only, t0)");
        const int v = lua_gettop(L);
        if (key == "steps_per_second") run.set_steps_per_second(number_field(L, v, key));
        if (key == "scheme") run.set_scheme(scheme_from(L, v));
        if (key == "predictor_only") run.set_predictor_only(lua_toboolean(L, v));
        if (key == "t0") run.set_t0(number_field(L, v, key));
        if (key == "params") {
          if (!lua_istable(L, v)) throw RunError("params must be a table {NAME = value}");
          lua_pushnil(L);
          while (lua_next(L, v)) {
            if (lua_type(L, -2) != LUA_TSTRING) throw RunError("params keys must be parameter names");
            const std::string pn = lua_tostring(L, -2);
            const double pv = lua_type(L, -1) == LUA_TBOOLEAN ? (lua_toboolean(L, -1) ? 1.0 : 0.0)
                                                              : number_field(L, -1, "params." + pn);
            if (run.diagram().find_param(pn) || run.diagram().find_signal(pn))
              run.set(pn, pv);
            else
              soft_fail(L, "unknown parameter '" + pn + "' in model '" + run.diagram().name() + "'" +
                           name_suggestions(run.diagram(), pn));
            lua_pop(L, 1);
          }
        }
        lua_pop(L, 1);
      }
    }
    ud->r = lr.release();
    return 1;
  });
}

// ---- run methods -----------------------------------------------------------------

// Signal thresholds at table index `idx`: {signal = NAME, below|above = value
// [, scale = k]}, or {all = {{...}, {...}}} for every one of them. `what` names the
// condition in messages; a key the form does not have is an error, not ignored.
std::vector<ScenarioRun::StopTerm> signal_terms(lua_State* L, int idx, const std::string& what,
                                                bool with_scale) {
  idx = lua_absindex(L, idx);
  const std::string form = with_scale ? "{signal = NAME, below|above = value [, scale = k]}"
                                      : "{signal = NAME, below|above = value}";
  auto check_keys = [&](int at, const std::string& where, std::initializer_list<const char*> keys) {
    lua_pushnil(L);
    while (lua_next(L, at) != 0) {
      lua_pop(L, 1);  // value
      bool ok = lua_type(L, -1) == LUA_TSTRING;
      // lua_tostring only on a string key: converting a number in place would break lua_next.
      const std::string key = ok                    ? lua_tostring(L, -1)
                              : lua_isinteger(L, -1) ? "[" + std::to_string(lua_tointeger(L, -1)) + "]"
                                                     : luaL_typename(L, -1);
      if (ok) {
        ok = false;
        for (const char* k : keys) ok = ok || key == k;
      }
      if (!ok) {
        lua_pop(L, 1);
        throw RunError(what + where + ": unknown key '" + key + "' (" + form + " or {all = {...}})");
      }
    }
  };
  // One threshold at the table's index `at` (absolute).
  auto term = [&](int at, const std::string& where) {
    if (with_scale)
      check_keys(at, where, {"signal", "below", "above", "scale"});
    else
      check_keys(at, where, {"signal", "below", "above"});
    lua_getfield(L, at, "signal");
    lua_getfield(L, at, "below");
    lua_getfield(L, at, "above");
    lua_getfield(L, at, "scale");
    if (lua_type(L, -4) != LUA_TSTRING) throw RunError(what + where + ": " + form);
    ScenarioRun::StopTerm t;
    t.signal = lua_tostring(L, -4);
    const bool below = !lua_isnil(L, -3), above = !lua_isnil(L, -2);
    if (below == above) throw RunError(what + where + ": give exactly one of below, above");
    t.dir = below ? ScenarioRun::Crossing::Below : ScenarioRun::Crossing::Above;
    t.threshold = number_field(L, below ? -3 : -2, what + where + " threshold");
    if (!lua_isnil(L, -1)) t.scale = number_field(L, -1, what + where + " scale");
    lua_pop(L, 4);
    return t;
  };
  std::vector<ScenarioRun::StopTerm> terms;
  lua_getfield(L, idx, "all");
  if (lua_isnil(L, -1)) {
    lua_pop(L, 1);
    terms.push_back(term(idx, ""));
    return terms;
  }
  check_keys(idx, "", {"all"});
  if (!lua_istable(L, -1)) throw RunError(what + ": all = {" + form + ", ...}");
  const int list = lua_gettop(L);
  const auto n = static_cast<int>(lua_rawlen(L, list));
  if (n == 0) throw RunError(what + ": all = {} has no thresholds");
  for (int i = 1; i <= n; ++i) {
    lua_rawgeti(L, list, i);
    if (!lua_istable(L, -1)) throw RunError(what + ": all[" + std::to_string(i) + "] must be a table");
    terms.push_back(term(lua_gettop(L), " all[" + std::to_string(i) + "]"));
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  return terms;
}

int l_run_set(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const char* n = luaL_checkstring(L, 2);
  const double v = lua_isboolean(L, 3) ? (lua_toboolean(L, 3) ? 1.0 : 0.0) : luaL_checknumber(L, 3);
  return protect(L, [&] {
    const Diagram& d = r->run->diagram();
    if (d.find_param(n) || d.find_signal(n))
      r->run->set(n, v);
    else
      soft_fail(L, std::string("unknown parameter or input '") + n + "' in model '" + d.name() + "'");
    return 0;
  });
}

int l_run_get(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  std::size_t len = 0;
  const char* n = luaL_checklstring(L, 2, &len);
  for (const auto& ref : r->names)
    if (ref.name.size() == len && std::memcmp(ref.name.data(), n, len) == 0) {
      const Simulation& sim = r->run->sim();
      lua_pushnumber(L, ref.is_param ? sim.param(ref.id) : sim.signal(ref.id));
      return 1;
    }
  return protect(L, [&] {
    const Diagram& d = r->run->diagram();
    if (d.find_signal(n) || d.find_param(n)) {
      if (r->names.size() < LuaRun::kMaxNames) {
        const auto sig = d.find_signal(n);
        r->names.push_back({std::string(n, len), !sig, sig ? *sig : *d.find_param(n)});
      }
      lua_pushnumber(L, r->run->get(n));
    } else {
      soft_fail(L, std::string("unknown signal or parameter '") + n + "' in model '" + d.name() + "'" +
                       name_suggestions(d, n));
      lua_pushnumber(L, 0.0);
    }
    return 1;
  });
}

int l_run_at(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const double t = luaL_checknumber(L, 2);
  const int ref = ref_function(L, r, 3);
  return protect(L, [&] {
    r->run->at(t, command(r, ref));
    return 0;
  });
}

int l_run_every(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const double dt = luaL_checknumber(L, 2);
  const int ref = ref_function(L, r, 3);
  return protect(L, [&] {
    r->run->every(dt, command(r, ref));
    return 0;
  });
}

// when(cond, fn): cond(run) -> boolean, or signal thresholds as stop_when takes
// them (without scale), evaluated natively.
int l_run_when(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  if (lua_istable(L, 2)) {
    const int ref = ref_function(L, r, 3);
    return protect(L, [&] {
      const auto terms = signal_terms(L, 2, "when", false);
      bool known = true;
      for (const auto& t : terms) known = has_signal(L, r->run->diagram(), t.signal) && known;
      if (known) r->run->when_signals(terms, command(r, ref));
      return 0;
    });
  }
  const int cref = ref_function(L, r, 2);
  const int ref = ref_function(L, r, 3);
  return protect(L, [&] {
    r->run->when(
        [r, cref] {
          call_script(r, cref, 1);
          const bool v = lua_toboolean(r->active, -1);
          lua_pop(r->active, 1);
          return v;
        },
        command(r, ref));
    return 0;
  });
}

// on_change(signal, fn): fn(run, new, old) at each check where the signal changed
// (old = nil at the first check), compared natively.
int l_run_on_change(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const char* n = luaL_checkstring(L, 2);
  const int ref = ref_function(L, r, 3);
  return protect(L, [&] {
    if (has_signal(L, r->run->diagram(), n))
      r->run->on_change(n, [r, ref](double now, std::optional<double> old) {
        call_script_with(r, ref, 0, 2, [&](lua_State* A) {
          lua_pushnumber(A, now);
          if (old)
            lua_pushnumber(A, *old);
          else
            lua_pushnil(A);
        });
      });
    return 0;
  });
}

int l_run_override(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const char* n = luaL_checkstring(L, 2);
  const double v = luaL_checknumber(L, 3);
  return protect(L, [&] {
    if (has_signal(L, r->run->diagram(), n)) r->run->override_signal(n, v);
    return 0;
  });
}

int l_run_release(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const char* n = luaL_checkstring(L, 2);
  return protect(L, [&] {
    if (has_signal(L, r->run->diagram(), n)) r->run->release_signal(n);
    return 0;
  });
}

// stop_when(name, fn): fn(run) returns true to stop, or a number whose
// crossing to <= 0 is located by interpolation. stop_when(name, {signal =
// "h_ft", below = 70000}) / {signal = ..., above = ...}: a signal threshold;
// {all = {{...}, {..., scale = 47}}}: every threshold crossed (distance = the
// largest scaled term), evaluated without calling the script.
int l_run_stop_when(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const char* name = luaL_checkstring(L, 2);
  if (lua_isfunction(L, 3)) {
    const int ref = ref_function(L, r, 3);
    return protect(L, [&] {
      const std::string nm = name;
      r->run->stop_when(nm, [r, ref, nm] {
        call_script(r, ref, 1);
        lua_State* A = r->active;
        double g;
        if (lua_isboolean(A, -1)) {
          g = lua_toboolean(A, -1) ? 0.0 : 1.0;
        } else if (lua_type(A, -1) == LUA_TNUMBER) {
          g = lua_tonumber(A, -1);
        } else {
          lua_pop(A, 1);
          throw RunError("stop condition '" + nm + "' must return a boolean or a number");
        }
        lua_pop(A, 1);
        return g;
      });
      return 0;
    });
  }
  luaL_checktype(L, 3, LUA_TTABLE);
  return protect(L, [&] {
    const std::string nm = name;
    const auto terms = signal_terms(L, 3, "stop_when '" + nm + "'", true);
    bool known = true;
    for (const auto& t : terms) known = has_signal(L, r->run->diagram(), t.signal) && known;
    if (known) r->run->stop_when_all(nm, terms);
    return 0;
  });
}

int l_run_stop(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const char* why = luaL_optstring(L, 2, "stop");
  return protect(L, [&] {
    r->run->stop(why);
    return 0;
  });
}

// run:record_after(t): rows, step rows and events only after t (a recording begun mid-run).
int l_run_record_after(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const double t = luaL_checknumber(L, 2);
  return protect(L, [&] {
    if (std::isnan(t)) throw RunError("record_after(t): t must be a number");
    r->run->record_after(t);
    return 0;
  });
}

int l_run_record(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_settop(L, 2);
  lua_getfield(L, 2, "signals");      // 3
  lua_getfield(L, 2, "every");        // 4
  lua_getfield(L, 2, "columns");      // 5
  lua_getfield(L, 2, "time_column");  // 6
  return protect(L, [&] {
    lua_pushnil(L);
    while (lua_next(L, 2)) {
      const std::string key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
      lua_pop(L, 1);
      if (key != "signals" && key != "every" && key != "columns" && key != "time_column")
        throw RunError("unknown record option '" + key + "' (known: signals, every, columns, time_column)");
    }
    const std::vector<std::string> listed = string_list(L, 3, "record signals");
    std::optional<double> every;
    if (!lua_isnil(L, 4)) every = number_field(L, 4, "record every");
    // columns = {...}: CSV header per signal (aliases); time_column = "...": the time header.
    const std::vector<std::string> names = string_list(L, 5, "record columns");
    if (!lua_isnil(L, 5) && names.size() != listed.size())
      throw RunError("record columns: " + std::to_string(names.size()) + " names for " +
                     std::to_string(listed.size()) + " signals (one per signal)");
    std::string time_column;
    if (!lua_isnil(L, 6)) {
      if (lua_type(L, 6) != LUA_TSTRING) throw RunError("record time_column must be a string");
      time_column = lua_tostring(L, 6);
    }
    std::vector<std::string> sigs, columns;
    for (std::size_t i = 0; i < listed.size(); ++i)
      if (has_signal(L, r->run->diagram(), listed[i])) {  // check mode: unknown ones are listed, skipped
        sigs.push_back(listed[i]);
        if (!names.empty()) columns.push_back(names[i]);
      }
    r->run->record(sigs, every, columns, time_column);
    return 0;
  });
}

// A string field of the table at idx ("" when absent).
std::string opt_string(lua_State* L, int idx, const char* key, const std::string& what) {
  lua_getfield(L, idx, key);
  std::string v;
  if (!lua_isnil(L, -1)) {
    if (lua_type(L, -1) != LUA_TSTRING) {
      lua_pop(L, 1);
      throw RunError(what + " " + key + " must be a string");
    }
    v = lua_tostring(L, -1);
  }
  lua_pop(L, 1);
  return v;
}

// run:report{strip = {...}, xy = {...}, every_step = {...}}: the run report's channels
// (docs/report.md). strip: signal names or {signal, label}; xy: {x, y1, y2, ...,
// title = "...", id = "...", point = {x, y, "label"}} with x = "t" for time.
void report_layout(lua_State* L, LuaRun* r) {
  lua_pushnil(L);
  while (lua_next(L, 2)) {
    const std::string key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
    lua_pop(L, 1);
    if (key != "strip" && key != "xy" && key != "every_step") {
      lua_pop(L, 1);
      throw RunError("unknown report option '" + key + "' (known: strip, xy, every_step)");
    }
  }
  const Diagram& d = r->run->diagram();
  bool known = true;
  auto check = [&](const std::string& s) { known = (s == "t" || has_signal(L, d, s)) && known; };
  ScenarioRun::ReportLayout layout;
  lua_getfield(L, 2, "strip");
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1)) throw RunError("report strip must be a list of signal names or {signal, label}");
    const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, -1));
    for (lua_Integer i = 1; i <= n; ++i) {
      lua_rawgeti(L, -1, i);
      ScenarioRun::ReportLayout::Strip c;
      if (lua_type(L, -1) == LUA_TSTRING) {
        c.signal = lua_tostring(L, -1);
      } else if (lua_istable(L, -1)) {
        lua_rawgeti(L, -1, 1);
        lua_rawgeti(L, -2, 2);
        if (lua_type(L, -2) != LUA_TSTRING || !(lua_isnil(L, -1) || lua_type(L, -1) == LUA_TSTRING))
          throw RunError("report strip[" + std::to_string(i) + "] must be a signal name or {signal, label}");
        c.signal = lua_tostring(L, -2);
        if (!lua_isnil(L, -1)) c.label = lua_tostring(L, -1);
        lua_pop(L, 2);
      } else {
        throw RunError("report strip[" + std::to_string(i) + "] must be a signal name or {signal, label}");
      }
      lua_pop(L, 1);
      if (c.label.empty()) c.label = c.signal;
      check(c.signal);
      layout.strip.push_back(c);
    }
  }
  lua_pop(L, 1);
  lua_getfield(L, 2, "xy");
  if (!lua_isnil(L, -1)) {
    if (!lua_istable(L, -1)) throw RunError("report xy must be a list of {x, y, ...}");
    const int xy = lua_gettop(L);
    const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, xy));
    for (lua_Integer i = 1; i <= n; ++i) {
      const std::string what = "report xy[" + std::to_string(i) + "]";
      lua_rawgeti(L, xy, i);
      const int p = lua_gettop(L);
      if (!lua_istable(L, p)) throw RunError(what + " must be {x, y, ...}");
      ScenarioRun::ReportLayout::XY panel;
      const std::vector<std::string> names = [&] {
        std::vector<std::string> v;
        const lua_Integer m = static_cast<lua_Integer>(lua_rawlen(L, p));
        for (lua_Integer k = 1; k <= m; ++k) {
          lua_rawgeti(L, p, k);
          if (lua_type(L, -1) != LUA_TSTRING) throw RunError(what + "[" + std::to_string(k) + "] must be a signal name");
          v.emplace_back(lua_tostring(L, -1));
          lua_pop(L, 1);
        }
        return v;
      }();
      if (names.size() < 2) throw RunError(what + " must name x and at least one y: {x, y, ...}");
      panel.x = names[0];
      panel.ys.assign(names.begin() + 1, names.end());
      for (const auto& nm : names) check(nm);
      panel.title = opt_string(L, p, "title", what);
      panel.id = opt_string(L, p, "id", what);
      if (panel.id.empty()) panel.id = "xy" + std::to_string(i);
      if (panel.title.empty()) panel.title = panel.ys[0] + " against " + (panel.x == "t" ? "time" : panel.x);
      lua_getfield(L, p, "point");
      if (!lua_isnil(L, -1)) {
        if (!lua_istable(L, -1)) throw RunError(what + " point must be {x, y, \"label\"}");
        lua_rawgeti(L, -1, 1);
        lua_rawgeti(L, -2, 2);
        lua_rawgeti(L, -3, 3);
        if (!lua_isnumber(L, -3) || !lua_isnumber(L, -2)) throw RunError(what + " point must be {x, y, \"label\"}");
        panel.has_point = true;
        panel.point_x = lua_tonumber(L, -3);
        panel.point_y = lua_tonumber(L, -2);
        if (lua_type(L, -1) == LUA_TSTRING) panel.point_label = lua_tostring(L, -1);
        lua_pop(L, 3);
      }
      lua_pop(L, 2);  // point, panel
      layout.xy.push_back(panel);
    }
  }
  lua_pop(L, 1);
  lua_getfield(L, 2, "every_step");
  std::vector<std::string> extra = string_list(L, lua_gettop(L), "report every_step");
  lua_pop(L, 1);
  for (const auto& nm : extra) check(nm);
  if (!known) return;  // check mode: the unknown names are listed
  r->run->set_report_layout(layout);
  r->run->record_every_step(extra);
}

LuaRunMargins& run_margins_extension() {
  static LuaRunMargins fn = nullptr;
  return fn;
}

int l_run_report(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  return protect(L, [&] {
    lua_getfield(L, 2, "margins");
    const bool margins = !lua_isnil(L, -1);
    if (margins) {
      // run:report{margins = {...}}: loop margins along this run's trajectory (linear/).
      if (!lua_istable(L, -1)) throw RunError("report: margins = {breaks = {...}, ...}");
      if (!run_margins_extension())
        throw RunError("run:report{margins} is not available in this program (it is linear/'s, linked into arfds)");
      const std::shared_ptr<const Diagram> d(std::shared_ptr<const Diagram>{}, &r->run->diagram());
      LuaHost* h = host_of(L);
      run_margins_extension()(L, lua_gettop(L), d, r->run->changed_params(), h->paths.out_dir / r->run->name(), h->check_only);
      lua_pop(L, 1);
      return 0;
    }
    lua_pop(L, 1);
    for (const char* k : {"strip", "xy", "every_step"}) {
      lua_getfield(L, 2, k);
      const bool layout = !lua_isnil(L, -1);
      lua_pop(L, 1);
      if (layout) {
        report_layout(L, r);
        return 0;
      }
    }
    std::vector<std::string> sigs;
    // report{"a", "b"} or report{signals = {"a", "b"}}, like record{signals = ...}
    int list = 2;
    lua_getfield(L, 2, "signals");
    if (!lua_isnil(L, -1)) {
      list = lua_gettop(L);
      lua_pushnil(L);
      while (lua_next(L, 2) != 0) {
        lua_pop(L, 1);
        if (lua_type(L, -1) != LUA_TSTRING || std::string(lua_tostring(L, -1)) != "signals") {
          lua_pop(L, 1);
          throw RunError("report: give {signals = {...}} or a plain list, not both");
        }
      }
    }
    for (auto& s : string_list(L, list, "report"))
      if (has_signal(L, r->run->diagram(), s)) sigs.push_back(s);
    r->run->report(sigs);
    return 0;
  });
}

int l_run_log(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  const char* text = luaL_checkstring(L, 2);
  if (!lua_isnoneornil(L, 3)) luaL_checktype(L, 3, LUA_TTABLE);
  lua_settop(L, 3);
  return protect(L, [&] {
    std::vector<std::pair<std::string, double>> vals;
    if (lua_istable(L, 3)) {
      lua_pushnil(L);
      while (lua_next(L, 3)) {
        if (lua_type(L, -2) == LUA_TSTRING && lua_type(L, -1) == LUA_TNUMBER)
          vals.emplace_back(lua_tostring(L, -2), lua_tonumber(L, -1));
        lua_pop(L, 1);
      }
      std::sort(vals.begin(), vals.end());
    }
    r->run->log("script", text, vals);
    return 0;
  });
}

int l_run_reset(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  return protect(L, [&] {
    r->run->reset();
    return 0;
  });
}

int l_run_hold(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  return protect(L, [&] {
    r->run->hold();
    return 0;
  });
}

int l_run_time(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  lua_pushnumber(L, r->run->time());
  return 1;
}

int l_run_name(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  lua_pushstring(L, r->run->name().c_str());
  return 1;
}

int l_run_go(lua_State* L) {
  LuaRun* r = check_run(L, 1);
  // go() without t_max ends only at a stop condition: without one it would never end.
  // (go(math.huge) says "until stopped" on purpose; the time limit still bounds it.)
  if (lua_isnoneornil(L, 2) && !r->run->has_stop_conditions())
    return luaL_error(L, "run:go(): no t_max and no stop condition, so the run would never end "
                         "(give go(t_max) in seconds, or run:stop_when(...) first)");
  const double t_max = luaL_optnumber(L, 2, HUGE_VAL);
  lua_settop(L, 1);
  const int n = protect(L, [&] {
    lua_State* prev = r->active;
    r->active = L;
    struct Restore {
      LuaRun* r;
      lua_State* prev;
      ~Restore() { r->active = prev; }
    } restore{r, prev};
    LuaHost* h = host_of(L);
    struct InGo {
      LuaHost* h;
      explicit InGo(LuaHost* x) : h(x) { ++h->go_depth; }
      ~InGo() { --h->go_depth; }
    } in_go(h);
    RunResult res;
    try {
      res = r->run->go(t_max);
    } catch (const NumericalFault& e) {
      h->failed_in_go = true;
      luaL_where(L, 1);  // the message protect() will raise
      h->fault_error = std::string(lua_tostring(L, -1)) + e.what();
      lua_pop(L, 1);
      throw;
    } catch (const std::exception&) {
      h->failed_in_go = true;  // a run failure, not an input error (protect())
      throw;
    }
    ScenarioRunSummary s{r->run->name(), std::move(res), r->final_dir};
    h->run_params.emplace_back(s.name, r->run->changed_params());
    h->runs.push_back(s);
    push_result(L, s);
    return 1;
  });
  LuaHost* h = host_of(L);
  if (h->runs.empty() || h->runs.back().result.stop_reason != "user") return n;
  // q at the single-step prompt ends the whole scenario, not just this run.
  h->user_quit = true;
  sandbox_abort(L, kUserQuitMessage);
  luaL_where(L, 1);
  lua_pushstring(L, kUserQuitMessage);
  lua_concat(L, 2);
  return lua_error(L);
}

int l_run_gc(lua_State* L) {
  auto* ud = static_cast<RunUd*>(luaL_checkudata(L, 1, kRunMeta));
  if (ud->r) {
    for (int ref : ud->r->refs) luaL_unref(L, LUA_REGISTRYINDEX, ref);
    delete ud->r;
    ud->r = nullptr;
  }
  sandbox_release_engine_bytes(L, ud->engine_bytes);
  ud->engine_bytes = 0;
  return 0;
}

int l_model_gc(lua_State* L) {
  static_cast<ModelUd*>(luaL_checkudata(L, 1, kModelMeta))->~ModelUd();
  return 0;
}

int l_model_tostring(lua_State* L) {
  ModelUd* m = check_model(L, 1);
  lua_pushfstring(L, "arfds model '%s'", m->diagram ? m->diagram->name().c_str() : "?");
  return 1;
}

int l_run_tostring(lua_State* L) {
  LuaRun* r = static_cast<RunUd*>(luaL_checkudata(L, 1, kRunMeta))->r;
  lua_pushfstring(L, "arfds run '%s'", r ? r->run->name().c_str() : "?");
  return 1;
}

std::map<std::string, LuaModelMethod>& model_extensions() {
  static std::map<std::string, LuaModelMethod> m;
  return m;
}
int call_model_extension(lua_State* L, const char* name) {
  ModelUd* m = check_model(L, 1);
  return protect(L, [&] {
    const auto it = model_extensions().find(name);
    if (it == model_extensions().end())
      throw RunError(std::string("model:") + name + " is not available in this program (it is linear/'s, linked into arfds)");
    return it->second(L, m->diagram, host_of(L)->check_only);
  });
}
int l_model_trim(lua_State* L) { return call_model_extension(L, "trim"); }
int l_model_linearize(lua_State* L) { return call_model_extension(L, "linearize"); }

int l_model_name(lua_State* L) {
  lua_pushstring(L, check_model(L, 1)->diagram->name().c_str());
  return 1;
}

void json_value(lua_State* L, int idx, std::string& out, int depth);

void json_table(lua_State* L, int idx, std::string& out, int depth) {
  if (depth > 32) throw RunError("result table nested too deeply (or a cycle) for JSON");
  idx = lua_absindex(L, idx);
  const lua_Unsigned n = lua_rawlen(L, idx);
  std::size_t count = 0;
  std::vector<std::string> keys;
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    ++count;
    if (lua_type(L, -2) == LUA_TSTRING) {
      std::size_t kn = 0;
      const char* kp = lua_tolstring(L, -2, &kn);
      keys.emplace_back(kp, kn);  // a NUL inside the key is kept
    } else if (lua_type(L, -2) == LUA_TNUMBER) {
      lua_pushvalue(L, -2);
      keys.emplace_back(lua_tostring(L, -1));
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
  }
  if (n > 0 && count == n) {
    out += '[';
    for (lua_Unsigned i = 1; i <= n; ++i) {
      if (i > 1) out += ", ";
      lua_rawgeti(L, idx, static_cast<lua_Integer>(i));
      json_value(L, -1, out, depth + 1);
      lua_pop(L, 1);
    }
    out += ']';
    return;
  }
  std::sort(keys.begin(), keys.end());
  out += '{';
  bool first = true;
  for (const auto& k : keys) {
    lua_pushlstring(L, k.data(), k.size());
    lua_rawget(L, idx);
    if (lua_isnil(L, -1)) {  // a numeric key: look it up as a number
      lua_pop(L, 1);
      lua_pushnumber(L, std::strtod(k.c_str(), nullptr));
      lua_rawget(L, idx);
    }
    out += first ? "" : ", ";
    first = false;
    out += json::quote(k) + ": ";
    json_value(L, -1, out, depth + 1);
    lua_pop(L, 1);
  }
  out += '}';
}

void json_value(lua_State* L, int idx, std::string& out, int depth) {
  switch (lua_type(L, idx)) {
    case LUA_TNIL: out += "null"; break;
    case LUA_TBOOLEAN: out += lua_toboolean(L, idx) ? "true" : "false"; break;
    case LUA_TNUMBER:
      if (lua_isinteger(L, idx))
        out += std::to_string(lua_tointeger(L, idx));
      else
        out += json::number(lua_tonumber(L, idx));
      break;
    case LUA_TSTRING: {  // with its length: a NUL inside is kept (as \u0000)
      std::size_t n = 0;
      const char* p = lua_tolstring(L, idx, &n);
      out += json::quote(std::string(p, n));
      break;
    }
    case LUA_TTABLE: json_table(L, idx, out, depth); break;
    default: out += json::quote(std::string("<") + luaL_typename(L, idx) + ">"); break;
  }
}

}  // namespace

std::string lua_to_json(lua_State* L, int index) {
  std::string s;
  json_value(L, lua_absindex(L, index), s, 0);
  return s;
}

void set_lua_model_method(const std::string& name, LuaModelMethod fn) { model_extensions()[name] = fn; }
void set_lua_run_margins(LuaRunMargins fn) { run_margins_extension() = fn; }

void open_arfds_api(lua_State* L, LuaHost* host) {
  lua_pushlightuserdata(L, host);
  lua_setfield(L, LUA_REGISTRYINDEX, kHostKey);

  static const luaL_Reg model_methods[] = {{"run", l_model_run}, {"params", l_params},
                                           {"signals", l_signals}, {"name", l_model_name},
                                           {"trim", l_model_trim}, {"linearize", l_model_linearize},
                                           {nullptr, nullptr}};
  luaL_newmetatable(L, kModelMeta);
  luaL_newlib(L, model_methods);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, l_model_gc);
  lua_setfield(L, -2, "__gc");
  lua_pushcfunction(L, l_model_tostring);
  lua_setfield(L, -2, "__tostring");
  lua_pop(L, 1);

  static const luaL_Reg run_methods[] = {
      {"set", l_run_set},         {"get", l_run_get},       {"at", l_run_at},
      {"every", l_run_every},     {"when", l_run_when},     {"on_change", l_run_on_change},
      {"override", l_run_override},
      {"release", l_run_release}, {"stop_when", l_run_stop_when}, {"stop", l_run_stop},
      {"record", l_run_record},   {"report", l_run_report}, {"log", l_run_log},
      {"record_after", l_run_record_after},
      {"reset", l_run_reset},     {"hold", l_run_hold},     {"go", l_run_go},
      {"time", l_run_time},       {"name", l_run_name},     {"params", l_params},
      {nullptr, nullptr}};
  luaL_newmetatable(L, kRunMeta);
  luaL_newlibtable(L, run_methods);
  lua_pushvalue(L, -2);
  luaL_setfuncs(L, run_methods, 1);  // upvalue 1: the metatable (check_run)
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, l_run_gc);
  lua_setfield(L, -2, "__gc");
  lua_pushcfunction(L, l_run_tostring);
  lua_setfield(L, -2, "__tostring");
  lua_pop(L, 1);

  static const luaL_Reg api[] = {{"load", l_load}, {"params", l_params}, {"signals", l_signals},
                                 {nullptr, nullptr}};
  luaL_newlib(L, api);
  lua_pushstring(L, ARFDS_VERSION);
  lua_setfield(L, -2, "version");
  lua_setglobal(L, "arfds");
}

}  // namespace arfds
