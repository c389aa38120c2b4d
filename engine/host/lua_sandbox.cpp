#include "engine/host/lua_sandbox.hpp"

#include <lua.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "engine/kernel/error.hpp"
#include "engine/kernel/input_file.hpp"

namespace arfds {

namespace fs = std::filesystem;

namespace {

bool is_inside(const fs::path& base, const fs::path& p) {
  auto b = base.begin(), q = p.begin();
  for (; b != base.end(); ++b, ++q)
    if (q == p.end() || *b != *q) return false;
  return true;
}

const SandboxPaths& paths_of(lua_State* L) {
  return *static_cast<const SandboxPaths*>(lua_touserdata(L, lua_upvalueindex(1)));
}

// Resolve argument `arg` (a string) for reading or writing and replace it on
// the stack with the resolved absolute path. Returns false with an error
// message pushed. No Lua error is raised in here (C++ locals unwind normally).
bool replace_path_arg(lua_State* L, int arg, bool write) {
  bool ok = true;
  try {
    std::size_t n = 0;
    const char* s = lua_tolstring(L, arg, &n);
    const std::string in(s, n);
    if (in.find('\0') != std::string::npos)
      throw RunError("scenario sandbox: the path '" + std::string(s) + "...' contains a NUL byte");
    const fs::path r = write ? sandbox_write_path(paths_of(L), in) : sandbox_read_path(paths_of(L), in);
    if (!write) {
      // Reading a FIFO blocks in open() (outside every limit); a device never ends.
      const std::string what = input_file_problem(r.string());
      if (!what.empty() && what != "no such file")
        throw RunError("scenario sandbox: reading '" + in + "': " + what);
    }
    lua_pushstring(L, r.c_str());
    lua_replace(L, arg);
  } catch (const std::exception& e) {
    lua_pushstring(L, e.what());
    ok = false;
  }
  return ok;
}

// Call the original function (upvalue 2) with the current arguments.
int call_original(lua_State* L) {
  const int n = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(2));
  lua_insert(L, 1);
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L);
}

int safe_io_open(lua_State* L) {
  luaL_checkstring(L, 1);
  const char* mode = luaL_optstring(L, 2, "r");
  const bool write = std::strpbrk(mode, "wa+") != nullptr;
  if (!replace_path_arg(L, 1, write)) return lua_error(L);
  return call_original(L);
}

int safe_io_lines(lua_State* L) {
  if (!lua_isnoneornil(L, 1)) {
    luaL_checkstring(L, 1);
    if (!replace_path_arg(L, 1, false)) return lua_error(L);
  }
  return call_original(L);
}

int safe_io_input(lua_State* L) {
  if (lua_type(L, 1) == LUA_TSTRING && !replace_path_arg(L, 1, false)) return lua_error(L);
  return call_original(L);
}

int safe_io_output(lua_State* L) {
  if (lua_type(L, 1) == LUA_TSTRING && !replace_path_arg(L, 1, true)) return lua_error(L);
  return call_original(L);
}

int safe_os_remove(lua_State* L) {
  luaL_checkstring(L, 1);
  if (!replace_path_arg(L, 1, true)) return lua_error(L);
  return call_original(L);
}

int safe_os_rename(lua_State* L) {
  luaL_checkstring(L, 1);
  luaL_checkstring(L, 2);
  if (!replace_path_arg(L, 1, true) || !replace_path_arg(L, 2, true)) return lua_error(L);
  return call_original(L);
}

int no_exit(lua_State* L) {
  return luaL_error(L, "os.exit is not available in a scenario (use error() to fail, or return results)");
}

// load(chunk [, chunkname [, mode [, env]]]): text chunks only.
int safe_load(lua_State* L) {
  const char* mode = luaL_optstring(L, 3, "t");
  if (std::strcmp(mode, "t") != 0)
    return luaL_error(L, "load: only text chunks (mode \"t\") are allowed in a scenario");
  if (lua_gettop(L) < 3) lua_settop(L, 3);
  lua_pushstring(L, "t");
  lua_replace(L, 3);
  return call_original(L);
}

