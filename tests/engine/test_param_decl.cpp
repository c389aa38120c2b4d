// Block parameters are declared once (the ParamDoc list of ARFDS_REGISTER_BLOCK) and read by
// name: a block that reads a name it did not declare, or a diagram that gives one, fails at
// load with a message naming the block type and the parameter; what `arfds params` reports
// for a block's parameter is what `arfds blocks` declares for its type.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <variant>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/registry.hpp"
#include "engine/kernel/yaml_util.hpp"

using namespace arfds;
using Catch::Contains;

namespace arfds::test {
namespace {

// Reads `k` (declared) and, with `extra: true`, also `kk` (not declared): a block bug.
class UndeclaredReader final : public Block {
 public:
  explicit UndeclaredReader(BlockSetup& s) : y_(s.output("y")), k_(s.param("k")) {
    if (s.flag("extra")) (void)s.param("kk");
  }
  void output(Context& c) const override { out(c, y_, param(c, k_)); }

 private:
  std::uint32_t y_, k_;
};

// Reads the run parameter `k` as a load-time constant: a block bug.
class WrongReader final : public Block {
 public:
  explicit WrongReader(BlockSetup& s) : y_(s.output("y")), k_(s.constant("k")) {}
  void output(Context& c) const override { out(c, y_, k_); }

 private:
  std::uint32_t y_;
  double k_;
};

// Declares work<double> and asks for it as work<int>: a block bug caught in checked builds.
class WrongWorkType final : public Block {
 public:
  explicit WrongWorkType(BlockSetup& s) : y_(s.output("y")) { s.work<double>(); }
  void init(Context& c, double) const override { work<int>(c) = 1; }
  void output(Context& c) const override { out(c, y_, 0.0); }

 private:
  std::uint32_t y_;
};

}  // namespace
ARFDS_REGISTER_BLOCK(UndeclaredReader, "test_undeclared_reader", "reads a parameter it does not declare",
                     (std::vector<ParamDoc>{pd::run("k", "-", "gain", 1.0), pd::boolean("extra", "read kk too", false),
                                            pd::real("never_read", "-", "declared, never read", 0.0)}),
                     {}, {"y"})
ARFDS_REGISTER_BLOCK(WrongReader, "test_wrong_reader", "reads a run parameter as a constant",
                     (std::vector<ParamDoc>{pd::run("k", "-", "gain", 1.0)}), {}, {"y"})
ARFDS_REGISTER_BLOCK(WrongWorkType, "test_wrong_work_type", "asks for its work area as another type", {}, {},
                     {"y"})
}  // namespace arfds::test

