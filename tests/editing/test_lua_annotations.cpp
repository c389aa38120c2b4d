// scenarios/arfds.d.lua annotates exactly the functions engine/host/lua_scenario.cpp registers
// (open_arfds_api's luaL_Reg tables): a function added without its annotation fails here, as
// does an annotation of a function that does not exist. Each has a doc line and its
// parameters annotated.
#include <catch2/catch.hpp>

#include <regex>
#include <set>
#include <string>

#include "tests/editing/editing_util.hpp"

using namespace arfds::editing_test;

namespace {

// The names in `static const luaL_Reg <table>[] = {{"name", fn}, ...}`.
std::set<std::string> registered(const std::string& source, const std::string& table) {
  const auto at = source.find("luaL_Reg " + table + "[]");
  REQUIRE(at != std::string::npos);
  const auto end = source.find("{nullptr, nullptr}", at);
  REQUIRE(end != std::string::npos);
  const std::string body = source.substr(at, end - at);
  std::set<std::string> names;
  static const std::regex entry(R"re(\{"([A-Za-z_][A-Za-z0-9_]*)",\s*[A-Za-z_][A-Za-z0-9_]*\})re");
  for (std::sregex_iterator it(body.begin(), body.end(), entry), e; it != e; ++it) names.insert((*it)[1]);
  return names;
}

// The functions annotated as `function <owner><sep>name(args) end`, and for each whether the
// lines before it carry a description and a ---@param per argument.
struct Annotated {
  std::set<std::string> names;
  std::set<std::string> undocumented;
};
Annotated annotated(const std::string& text, const std::string& owner, char sep) {
  Annotated a;
  const std::regex fn("^function " + owner + "\\" + std::string(1, sep) + R"(([A-Za-z_][A-Za-z0-9_]*)\(([^)]*)\) end$)");
  std::size_t pos = 0;
  std::string doc;  // the --- lines since the last function
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    const std::string line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    std::smatch m;
    if (line.rfind("---", 0) == 0) {
      doc += line + "\n";
    } else if (std::regex_match(line, m, fn)) {
      const std::string name = m[1], args = m[2];
      a.names.insert(name);
      bool ok = !doc.empty() && doc.rfind("---@", 0) != 0;  // starts with a description
      std::regex arg(R"([A-Za-z_][A-Za-z0-9_]*)");
      for (std::sregex_iterator it(args.begin(), args.end(), arg), e; it != e; ++it)
        ok = ok && (doc.find("---@param " + it->str() + " ") != std::string::npos ||
                    doc.find("---@param " + it->str() + "? ") != std::string::npos);
      if (!ok) a.undocumented.insert(name);
      doc.clear();
    } else {
      doc.clear();
    }
  }
  return a;
}

}  // namespace

TEST_CASE("scenarios/arfds.d.lua annotates every registered scenario API function", "[lua][annotations]") {
  const std::string source = read_file(src("engine/host/lua_scenario.cpp"));
  const std::string ann = read_file(src("scenarios/arfds.d.lua"));
  REQUIRE(!source.empty());
  REQUIRE(!ann.empty());
  const struct {
    const char* table;
    const char* owner;
    char sep;
  } groups[] = {{"api", "arfds", '.'}, {"model_methods", "Model", ':'}, {"run_methods", "Run", ':'}};
  std::size_t total = 0;
  for (const auto& g : groups) {
    INFO(g.table);
    const auto reg = registered(source, g.table);
    const auto a = annotated(ann, g.owner, g.sep);
    CHECK(reg.size() >= 3);
    CHECK(a.names == reg);  // none missing, none extra
    INFO(Catch::Detail::stringify(a.undocumented));
    CHECK(a.undocumented.empty());
    total += reg.size();
  }
  CHECK(total >= 26);
  // The fields set on the arfds table besides functions.
  if (source.find("lua_setfield(L, -2, \"version\");") != std::string::npos)
    CHECK(ann.find("---@field version string") != std::string::npos);
}

TEST_CASE("the annotation check notices a missing annotation", "[lua][annotations]") {
  const std::string source = read_file(src("engine/host/lua_scenario.cpp"));
  std::string ann = read_file(src("scenarios/arfds.d.lua"));
  const auto at = ann.find("function Run:hold() end");
  REQUIRE(at != std::string::npos);
  ann.erase(at, std::string("function Run:hold() end").size());
  CHECK(annotated(ann, "Run", ':').names != registered(source, "run_methods"));
  // A parameter without its ---@param line is reported.
  std::string ann2 = read_file(src("scenarios/arfds.d.lua"));
  const auto p = ann2.find("---@param t_max number s\n");
  REQUIRE(p != std::string::npos);
  ann2.erase(p, std::string("---@param t_max number s\n").size());
  CHECK(annotated(ann2, "Run", ':').undocumented.count("go") == 1);
}