int load_text_file(lua_State* L, const char* path) {
  // Leaves the chunk (or an error message) on the stack.
  return luaL_loadfilex(L, path, "t");
}

int safe_loadfile(lua_State* L) {
  luaL_checkstring(L, 1);
  const char* mode = luaL_optstring(L, 2, "t");
  if (std::strcmp(mode, "t") != 0) return luaL_error(L, "loadfile: only text chunks are allowed in a scenario");
  const bool has_env = !lua_isnone(L, 3);
  if (!replace_path_arg(L, 1, false)) return lua_error(L);
  if (load_text_file(L, lua_tostring(L, 1)) != LUA_OK) {
    lua_pushnil(L);
    lua_insert(L, -2);
    return 2;
  }
  if (has_env) {
    lua_pushvalue(L, 3);
    if (!lua_setupvalue(L, -2, 1)) lua_pop(L, 1);
  }
  return 1;
}

int safe_dofile(lua_State* L) {
  luaL_checkstring(L, 1);
  lua_settop(L, 1);
  if (!replace_path_arg(L, 1, false)) return lua_error(L);
  if (load_text_file(L, lua_tostring(L, 1)) != LUA_OK) return lua_error(L);
  lua_call(L, 0, LUA_MULTRET);
  return lua_gettop(L) - 1;
}

bool valid_module_name(const char* s) {
  // name(.name)*, each name an identifier: no "..", no "/", no absolute paths.
  bool start = true;
  for (const char* c = s; *c; ++c) {
    if (*c == '.') {
      if (start) return false;
      start = true;
    } else if (std::isalpha(static_cast<unsigned char>(*c)) || *c == '_' ||
               (!start && std::isdigit(static_cast<unsigned char>(*c)))) {
      start = false;
    } else {
      return false;
    }
  }
  return !start;
}

// Pushes the module's file path and returns true, or pushes a "no file" note.
bool find_module(lua_State* L, const char* name) {
  bool ok = false;
  try {
    std::string rel = name;
    for (char& c : rel)
      if (c == '.') c = '/';
    rel += ".lua";
    const fs::path f = fs::weakly_canonical(paths_of(L).script_dir / rel);
    ok = fs::is_regular_file(f) && is_inside(paths_of(L).script_dir, f);
    if (ok)
      lua_pushstring(L, f.c_str());
    else
      lua_pushfstring(L, "\n\tno file '%s' under the scenario's folder", rel.c_str());
  } catch (const std::exception& e) {
    lua_pushfstring(L, "\n\t%s", e.what());
  }
  return ok;
}

// package.searchers entry: `require "a.b"` loads <scenario folder>/a/b.lua.
int scenario_searcher(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  if (!valid_module_name(name)) {
    lua_pushfstring(L, "\n\tmodule name '%s' is not allowed (letters, digits, _ and dots only)", name);
    return 1;
  }
  if (!find_module(L, name)) return 1;
  if (luaL_loadfilex(L, lua_tostring(L, -1), "t") != LUA_OK) return lua_error(L);
  lua_insert(L, -2);  // loader, file name
  return 2;
}

void wrap(lua_State* L, int table, const char* name, lua_CFunction f, const SandboxPaths* p) {
  lua_pushlightuserdata(L, const_cast<SandboxPaths*>(p));
  lua_getfield(L, table, name);
  lua_pushcclosure(L, f, 2);
  lua_setfield(L, table, name);
}

void remove_field(lua_State* L, int table, const char* name) {
  lua_pushnil(L);
  lua_setfield(L, table, name);
}

