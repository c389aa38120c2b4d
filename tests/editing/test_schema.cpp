// The diagram JSON Schema: `arfds schema` is the shipped schemas/diagram.schema.json; every
// shipped diagram validates with Debian's python3-jsonschema; wrong diagrams fail with a
// message naming file, line and the place in the document.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/editing/editing_util.hpp"

using namespace arfds::editing_test;
using Catch::Contains;

namespace {

const std::string kPython = "/usr/bin/python3";

std::string validate_cmd(const std::vector<std::string>& files) {
  std::string c = kPython + " " + src("tools/schema/validate.py") + " " + src("schemas/diagram.schema.json");
  for (const auto& f : files) c += " '" + f + "'";
  return c;
}

std::vector<std::string> shipped_diagrams() {
  std::vector<std::string> out;
  for (const char* dir : {"models", "scenarios"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(src(dir))) {
      if (e.path().extension() != ".yaml") continue;
      const std::string text = read_file(e.path());
      if (text.rfind("diagram:", 0) == 0 || text.find("\ndiagram:") != std::string::npos)
        out.push_back(e.path().string());
    }
  return out;
}

}  // namespace

TEST_CASE("schemas/diagram.schema.json is what arfds schema prints", "[schema]") {
  const Run r = run(std::string("'") + ARFDS_BINARY + "' schema");
  REQUIRE(r.rc == 0);
  // Regenerate with: ./build-dev/arfds schema > schemas/diagram.schema.json
  CHECK(r.out == read_file(src("schemas/diagram.schema.json")));
  CHECK_THAT(r.out, Contains("\"block_gain\"") && Contains("\"block_convolution_first_order\"") &&
                        Contains("\"parameters_from\"") && Contains("\"subsystems\""));
}

TEST_CASE("every shipped diagram validates against the schema", "[schema]") {
  const auto files = shipped_diagrams();
  REQUIRE(files.size() >= 16);
  const Run r = run(validate_cmd(files));
  INFO(r.out);
  CHECK(r.rc == 0);
  CHECK(r.out.empty());
}

TEST_CASE("wrong diagrams fail validation with a message naming the place", "[schema]") {
  TempDir t("schema");
  const std::string head = "diagram: t\ninputs: [u]\nblocks:\n";
  struct Case {
    std::string name, body, where, what;
  };
  const std::vector<Case> cases = {
      {"unknown_type.yaml", "  - {name: g, type: gian, inputs: [u], params: {k: 2}}\n", ":4:", "at blocks[0].type"},
      {"misspelt_param.yaml", "  - name: g\n    type: gain\n    inputs: [u]\n    params: {kk: 2}\n", ":7:",
       "at blocks[0].params: Additional properties are not allowed ('kk' was unexpected) (did you mean 'k' for 'kk'?)"},
      {"wrong_value_type.yaml",
       "  - name: f\n    type: convolution_first_order\n    inputs: [u]\n    params: {W: 1, nterm: two}\n", ":7:",
       "at blocks[0].params.nterm: 'two' is not of type 'integer'"},
      {"wrong_choice.yaml", "  - {name: c, type: compare, inputs: [u, u], params: {op: lq}}\n", ":4:",
       "at blocks[0].params.op: 'lq' is not one of"},
      {"missing_param.yaml", "  - {name: g, type: gain, inputs: [u]}\n", ":4:",
       "at blocks[0]: 'params' is a required property"},
      {"unknown_port.yaml", "  - name: g\n    type: gain\n    inputs: {v: u}\n    params: {k: 1}\n", ":6:",
       "at blocks[0].inputs"},
      {"unknown_key.yaml", "  - {name: g, type: gain, inputs: [u], prams: {k: 1}}\n", ":4:",
       "('prams' was unexpected) (did you mean 'params' for 'prams'?)"},
      {"bad_rate.yaml", "  - {name: g, type: gain, inputs: [u], params: {k: 1}, rate: fast}\n", ":4:",
       "at blocks[0].rate"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const auto f = t.write(c.name, head + c.body);
    const Run r = run(validate_cmd({f.string()}));
    INFO(r.out);
    CHECK(r.rc == 1);
    CHECK_THAT(r.out, Contains(f.string() + c.where) && Contains(c.what));
  }
  // A run parameter without its unit, at the top level.
  const auto p = t.write("param_unit.yaml", "diagram: t\nparameters:\n  K: {value: 1}\n");
  const Run r = run(validate_cmd({p.string()}));
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Contains("param_unit.yaml:3:") && Contains("at parameters.K: 'unit' is a required property"));
  // An unreadable file is a clear error, not a traceback.
  const Run missing = run(validate_cmd({(t.dir / "nothere.yaml").string()}));
  CHECK(missing.rc == 2);
  CHECK_THAT(missing.out, Contains("nothere.yaml: cannot read"));
}
