// Every checkData static case of every NASA DAVE-ML file in reference/daveml: the model,
// read by daveml::Model and run through the `daveml` block in a diagram, gives each
// check output within the file's tolerance (1e-9 relative where the file gives none).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "daveml/model.hpp"
#include "daveml_test_util.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;

namespace {
bool within(double got, double want, const std::optional<double>& tol) {
  if (tol) return std::fabs(got - want) <= *tol;
  return std::fabs(got - want) <= 1e-9 * std::max(1.0, std::fabs(want));
}
}  // namespace

TEST_CASE("every checkData case of every reference file, model evaluated directly", "[daveml][checkdata]") {
  int files = 0, cases = 0, outputs = 0;
  for (const auto& file : test::dml_files()) {
    const auto m = daveml::Model::load(file);
    ++files;
    std::vector<double> v(m.scratch_size());
    for (const auto& cc : m.checks()) {
      ++cases;
      m.reset(v.data());
      for (const auto& s : cc.inputs) v[s.var] = s.value;
      m.evaluate(v.data());
      for (const auto& s : cc.outputs) {
        ++outputs;
        INFO(file << " case '" << cc.name << "' output " << m.variables()[s.var].name << " = " << v[s.var]
                  << ", expected " << s.value);
        CHECK(within(v[s.var], s.value, s.tol));
      }
    }
  }
  CHECK(files == 15);
  // The F-16 aero (16 cases) and propulsion (9 cases) files carry the check cases.
  CHECK(cases == 25);
  CHECK(outputs > 100);
}

TEST_CASE("checkData through the daveml block in a diagram", "[daveml][checkdata]") {
  for (const auto& file : test::dml_files()) {
    const auto m = daveml::Model::load(file);
    if (m.checks().empty()) continue;
    std::string ins, conn;
    for (const auto v : m.inputs()) {
      const auto& id = m.variables()[v].id;
      ins += (ins.empty() ? "" : ", ") + id;
      conn += (conn.empty() ? "" : ", ") + id + ": " + id;
    }
    const auto d = Diagram::load_string("diagram: t\ninputs: [" + ins + "]\nblocks:\n  - {name: m, type: daveml, params: {file: \"" +
                                        file + "\"}, inputs: {" + conn + "}}\n");
    for (const auto& cc : m.checks()) {
      Simulation s(d);
      for (const auto& in : cc.inputs) s.set_input(*d->find_signal(m.variables()[in.var].id), in.value);
      s.evaluate();
      for (const auto& o : cc.outputs) {
        const double got = s.signal("m." + m.variables()[o.var].id);
        INFO(file << " case '" << cc.name << "' output " << m.variables()[o.var].id << " = " << got);
        CHECK(within(got, o.value, o.tol));
      }
    }
  }
}