namespace {

std::string load_error(const std::string& yaml) {
  try {
    Diagram::load_string(yaml, "test.yaml");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

std::vector<std::filesystem::path> shipped_diagrams() {
  std::vector<std::filesystem::path> out;
  for (const char* dir : {"models", "scenarios"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::filesystem::path(ARFDS_SOURCE_DIR) / dir)) {
      if (e.path().extension() != ".yaml") continue;
      const YAML::Node n = YAML::LoadFile(e.path().string());
      if (n.IsMap() && n["diagram"]) out.push_back(e.path());
    }
  return out;
}

}  // namespace

TEST_CASE("a block that reads a parameter it did not declare fails at load, naming type and parameter",
          "[params]") {
  CHECK(load_error("diagram: t\nblocks:\n  - {name: b, type: test_undeclared_reader}\n") == "no error");
  const std::string m =
      load_error("diagram: t\nblocks:\n  - {name: b, type: test_undeclared_reader, params: {extra: true}}\n");
  CHECK_THAT(m, Contains("test.yaml:3:") && Contains("block type 'test_undeclared_reader'") &&
                    Contains("parameter 'kk'") && Contains("does not declare"));
  const std::string w = load_error("diagram: t\nblocks:\n  - {name: b, type: test_wrong_reader}\n");
  CHECK_THAT(w, Contains("block type 'test_wrong_reader'") && Contains("parameter 'k'") &&
                    Contains("constant()") && Contains("run parameter"));
}

TEST_CASE("a diagram that gives a parameter the type does not declare fails, with the nearest name",
          "[params]") {
  const std::string m = load_error("diagram: t\ninputs: [u]\nblocks:\n  - {name: g, type: gain, inputs: [u], params: {kk: 2}}\n");
  CHECK_THAT(m, Contains("test.yaml:4:") && Contains("block 'g'") && Contains("unknown parameter 'kk'") &&
                    Contains("did you mean 'k'?"));
  // A declared parameter of a type spelt with the wrong case is still found.
  const std::string c = load_error(
      "diagram: t\ninputs: [u]\nblocks:\n  - {name: f, type: convolution_first_order, inputs: [u], params: {w: 2}}\n");
  CHECK_THAT(c, Contains("unknown parameter 'w'") && Contains("did you mean 'W'?"));
  // Nothing near: no suggestion, the list of parameters.
  const std::string n = load_error("diagram: t\ninputs: [u]\nblocks:\n  - {name: g, type: gain, inputs: [u], params: {zeta: 2}}\n");
  CHECK_THAT(n, Contains("unknown parameter 'zeta'") && Contains("(parameters: k)"));
  CHECK_THAT(n, !Contains("did you mean"));
  // Declared, but not read by this configuration of the block.
  const std::string u =
      load_error("diagram: t\nblocks:\n  - {name: b, type: test_undeclared_reader, params: {never_read: 1}}\n");
  CHECK_THAT(u, Contains("parameter 'never_read' is not used"));
}

TEST_CASE("a declared parameter's value is checked against its declared type", "[params]") {
  const auto with = [](const std::string& p) {
    return load_error("diagram: t\ninputs: [u]\nblocks:\n  - {name: f, type: convolution_first_order, inputs: [u], params: {W: 1" +
                      p + "}}\n");
  };
  CHECK(with("") == "no error");
  CHECK(with(", nterm: 2") == "no error");
  CHECK_THAT(with(", nterm: 1.5"), Contains("'nterm' must be a whole number"));
  CHECK(with(", derivative_output: true") == "no error");
  CHECK(with(", derivative_output: 1") == "no error");
  CHECK_THAT(with(", derivative_output: 2"), Contains("'derivative_output' must be true or false"));
  CHECK_THAT(load_error("diagram: t\ninputs: [a, b]\nblocks:\n  - {name: c, type: compare, inputs: [a, b], params: {op: lq}}\n"),
             Contains("'op' must be one of lt, le, gt, ge, eq, ne, not 'lq'"));
}

TEST_CASE("every registered declaration is well formed", "[params]") {
  for (const auto& [type, info] : BlockRegistry::instance().all()) {
    INFO(type);
    std::set<std::string> names;
    for (const ParamDoc& p : info.params) {
      INFO(p.name);
      CHECK(names.insert(p.name).second);  // declared once
      CHECK(is_identifier(p.name));
      CHECK(!p.meaning.empty());
      CHECK(!p.unit.empty());
      CHECK((!p.default_value || p.default_from.empty()));
      CHECK((!p.run_parameter || p.type == ParamType::Real));
      if (p.default_value) {
        const std::size_t want = p.type == ParamType::Real      ? 0
                                 : p.type == ParamType::Integer ? 1
                                 : p.type == ParamType::Boolean ? 2
                                 : p.type == ParamType::Text    ? 3
                                                                : 4;
        CHECK(p.type != ParamType::Structured);
        CHECK(p.default_value->index() == want);
      }
      if (!p.choices.empty()) {
        CHECK(p.type == ParamType::Text);
        if (p.default_value)
          CHECK(std::find(p.choices.begin(), p.choices.end(), std::get<std::string>(*p.default_value)) !=
                p.choices.end());
      }
    }
  }
}

TEST_CASE("arfds params reports each block parameter as the type declares it (no drift)", "[params]") {
  const auto files = shipped_diagrams();
  REQUIRE(files.size() >= 10);
  std::size_t checked = 0;
  for (const auto& f : files) {
    INFO(f.string());
    const auto d = Diagram::load(f);
    for (const auto& b : d->blocks()) {
      const BlockTypeInfo* info = BlockRegistry::instance().find(b->type());
      REQUIRE(info);
      for (const ParamDoc& p : info->params) {
        if (!p.run_parameter) continue;
        const auto id = d->params().find(b->path() + "." + p.name);
        if (!id) continue;  // given as a named run parameter, or not read in this configuration
        const ParamInfo& pi = d->params().info(*id);
        CHECK(pi.unit == p.unit);
        CHECK(pi.meaning == p.meaning);
        ++checked;
      }
    }
  }
  CHECK(checked > 300);
}

TEST_CASE("a type name registered twice is reported at first use, not during static initialisation",
          "[params]") {
  BlockRegistry r;
  BlockTypeInfo a{"twice", "first", {}, {}, {"y"}, nullptr};
  BlockTypeInfo b{"twice", "second", {}, {}, {"y"}, nullptr};
  r.add(a);
  CHECK(r.find("twice"));
  CHECK_NOTHROW(r.add(b));  // registration itself never throws
  CHECK_THROWS_WITH(r.find("twice"), Contains("block type registered twice: 'twice'"));
  CHECK_THROWS_WITH(r.all(), Contains("'twice'"));
}

TEST_CASE("work<T>() asks for the declared type (checked builds)", "[params]") {
  const auto d = Diagram::load_string("diagram: t\nblocks:\n  - {name: w, type: test_wrong_work_type}\n", "test.yaml");
#if !defined(NDEBUG) || defined(ARFDS_CHECKED_CASTS)
  Context c;
  c.work.resize(64);
  CHECK_THROWS_WITH(d->blocks()[0]->init(c, 0.1), Contains("work area") && Contains("declared"));
#else
  SUCCEED("Release build without ARFDS_CHECKED_CASTS: the check is compiled out");
#endif
}
