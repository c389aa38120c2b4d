// model:trim{...} and model:linearize{...} in a Lua scenario (linear/lua_linear.cpp): the
// scenario tests/linear/lua_linear.lua checks its results against hand solutions and fails
// (error) on a mismatch; a misspelt option is refused by name.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

namespace {
struct Out {
  int rc;
  std::string text;
};
Out run(const std::string& args) {
  const std::string cmd = std::string(ARFDS_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string s;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) s += buf;
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, s};
}
}  // namespace

TEST_CASE("model:trim and model:linearize from a scenario", "[linear][lua]") {
  const auto dir = std::filesystem::temp_directory_path() / "arfds_linear_lua";
  std::filesystem::remove_all(dir);
  const Out o = run("run " ARFDS_SOURCE_DIR "/tests/linear/lua_linear.lua --out " + dir.string());
  INFO(o.text);
  CHECK(o.rc == 0);
  CHECK_THAT(o.text, Catch::Contains("trim: de "));
  CHECK_THAT(o.text, Catch::Contains("poles -0.4 +- 1.959592j found"));
  const Out bad = run("run " ARFDS_SOURCE_DIR "/tests/linear/lua_linear_bad.lua --out " + dir.string() + "_bad");
  INFO(bad.text);
  CHECK(bad.rc != 0);
  CHECK_THAT(bad.text, Catch::Contains("model:trim: unknown option 'forse'"));
}