// setmetatable(t, mt) with mt carrying a __gc field: refused. Lua runs finalizers with hooks
// off (lgc.c GCTM), so a loop in one escaped the instruction budget and the time limit, and
// the state's close ran it again in `arfds check` and `arfds params`. (A __gc added to mt
// later is never called: Lua marks an object for finalization only here.)
int safe_setmetatable(lua_State* L) {
  if (lua_type(L, 2) == LUA_TTABLE) {
    lua_pushliteral(L, "__gc");
    const int t = lua_rawget(L, 2);
    lua_pop(L, 1);
    if (t != LUA_TNIL)
      return luaL_error(L, "setmetatable: __gc finalizers are not available in a scenario "
                           "(they would run outside the instruction budget and the time limit)");
  }
  return call_original(L);
}

SandboxPaths& sandbox_of(lua_State* L);

// Charge `n` units of C-side work (a loop inside a library function, which the count hook
// never sees) to the instruction budget; raise the budget error when it would pass it.
void charge_instructions(lua_State* L, double n) {
  SandboxPaths& p = sandbox_of(L);
  const std::uint64_t lim = p.limits.instructions;
  if (lim == 0) return;
  if (n > static_cast<double>(lim) || p.usage.instructions + static_cast<std::uint64_t>(n) > lim) {
    char what[256];
    std::snprintf(what, sizeof what, "%s", instruction_budget_message(lim).c_str());
    luaL_error(L, "%s", what);
  }
  p.usage.instructions += static_cast<std::uint64_t>(n);
}

// table.move(a1, f, e, t [, a2]): e - f + 1 element moves, charged to the budget
// (table.move(t, 1, 2^50, 2) looped in C for days).
int safe_table_move(lua_State* L) {
  const lua_Integer f = luaL_checkinteger(L, 2);
  const lua_Integer e = luaL_checkinteger(L, 3);
  if (e >= f) charge_instructions(L, static_cast<double>(e) - static_cast<double>(f) + 1.0);
  return call_original(L);
}

// string.rep(s, n [, sep]): Lua's loop runs n times even when s and sep are empty
// (string.rep("", 2^50) looped in C); the result is "" then, without the loop.
int safe_string_rep(lua_State* L) {
  std::size_t l = 0, lsep = 0;
  luaL_checklstring(L, 1, &l);
  const lua_Integer n = luaL_checkinteger(L, 2);
  luaL_optlstring(L, 3, "", &lsep);
  if (l + lsep == 0 || n <= 0) {
    lua_pushliteral(L, "");
    return 1;
  }
  return call_original(L);  // Lua's size check and the memory cap bound the copies
}

// io.write(...) and file:write(...): the bytes go to the output budget first (a script
// once wrote 100 MB/s into --out with no limit). Numbers are charged as 32 bytes.
int safe_write(lua_State* L) {
  OutputBudget* b = current_output_budget();
  if (b) {
    std::size_t n = 0;
    for (int i = 1; i <= lua_gettop(L); ++i) {
      if (lua_type(L, i) == LUA_TSTRING) {
        std::size_t l = 0;
        lua_tolstring(L, i, &l);
        n += l;
      } else if (lua_type(L, i) == LUA_TNUMBER) {
        n += 32;
      }
    }
    bool over = false;
    {
      try {
        b->charge(n);
      } catch (const std::exception&) {
        over = true;
      }
    }
    if (over) {
      char what[256];
      std::snprintf(what, sizeof what, "%s", output_limit_message(b->limit).c_str());
      return luaL_error(L, "%s", what);
    }
  }
  return call_original(L);
}

// ---- limits ------------------------------------------------------------------

constexpr int kHookEvery = 10000;  // instructions between hook calls

// "file:line" of the innermost Lua function running in L (nothing if none). Called from
// the allocator: lua_getstack and lua_getinfo("Sl") read the call chain and allocate
// nothing ("f" and "L" would push or build tables).
// Lua 5.4.6 turns the stack pointers into offsets while it reallocates the stack (relstack),
// so the call chain cannot be read from inside that allocation there; 5.4.0-5.4.5 allocate
// the new stack first and keep the old one valid (Debian 12 has 5.4.4).
void note_position(lua_State* L, char* out, std::size_t size) {
#if LUA_VERSION_RELEASE_NUM >= 50406
  (void)L, (void)out, (void)size;
#else
  lua_Debug ar;
  for (int level = 0; level < 200 && lua_getstack(L, level, &ar); ++level) {
    if (!lua_getinfo(L, "Sl", &ar) || ar.currentline <= 0) continue;
    std::snprintf(out, size, "%s:%d", ar.short_src, ar.currentline);
    return;
  }
#endif
}

