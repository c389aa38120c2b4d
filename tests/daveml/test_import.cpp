// `arfds import daveml`: the diagram and CSV tables it writes, loaded back by the engine,
// reproduce every checkData case of the NASA files (the same tolerances as the model).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "daveml/export_yaml.hpp"
#include "daveml/model.hpp"
#include "daveml_test_util.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;
namespace fs = std::filesystem;

namespace {
fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("arfds_test_daveml_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST_CASE("imported YAML + CSV reproduce every checkData case", "[daveml][import]") {
  const fs::path dir = scratch_dir("import");
  int checked = 0;
  for (const auto& file : test::dml_files()) {
    const auto m = daveml::Model::load(file);
    const fs::path yaml = daveml::write_yaml(m, dir);
    INFO(file);
    const auto d = Diagram::load(yaml);  // every file must load, checkData or not
    for (const auto& cc : m.checks()) {
      Simulation s(d);
      for (const auto& in : cc.inputs) s.set_input(*d->find_signal(m.variables()[in.var].id), in.value);
      s.evaluate();
      for (const auto& o : cc.outputs) {
        const auto& var = m.variables()[o.var];
        const double got = s.signal(var.id);
        const double tol = o.tol ? *o.tol : 1e-9 * std::max(1.0, std::fabs(o.value));
        INFO("case '" << cc.name << "' " << var.id << " = " << got << ", expected " << o.value);
        CHECK(std::fabs(got - o.value) <= tol);
        ++checked;
      }
    }
  }
  CHECK(checked > 100);
  fs::remove_all(dir);
}

TEST_CASE("arfds import daveml from the command line", "[daveml][import]") {
  const fs::path dir = scratch_dir("cli");
  const std::string cmd = std::string(ARFDS_BINARY) + " import daveml " + test::daveml_dir() + "/F16_prop.dml --out " +
                          dir.string() + " > " + (dir.string() + ".log") + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  CHECK(fs::exists(dir / "F16_prop.yaml"));
  CHECK(fs::exists(dir / "F16_prop_T_IDLE.csv"));
  // A table the lookup block reads back is the file's: Mach 0.6, 30000 ft idle thrust 350 lb.
  std::ifstream f(dir / "F16_prop_T_IDLE.csv");
  std::stringstream ss;
  ss << f.rdbuf();
  CHECK(ss.str().find("\n0.6,30000,350\n") != std::string::npos);
  // Bad input: a non-zero exit, the message names the file, no output written.
  const fs::path bad = dir / "bad.dml";
  std::ofstream(bad) << "<DAVEfunc>\n<ungriddedTableDef utID=\"x\"/>\n</DAVEfunc>\n";
  const std::string cmd2 = std::string(ARFDS_BINARY) + " import daveml " + bad.string() + " --out " + (dir / "out").string() +
                           " > " + (dir.string() + ".log") + " 2>&1";
  CHECK(std::system(cmd2.c_str()) != 0);
  std::ifstream lf(dir.string() + ".log");
  std::stringstream ls;
  ls << lf.rdbuf();
  CHECK_THAT(ls.str(), Catch::Contains("bad.dml:2:") && Catch::Contains("ungriddedTableDef"));
  CHECK(!fs::exists(dir / "out"));
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
}

TEST_CASE("imported YAML keeps minValue / maxValue; ungridded and non-linear tables are refused", "[daveml][import]") {
  const std::string head =
      "<?xml version=\"1.0\"?>\n<DAVEfunc>\n<fileHeader name=\"t\"/>\n"
      "<variableDef name=\"x\" varID=\"x\" units=\"nd\" minValue=\"-1\" maxValue=\"2\"><isInput/></variableDef>\n"
      "<variableDef name=\"y\" varID=\"y\" units=\"nd\"><isInput/></variableDef>\n";
  const std::string xml = head +
      "<variableDef name=\"z\" varID=\"z\" units=\"nd\" maxValue=\"5\"><calculation><math><apply><plus/><ci>x</ci><ci>y</ci>"
      "</apply></math></calculation><isOutput/></variableDef>\n"
      "<variableDef name=\"w\" varID=\"w\" units=\"nd\" maxValue=\"15\"><isOutput/></variableDef>\n"
      "<breakpointDef bpID=\"Y\"><bpVals>0 10</bpVals></breakpointDef>\n"
      "<function name=\"f\"><independentVarRef varID=\"y\"/><dependentVarRef varID=\"w\"/><functionDefn><griddedTableDef>"
      "<breakpointRefs><bpRef bpID=\"Y\"/></breakpointRefs><dataTable>0 20</dataTable></griddedTableDef></functionDefn></function>\n"
      "<variableDef name=\"v\" varID=\"v\" units=\"nd\"><calculation><math><apply><times/><cn>3</cn><ci>x</ci>"
      "</apply></math></calculation><isOutput/></variableDef>\n</DAVEfunc>\n";
  const auto m = daveml::Model::parse(xml, "limits.dml");
  const fs::path dir = scratch_dir("limits");
  const auto d = Diagram::load(daveml::write_yaml(m, dir));
  std::vector<double> s(m.scratch_size());
  m.reset(s.data());
  for (const auto& xy : {std::pair{1.0, 2.0}, {10.0, 1.0}, {-10.0, 1.0}, {1.0, 9.0}, {0.5, -3.0}}) {
    Simulation sim(d);
    sim.set_input(*d->find_signal("x"), xy.first);
    sim.set_input(*d->find_signal("y"), xy.second);
    sim.evaluate();
    s[*m.find("x")] = xy.first;
    s[*m.find("y")] = xy.second;
    m.evaluate(s.data());
    INFO("x = " << xy.first << ", y = " << xy.second);
    for (const char* out : {"z", "w", "v"}) CHECK(sim.signal(out) == Approx(s[*m.find(out)]).epsilon(1e-14));
  }
  CHECK(m.variables()[*m.find("v")].min == -INFINITY);
  fs::remove_all(dir);
  // What the lookup block cannot read is refused, naming the variable.
  auto refused = [&](const std::string& body) -> std::string {
    try {
      daveml::to_yaml(daveml::Model::parse(head + body + "</DAVEfunc>\n", "t.dml"), dir);
    } catch (const LoadError& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK_THAT(refused("<variableDef name=\"u\" varID=\"u\"/>\n<ungriddedTableDef utID=\"U\"><dataPoint>0 1</dataPoint>"
                     "<dataPoint>1 2</dataPoint></ungriddedTableDef>\n<function name=\"g\"><independentVarRef varID=\"y\"/>"
                     "<dependentVarRef varID=\"u\"/><functionDefn><ungriddedTableRef utID=\"U\"/></functionDefn></function>\n"),
             Catch::Contains("t.dml:6:") && Catch::Contains("'u'") && Catch::Contains("ungridded"));
  CHECK_THAT(refused("<variableDef name=\"u\" varID=\"u\"/>\n<breakpointDef bpID=\"Y\"><bpVals>0 10</bpVals></breakpointDef>\n"
                     "<function name=\"g\"><independentVarRef varID=\"y\" interpolate=\"floor\"/><dependentVarRef varID=\"u\"/>"
                     "<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID=\"Y\"/></breakpointRefs><dataTable>0 20</dataTable>"
                     "</griddedTableDef></functionDefn></function>\n"),
             Catch::Contains("t.dml:6:") && Catch::Contains("'u'") && Catch::Contains("linearly"));
}
