// Each way out of the scenario sandbox is tried and must fail with a clear
// message, leaving no trace outside the run's output directory.
#include <catch2/catch.hpp>

#include <lua.hpp>

#include "engine/host/lua_sandbox.hpp"
#include "json_read.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;

namespace {
// Runs `body`; expects a script error whose message contains `what`.
void expect_refused(const Workspace& w, const std::string& body, const std::string& what) {
  const auto o = w.run("escape.lua", body);
  INFO(body);
  CHECK(o.exit_code == 1);
  CHECK_THAT(o.error, Contains(what));
  CHECK_FALSE(std::filesystem::exists(w.out()));
}
}  // namespace

TEST_CASE("scripts cannot run programs", "[sandbox]") {
  Workspace w;
  const auto marker = (w.dir / "ran").string();
  expect_refused(w, "os.execute('touch " + marker + "')", "execute");
  expect_refused(w, "io.popen('touch " + marker + "')", "popen");
  CHECK_FALSE(std::filesystem::exists(marker));
  // os.exit would skip the host's cleanup: it is an error instead.
  expect_refused(w, "os.exit(0)", "os.exit is not available");
}

TEST_CASE("scripts cannot load native code or modules from outside their folder", "[sandbox]") {
  Workspace w;
  expect_refused(w, "package.loadlib('libc.so.6', 'puts')", "loadlib");
  // The C searchers are gone: a module is only ever a .lua file in the folder.
  w.write("nativemod.so", "not a library");
  expect_refused(w, "require 'nativemod'", "no file 'nativemod.lua' under the scenario's folder");
  std::ofstream(w.dir / "outside.lua") << "return {x = 1}\n";
  expect_refused(w, "require '..outside'", "is not allowed");
  expect_refused(w, "require '/tmp/outside'", "is not allowed");
  // A symbolic link in the folder that points outside it is refused too.
  std::filesystem::create_symlink(w.dir / "outside.lua", w.dir / "scen" / "link.lua");
  expect_refused(w, "require 'link'", "no file 'link.lua' under the scenario's folder");
  // Binary chunks (which can crash the VM) are refused by load and loadfile.
  expect_refused(w, "assert(load(string.dump(function() return 1 end)))", "attempt to load a binary chunk");
  expect_refused(w, "assert(load(string.dump(function() end), 'x', 'b'))", "only text chunks");
  {
    lua_State* L = luaL_newstate();
    REQUIRE(luaL_loadstring(L, "return 1") == LUA_OK);
    std::string chunk;
    lua_dump(L, [](lua_State*, const void* p, size_t n, void* ud) {
      static_cast<std::string*>(ud)->append(static_cast<const char*>(p), n);
      return 0;
    }, &chunk, 0);
    lua_close(L);
    std::ofstream(w.dir / "scen/chunk.luac", std::ios::binary) << chunk;
  }
  expect_refused(w, "assert(loadfile('chunk.luac'))", "binary chunk");
  expect_refused(w, "dofile('chunk.luac')", "binary chunk");
  expect_refused(w, "require 'chunk'", "no file 'chunk.lua'");
  // What is allowed: .lua modules under the folder, text chunks.
  std::filesystem::create_directories(w.dir / "scen/helpers");
  std::ofstream(w.dir / "scen/helpers/util.lua") << "return {twice = function(x) return 2 * x end}\n";
  const auto ok = w.run("ok.lua", "local u = require 'helpers.util'\nreturn {u.twice(21), load('return 5')()}\n");
  CHECK(ok.exit_code == 0);
  CHECK(ok.results_json == "[42, 5]");
  CHECK(w.run("dbg.lua", "return debug == nil").results_json == "true");
}

TEST_CASE("a sibling whose name starts with the output folder's is outside it", "[sandbox]") {
  // The output folder is <dir>/out; <dir>/out2 and <dir>/out.bak share its name as a prefix
  // of characters, not of path components: writing there is refused.
  Workspace w;
  std::filesystem::create_directories(w.dir / "out2");
  const std::string sib = (w.dir / "out2" / "evil.txt").string();
  const std::string bak = (w.dir / "out.bak").string();
  expect_refused(w, "io.open('" + sib + "', 'w')", "writing '" + sib + "' is not allowed");
  expect_refused(w, "io.open('../out2/evil.txt', 'w')", "is not allowed");
  expect_refused(w, "io.open('" + bak + "', 'w')", "is not allowed");
  expect_refused(w, "os.rename('" + sib + "', 'x.txt')", "is not allowed");
  CHECK_FALSE(std::filesystem::exists(w.dir / "out2" / "evil.txt"));
  CHECK_FALSE(std::filesystem::exists(w.dir / "out.bak"));
  // The check itself, with the output folder the sandbox is given (a run gives it its
  // staging folder, whose name the script does not know): <dir>/out, beside <dir>/out2.
  std::filesystem::create_directories(w.dir / "out");
  SandboxPaths p;
  p.script_dir = std::filesystem::canonical(w.dir / "scen");
  p.out_dir = std::filesystem::canonical(w.dir / "out");
  for (const std::string& bad : {sib, (w.dir / "out2").string(), bak, std::string("../out2/evil.txt"),
                                 std::string("../out.bak"), (w.dir / "out").string()}) {
    INFO(bad);
    CHECK_THROWS_WITH(sandbox_write_path(p, bad), Contains("is not allowed"));
  }
  CHECK(sandbox_write_path(p, "ok.txt") == p.out_dir / "ok.txt");
  CHECK(sandbox_write_path(p, (w.dir / "out" / "sub" / "ok.txt").string()) == p.out_dir / "sub" / "ok.txt");
}

TEST_CASE("scripts write only inside their output directory", "[sandbox]") {
  Workspace w;
  const auto victim = w.dir / "victim.txt";
  std::ofstream(victim) << "keep";
  const std::string v = victim.string();
  expect_refused(w, "io.open('" + v + "', 'w')", "writing '" + v + "' is not allowed");
  expect_refused(w, "io.open('" + v + "', 'a')", "is not allowed");
  expect_refused(w, "io.open('" + v + "', 'r+')", "is not allowed");
  expect_refused(w, "io.open('../victim2.txt', 'w')", "is not allowed");
  expect_refused(w, "io.output('" + v + "')", "is not allowed");
  expect_refused(w, "os.remove('" + v + "')", "is not allowed");
  expect_refused(w, "os.rename('" + v + "', 'stolen.txt')", "is not allowed");
  expect_refused(w, "os.tmpname()", "tmpname");
  expect_refused(w, "io.tmpfile()", "tmpfile");
  CHECK(slurp(victim) == "keep");
  CHECK_FALSE(std::filesystem::exists(w.dir / "victim2.txt"));
  // Reading is allowed (relative to the scenario's folder); writing inside
  // the output directory is allowed and the file is part of the output.
  const auto o = w.run("okwrite.lua", R"(
local f = assert(io.open("notes.txt", "w")); f:write("hello"); f:close()
os.rename("notes.txt", "notes2.txt")
local g = assert(io.open("fall.yaml")); local first = g:read("l"); g:close()
local k = assert(io.open(")" + v + R"(")); local kept = k:read("a"); k:close()
return {first = first, kept = kept}
)");
  REQUIRE(o.exit_code == 0);
  CHECK(slurp(w.out() / "notes2.txt") == "hello");
  CHECK(test_json::parse(o.results_json)["kept"].str == "keep");
}