// lua_Alloc with a cap: growth past limits.memory_bytes is refused (returns
// NULL), which Lua turns into its "not enough memory" error. Shrinking and
// freeing always succeed, as Lua requires.
void* capped_alloc(void* ud, void* ptr, std::size_t osize, std::size_t nsize) {
  auto* p = static_cast<SandboxPaths*>(ud);
  if (ptr == nullptr) osize = 0;  // osize is a type tag then
  if (nsize == 0) {
    std::free(ptr);
    p->usage.bytes -= osize;
    return nullptr;
  }
  const std::size_t cap = p->limits.memory_bytes;
  if (nsize > osize && cap > 0 && (nsize - osize > cap || p->usage.bytes > cap - (nsize - osize))) {
    if (!p->usage.refused_at[0] && p->state) note_position(p->state, p->usage.refused_at, sizeof p->usage.refused_at);
    return nullptr;
  }
  void* q = std::realloc(ptr, nsize);
  if (q) {
    p->usage.bytes = p->usage.bytes - osize + nsize;
    if (p->usage.bytes > p->usage.peak_bytes) p->usage.peak_bytes = p->usage.bytes;
  }
  return q;
}

SandboxPaths& sandbox_of(lua_State* L) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  return *static_cast<SandboxPaths*>(ud);
}

void budget_hook(lua_State* L, lua_Debug*) {
  SandboxPaths& p = sandbox_of(L);
  p.usage.instructions += kHookEvery;
  char what[256];
  {
    std::string m;  // destroyed before lua_error's longjmp
    if (!p.abort_message.empty())
      m = p.abort_message;
    else if (p.limits.instructions > 0 && p.usage.instructions > p.limits.instructions)
      m = instruction_budget_message(p.limits.instructions);
    else if (p.limits.deadline && std::chrono::steady_clock::now() > *p.limits.deadline)
      m = time_limit_message(p.limits.time_limit_s);
    if (m.empty()) return;
    std::snprintf(what, sizeof what, "%s", m.c_str());
  }
  // From now on at every instruction, so that pcall() cannot swallow it for long.
  lua_sethook(L, budget_hook, LUA_MASKCOUNT, 1);
  luaL_where(L, 0);  // in a hook, level 0 is the Lua function being run
  lua_pushstring(L, what);
  lua_concat(L, 2);
  lua_error(L);
}

int panic(lua_State* L) {
  const char* m = lua_tostring(L, -1);
  std::fprintf(stderr, "arfds: unprotected error in Lua: %s\n", m ? m : "(not a string)");
  return 0;  // Lua aborts
}

}  // namespace

std::string instruction_budget_message(std::uint64_t limit) {
  return "scenario exceeded its instruction budget of " + std::to_string(limit) +
         " instructions (raise it with arfds run --instruction-limit N)";
}

void sandbox_charge_engine_bytes(lua_State* L, std::size_t bytes) {
  SandboxPaths& p = sandbox_of(L);
  const std::size_t cap = p.limits.memory_bytes;
  auto over = [&] { return cap > 0 && (bytes > cap || p.usage.bytes > cap - bytes); };
  if (over()) lua_gc(L, LUA_GCCOLLECT);  // unreachable runs give their bytes back
  if (over()) {
    char what[200];
    std::snprintf(what, sizeof what,
                  "not enough memory: a new run needs %zu bytes beyond the %zu MB memory limit "
                  "(raise it with --memory-limit MB)",
                  bytes, cap >> 20);
    luaL_error(L, "%s", what);
  }
  p.usage.bytes += bytes;
  if (p.usage.bytes > p.usage.peak_bytes) p.usage.peak_bytes = p.usage.bytes;
  lua_gc(L, LUA_GCSTEP, static_cast<int>(std::min<std::size_t>(bytes >> 10, 1 << 20)));
}

