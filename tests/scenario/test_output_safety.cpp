// Output and data safety (issue 28, findings 7-10, 14; docs/hardening.md "Guarantees"):
// an existing output folder is replaced in place (a mount point cannot be renamed or
// removed), only when its marker lists every entry; invalid UTF-8 and NUL from Lua never
// make invalid JSON or cut a string short; the command line's help.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "json_read.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {
const char* kModel = "diagram: m\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\n";
const char* kScript = "local r = arfds.load('m.yaml'):run{}\nreturn r:go(0.1).stop_reason\n";

ino_t inode(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return st.st_ino;
}

int sh(const std::string& cmd, std::string* out) {
  const std::string log = "/tmp/arfds_safety_out_" + std::to_string(::getpid());
  const int st = std::system((cmd + " > " + log + " 2>&1").c_str());
  *out = slurp(log);
  fs::remove(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
}  // namespace

TEST_CASE("an existing arfds output is replaced in place, keeping the folder itself", "[output]") {
  // The folder is never renamed or removed (a mount point cannot be): its entries are.
  Workspace w;
  w.write("m.yaml", kModel);
  auto r = w.run("a.lua", kScript);
  REQUIRE(r.exit_code == 0);
  const ino_t before = inode(w.out());
  CHECK(slurp(w.out() / ".arfds-output") == "arfds output folder; entries written by arfds:\nresults.json\nrun1\n");
  // A second run with another run name: the old run folder goes, the new one comes.
  r = w.run("b.lua", "local r = arfds.load('m.yaml'):run{name = 'second'}\nreturn r:go(0.1).stop_reason\n");
  REQUIRE(r.exit_code == 0);
  CHECK(inode(w.out()) == before);
  CHECK_FALSE(fs::exists(w.out() / "run1"));
  CHECK(fs::exists(w.out() / "second" / "record.csv") == false);  // no record asked
  CHECK(fs::exists(w.out() / "second" / "manifest.json"));
  CHECK(slurp(w.out() / ".arfds-output") == "arfds output folder; entries written by arfds:\nresults.json\nsecond\n");
  for (const auto& e : fs::directory_iterator(w.out()))
    CHECK(e.path().filename().string().find("staging") == std::string::npos);
}

TEST_CASE("a folder that arfds did not write is never replaced, results.json or not", "[output]") {
  Workspace w;
  w.write("m.yaml", kModel);
  // A thesis folder that happens to hold a results.json.
  fs::create_directories(w.out());
  std::ofstream(w.out() / "results.json") << "{}";
  std::ofstream(w.out() / "thesis.tex") << "precious";
  auto r = w.run("a.lua", kScript);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.error, Contains("output folder not replaced") && Contains("not written by arfds"));
  CHECK(slurp(w.out() / "thesis.tex") == "precious");
  // An arfds output into which a user put a file of their own: refused, naming the file.
  fs::remove_all(w.out());
  REQUIRE(w.run("a.lua", kScript).exit_code == 0);
  std::ofstream(w.out() / "notes.txt") << "mine";
  r = w.run("a.lua", kScript);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.error, Contains("it holds 'notes.txt', which arfds did not write"));
  CHECK(slurp(w.out() / "notes.txt") == "mine");
  CHECK(fs::exists(w.out() / "run1"));
}

TEST_CASE("invalid UTF-8 and NUL from Lua give valid JSON, nothing cut short", "[output][json]") {
  Workspace w;
  w.write("m.yaml", kModel);
  const auto r = w.run("u.lua",
                       "local r = arfds.load('m.yaml'):run{}\n"
                       "r:log('bad \\xff\\xfe text, ok \\u{e9}')\n"
                       "r:go(0.1)\n"
                       "return {s = 'a\\0b', bad = '\\xc3\\x28', ['k\\0ey'] = 1, e = '\\u{1F600}'}\n");
  REQUIRE(r.exit_code == 0);
  CHECK(r.results_json == "{\"bad\": \"\\ufffd(\", \"e\": \"\xF0\x9F\x98\x80\", \"k\\u0000ey\": 1, \"s\": \"a\\u0000b\"}");
  const std::string ev = slurp(w.out() / "run1" / "events.jsonl");
  CHECK_THAT(ev, Contains("bad \\ufffd\\ufffd text, ok \xC3\xA9"));
  // A run name or a path with a NUL is refused, not cut at the NUL.
  const auto n = w.run("n.lua", "local r = arfds.load('m.yaml'):run{name = 'a\\0../../x'}\nreturn 1\n");
  CHECK(n.exit_code != 0);
  CHECK_THAT(n.error, Contains("run name must be"));
  const auto p = w.run("p.lua", "return io.open('x\\0/../../../etc/passwd', 'w')\n");
  CHECK(p.exit_code != 0);
  CHECK_THAT(p.error, Contains("contains a NUL byte"));
}

TEST_CASE("the command line lists every command and `help CMD` is that command's help", "[cli]") {
  std::string out;
  CHECK(sh(std::string("'") + ARFDS_BINARY + "'", &out) == 2);
  for (const char* c : {"run", "check", "diagram", "blocks", "params", "montecarlo", "plot", "codegen"})
    CHECK_THAT(out, Contains(std::string("  ") + c));
  CHECK(sh(std::string("'") + ARFDS_BINARY + "' help run", &out) == 0);
  CHECK_THAT(out, Contains("usage: arfds run SCENARIO.lua"));
  CHECK(sh(std::string("'") + ARFDS_BINARY + "' help check", &out) == 0);
  CHECK_THAT(out, Contains("usage: arfds check"));
}

TEST_CASE("an error object with __tostring gives its text at file:line", "[cli][errors]") {
  Workspace w;
  auto r = w.run("obj.lua", "local x = 1\nerror(setmetatable({}, {__tostring = function() return 'boom' end}))\n");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("obj.lua:2: boom"));
  r = w.run("tbl.lua", "local x = 1\nerror({code = 7})\n");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.error, Contains("tbl.lua:2: (error object is a table value)"));
}

TEST_CASE("on a terminal the progress line is cleared before the script prints", "[cli][progress]") {
  // `script` (util-linux) gives arfds a terminal; the run is paced (--realtime) so the
  // progress line is drawn between the prints.
  Workspace w;
  w.write("m.yaml", kModel);
  w.write("p.lua", "local r = arfds.load('m.yaml'):run{steps_per_second = 10}\n"
                   "r:every(0.5, function() print('hello from the script') end)\nreturn r:go(1.5).t\n");
  std::string out;
  const std::string cmd = "cd '" + (w.dir / "scen").string() + "' && script -qec \"'" + ARFDS_BINARY +
                          "' run p.lua --realtime --no-plot --out ../out\" /dev/null";
  REQUIRE(sh(cmd, &out) == 0);
  // Every print starts on a cleared line, never after the progress text.
  std::size_t n = 0;
  for (std::size_t at = out.find("hello from the script"); at != std::string::npos;
       at = out.find("hello from the script", at + 1)) {
    ++n;
    const std::size_t nl = out.rfind('\n', at);
    const std::string before = out.substr(nl == std::string::npos ? 0 : nl + 1, at - (nl == std::string::npos ? 0 : nl + 1));
    INFO("text before the print on its line: '" << before << "'");
    CHECK((before.empty() || (before.size() >= 3 && before.compare(before.size() - 3, 3, "\x1b[K") == 0)));
  }
  CHECK(n == 4);  // t = 0, 0.5, 1, 1.5 s
  CHECK_THAT(out, Contains("run1: t ="));
}