void sandbox_release_engine_bytes(lua_State* L, std::size_t bytes) {
  SandboxPaths& p = sandbox_of(L);
  p.usage.bytes -= std::min(bytes, p.usage.bytes);
}

void sandbox_reset_budget(lua_State* L) {
  sandbox_of(L).usage.instructions = 0;
  sandbox_of(L).usage.refused_at[0] = 0;
  lua_sethook(L, budget_hook, LUA_MASKCOUNT, kHookEvery);
}

void sandbox_abort(lua_State* L, const std::string& message) {
  sandbox_of(L).abort_message = message;
  lua_sethook(L, budget_hook, LUA_MASKCOUNT, 1);
}

fs::path sandbox_read_path(const SandboxPaths& p, const std::string& path) {
  fs::path q(path);
  if (q.is_relative()) q = p.script_dir / q;
  return q.lexically_normal();
}

fs::path sandbox_write_path(const SandboxPaths& p, const std::string& path) {
  fs::path q(path);
  if (q.is_relative()) q = p.out_dir / q;
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(q, ec);
  if (ec || !is_inside(p.out_dir, r) || r == p.out_dir)
    throw RunError("scenario sandbox: writing '" + path +
                   "' is not allowed (a scenario writes only inside its output directory)");
  return r;
}

namespace {
// "chunk:123: ..." (Lua's own position prefix).
bool has_position(const char* m) {
  const char* c = std::strchr(m, ':');
  if (!c || c == m || !std::isdigit(static_cast<unsigned char>(c[1]))) return false;
  ++c;
  while (std::isdigit(static_cast<unsigned char>(*c))) ++c;
  return *c == ':';
}
}  // namespace

std::string sandbox_error_text(lua_State* L, int status, const char* fallback) {
  const char* m = lua_tostring(L, -1);
  std::string text = m ? m : fallback;
  if (status != LUA_ERRMEM) return text;
  const SandboxPaths& p = sandbox_of(L);
  std::string s = p.usage.refused_at[0] ? std::string(p.usage.refused_at) + ": " : std::string();
  s += text;
  if (p.limits.memory_bytes > 0)
    s += " (the scenario's memory limit of " + std::to_string(p.limits.memory_bytes >> 20) +
         " MB; raise it with --memory-limit MB)";
  return s;
}

int lua_traceback_handler(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  if (!msg && luaL_getmetafield(L, 1, "__tostring") != LUA_TNIL) {
    // error(obj) with a __tostring: its text, where it was raised (level 0 is this
    // handler, 1 the C function `error`, 2 its caller: the place error("text") names).
    lua_pop(L, 1);
    luaL_where(L, 2);
    luaL_tolstring(L, 1, nullptr);
    lua_concat(L, 2);
    msg = lua_tostring(L, -1);
  }
  if (!msg) {
    luaL_where(L, 2);
    lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    lua_concat(L, 2);
    msg = lua_tostring(L, -1);
  }
  if (std::strstr(msg, "stack traceback:")) return 1;  // a nested run already added one
  // An error raised inside a C function ("C stack overflow" in string.gsub, "resulting
  // string too large" in string.rep) has no position: give the innermost Lua line's.
  if (!has_position(msg)) {
    lua_Debug ar;
    for (int level = 1; lua_getstack(L, level, &ar); ++level)
      if (lua_getinfo(L, "Sl", &ar) && ar.currentline > 0) {
        msg = lua_pushfstring(L, "%s:%d: %s", ar.short_src, ar.currentline, msg);
        break;
      }
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

lua_State* new_sandboxed_state(SandboxPaths& paths) {
  paths.usage = SandboxUsage{};
  paths.output = OutputBudget{paths.limits.output_bytes, 0};
  lua_State* L = lua_newstate(capped_alloc, &paths);
  if (!L) throw RunError("cannot create a Lua state (out of memory)");
  paths.state = L;
  lua_atpanic(L, panic);
  lua_sethook(L, budget_hook, LUA_MASKCOUNT, kHookEvery);
  static const luaL_Reg libs[] = {{LUA_GNAME, luaopen_base},          {LUA_LOADLIBNAME, luaopen_package},
                                  {LUA_COLIBNAME, luaopen_coroutine}, {LUA_TABLIBNAME, luaopen_table},
                                  {LUA_IOLIBNAME, luaopen_io},        {LUA_OSLIBNAME, luaopen_os},
                                  {LUA_STRLIBNAME, luaopen_string},   {LUA_MATHLIBNAME, luaopen_math},
                                  {LUA_UTF8LIBNAME, luaopen_utf8},    {nullptr, nullptr}};
  for (const luaL_Reg* l = libs; l->func; ++l) {
    luaL_requiref(L, l->name, l->func, 1);
    lua_pop(L, 1);
  }
  const SandboxPaths* p = &paths;

  lua_pushglobaltable(L);
  const int G = lua_gettop(L);
  wrap(L, G, "load", safe_load, p);
  lua_pushlightuserdata(L, const_cast<SandboxPaths*>(p));
  lua_pushcclosure(L, safe_loadfile, 1);
  lua_setfield(L, G, "loadfile");
  lua_pushlightuserdata(L, const_cast<SandboxPaths*>(p));
  lua_pushcclosure(L, safe_dofile, 1);
  lua_setfield(L, G, "dofile");

  wrap(L, G, "setmetatable", safe_setmetatable, p);
  lua_getglobal(L, "table");
  wrap(L, lua_gettop(L), "move", safe_table_move, p);
  lua_getglobal(L, "string");
  wrap(L, lua_gettop(L), "rep", safe_string_rep, p);

  lua_getglobal(L, "io");
  const int IO = lua_gettop(L);
  remove_field(L, IO, "popen");
  remove_field(L, IO, "tmpfile");
  wrap(L, IO, "open", safe_io_open, p);
  wrap(L, IO, "lines", safe_io_lines, p);
  wrap(L, IO, "input", safe_io_input, p);
  wrap(L, IO, "output", safe_io_output, p);
  wrap(L, IO, "write", safe_write, p);
  luaL_getmetatable(L, LUA_FILEHANDLE);
  lua_getfield(L, -1, "__index");  // the file methods
  wrap(L, lua_gettop(L), "write", safe_write, p);
  lua_pop(L, 2);

  lua_getglobal(L, "os");
  const int OS = lua_gettop(L);
  for (const char* f : {"execute", "tmpname", "getenv", "setlocale"}) remove_field(L, OS, f);
  lua_pushcfunction(L, no_exit);
  lua_setfield(L, OS, "exit");
  wrap(L, OS, "remove", safe_os_remove, p);
  wrap(L, OS, "rename", safe_os_rename, p);

  lua_getglobal(L, "package");
  const int PKG = lua_gettop(L);
  remove_field(L, PKG, "loadlib");
  lua_pushstring(L, "");
  lua_setfield(L, PKG, "cpath");
  lua_pushstring(L, "");
  lua_setfield(L, PKG, "path");
  lua_getfield(L, PKG, "searchers");
  lua_rawgeti(L, -1, 1);  // keep the preload searcher
  lua_newtable(L);
  lua_insert(L, -2);
  lua_rawseti(L, -2, 1);
  lua_pushlightuserdata(L, const_cast<SandboxPaths*>(p));
  lua_pushcclosure(L, scenario_searcher, 1);
  lua_rawseti(L, -2, 2);
  lua_setfield(L, PKG, "searchers");
  lua_pop(L, 1);  // old searchers
  lua_settop(L, 0);
  return L;
}

}  // namespace arfds
