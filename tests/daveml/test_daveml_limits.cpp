// The DAVE-ML reader and importer on the edges of their input (docs/hardening.md): nesting
// that recursed until the stack ran out, long dependency chains, names the importer makes
// up, what the loaders would refuse, breakpoints spanning more than a double holds, a
// variable defined twice, duplicate table IDs, &#0;, and ungridded points far outside the
// hull. Each case was a crash, a hang, a wrong result with exit 0, or a file arfds then
// refused to load.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "daveml/export_yaml.hpp"
#include "daveml/model.hpp"
#include "engine/kernel/error.hpp"

using namespace arfds;
using daveml::Model;

namespace {
const std::string kHead =
    "<?xml version=\"1.0\"?>\n<DAVEfunc>\n<fileHeader name=\"t\"/>\n"
    "<variableDef name=\"x\" varID=\"x\" initialValue=\"2\"><isInput/></variableDef>\n";

std::string message(const std::string& xml) {
  try {
    Model::parse(xml, "edge.dml");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

double output(const Model& m, const char* out, double x, double z = 0.0) {
  std::vector<double> v(m.scratch_size());
  m.reset(v.data());
  v[*m.find("x")] = x;
  if (const auto id = m.find("z")) v[*id] = z;
  m.evaluate(v.data());
  return v[*m.find(out)];
}

// y = -(-(...-(x)...)), `n` unary minuses: (-1)^n x.
std::string nested_minus(int n) {
  std::string e;
  for (int i = 0; i < n; ++i) e += "<apply><minus/>";
  e += "<ci>x</ci>";
  for (int i = 0; i < n; ++i) e += "</apply>";
  return kHead + "<variableDef name=\"y\" varID=\"y\"><calculation><math>" + e +
         "</math></calculation><isOutput/></variableDef>\n</DAVEfunc>\n";
}

// v0 = x + 1, v_i = v_(i-1) + 1, y = v_(n-1): y = x + n. `reversed` defines the chain
// from its end, so the reader meets each variable before what it reads.
std::string chain(int n, bool reversed) {
  std::string s = kHead;
  auto def = [&](int i) {
    const std::string prev = i == 0 ? "x" : "v" + std::to_string(i - 1);
    s += "<variableDef name=\"v" + std::to_string(i) + "\" varID=\"v" + std::to_string(i) +
         "\"><calculation><math><apply><plus/><ci>" + prev + "</ci><cn>1</cn></apply></math></calculation></variableDef>\n";
  };
  if (reversed)
    for (int i = n - 1; i >= 0; --i) def(i);
  else
    for (int i = 0; i < n; ++i) def(i);
  s += "<variableDef name=\"y\" varID=\"y\"><calculation><math><ci>v" + std::to_string(n - 1) +
       "</ci></math></calculation><isOutput/></variableDef>\n</DAVEfunc>\n";
  return s;
}

std::string table_1d(const std::string& bps, const std::string& data) {
  return kHead + "<variableDef name=\"y\" varID=\"y\"><isOutput/></variableDef>\n<breakpointDef bpID=\"B\"><bpVals>" + bps +
         "</bpVals></breakpointDef>\n<function name=\"f\"><independentVarRef varID=\"x\"/><dependentVarRef varID=\"y\"/>"
         "<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID=\"B\"/></breakpointRefs><dataTable>" +
         data + "</dataTable></griddedTableDef></functionDefn></function>\n</DAVEfunc>\n";
}
}  // namespace

TEST_CASE("DAVE-ML: nesting is bounded, with the element and its line; what fits evaluates", "[daveml][limits]") {
  // 150 levels fit, and evaluate to (-1)^150 x; 1,000 levels overflowed the stack under
  // ASan (30,000 in Release) and are refused.
  CHECK(output(Model::parse(nested_minus(150), "edge.dml"), "y", 3.5) == 3.5);
  CHECK(output(Model::parse(nested_minus(151), "edge.dml"), "y", 3.5) == -3.5);
  CHECK_THAT(message(nested_minus(1000)), Catch::Contains("edge.dml:5:") && Catch::Contains("MathML nested deeper than 200 levels"));
  CHECK_THAT(message(nested_minus(100000)), Catch::Contains("MathML nested deeper than 200 levels"));
  // initialValue arithmetic: ((((1)))) at 150 levels is 1; 10,000 parentheses or 500,000
  // signs are refused.
  auto init = [](const std::string& v) {
    return kHead + "<variableDef name=\"c\" varID=\"c\" initialValue=\"" + v + "\"/>\n</DAVEfunc>\n";
  };
  {
    const Model m = Model::parse(init(std::string(150, '(') + "1" + std::string(150, ')')), "edge.dml");
    std::vector<double> v(m.scratch_size());
    m.reset(v.data());
    CHECK(v[*m.find("c")] == 1.0);
  }
  CHECK_THAT(message(init(std::string(10000, '(') + "1" + std::string(10000, ')'))),
             Catch::Contains("edge.dml:5:") && Catch::Contains("nested deeper than 200 levels"));
  CHECK_THAT(message(init(std::string(500000, '-') + "1")), Catch::Contains("nested deeper than 200 levels"));
}

TEST_CASE("DAVE-ML: a chain of 100,000 calculations is ordered without recursion", "[daveml][limits]") {
  // Ordering recursed once a link: 30,000 overflowed the stack under ASan.
  for (const bool reversed : {false, true}) {
    const Model m = Model::parse(chain(100000, reversed), "edge.dml");
    CHECK(output(m, "y", 0.25) == 100000.25);
  }
  // A cycle is still found, and named.
  const std::string cyc = kHead +
                          "<variableDef name=\"a\" varID=\"a\"><calculation><math><ci>b</ci></math></calculation></variableDef>\n"
                          "<variableDef name=\"b\" varID=\"b\"><calculation><math><ci>a</ci></math></calculation></variableDef>\n"
                          "</DAVEfunc>\n";
  CHECK_THAT(message(cyc), Catch::Contains("depends on itself"));
}

TEST_CASE("DAVE-ML import: each expression reads its whole-word varIDs; what arfds would refuse is not written",
          "[daveml][limits][import]") {
  // y = v1 + v10 - x: inputs v1, v10 and x, not v100 (a prefix of nothing here) or v0.
  const std::string xml = kHead + "<variableDef name=\"v0\" varID=\"v0\" initialValue=\"1\"/>\n"
                                  "<variableDef name=\"v1\" varID=\"v1\" initialValue=\"2\"/>\n"
                                  "<variableDef name=\"v10\" varID=\"v10\" initialValue=\"3\"/>\n"
                                  "<variableDef name=\"v100\" varID=\"v100\" initialValue=\"4\"/>\n"
                                  "<variableDef name=\"y\" varID=\"y\"><calculation><math><apply><minus/><apply><plus/>"
                                  "<ci>v1</ci><ci>v10</ci></apply><ci>x</ci></apply></math></calculation><isOutput/></variableDef>\n"
                                  "</DAVEfunc>\n";
  const auto files = daveml::to_yaml(Model::parse(xml, "reads.dml"), "out");
  REQUIRE(!files.empty());
  const std::string& y = files.front().text;
  const auto line = y.substr(y.find("{name: y,"));
  CHECK_THAT(line, Catch::Contains("inputs: {v1: v1, v10: v10, x: x}"));

  auto import_message = [](const std::string& text, const char* name) -> std::string {
    try {
      daveml::to_yaml(Model::parse(text, name), "out");
    } catch (const LoadError& e) {
      return e.what();
    }
    return "no error";
  };
  // 40,000 calculations: a YAML over the 2 MiB diagram limit (each line is some 90 bytes).
  CHECK_THAT(import_message(chain(40000, false), "big.dml"), Catch::Contains("over the diagrams' limit of 2097152"));
  // A varID that is an expression constant, or a name the importer makes up.
  CHECK_THAT(import_message(kHead + "<variableDef name=\"p\" varID=\"_pi\" initialValue=\"1\"/>\n</DAVEfunc>\n", "pi.dml"),
             Catch::Contains("pi.dml:5:") && Catch::Contains("expression language's constants"));
  const std::string clash =
      "<?xml version=\"1.0\"?>\n<DAVEfunc>\n"
      "<variableDef name=\"x\" varID=\"x\" initialValue=\"1\" minValue=\"0\" maxValue=\"5\"><isInput/></variableDef>\n"
      "<variableDef name=\"c\" varID=\"x__limit\" initialValue=\"3\"/>\n</DAVEfunc>\n";
  CHECK_THAT(import_message(clash, "clash.dml"), Catch::Contains("'x__limit' this import makes is also a varID"));
}

TEST_CASE("DAVE-ML import: an odd file name makes a loadable diagram; a blocked target renames nothing",
          "[daveml][limits][import]") {
  const auto dir = std::filesystem::temp_directory_path() / "arfds_daveml_limits";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto src = dir / "a: b#c.dml";
  std::ofstream(src) << table_1d("0 1", "10 20");
  const auto written = daveml::write_yaml(Model::load(src.string()), dir / "out");
  CHECK(written.filename() == "a__b_c.yaml");
  std::ifstream in(written);
  std::string first;
  std::getline(in, first);
  std::getline(in, first);
  std::getline(in, first);
  std::getline(in, first);
  CHECK(first == "diagram: a__b_c");
  CHECK(std::filesystem::exists(dir / "out" / "a__b_c_y.csv"));
  // A folder where a table's CSV goes: nothing renamed into place (the YAML of this import
  // beside the tables of an earlier one), and the message says why.
  std::filesystem::create_directories(dir / "blocked" / "a__b_c_y.csv" / "sub");
  try {
    daveml::write_yaml(Model::load(src.string()), dir / "blocked");
    FAIL("no error");
  } catch (const LoadError& e) {
    CHECK_THAT(e.what(), Catch::Contains("a__b_c_y.csv") && Catch::Contains("something other than a file is there"));
  }
  CHECK_FALSE(std::filesystem::exists(dir / "blocked" / "a__b_c.yaml"));
  CHECK_FALSE(std::filesystem::exists(dir / "blocked" / "a__b_c.yaml.tmp"));
}

TEST_CASE("DAVE-ML: breakpoints past a double's span, duplicate IDs, a variable defined twice, &#0;", "[daveml][limits]") {
  // -1e308 .. 1e308: hi - lo is inf and y(0) came out 0, not 0.5.
  CHECK_THAT(message(table_1d("-1e308 1e308", "0 1")), Catch::Contains("span more than a double holds"));
  CHECK(output(Model::parse(table_1d("-1e307 1e307", "0 1"), "edge.dml"), "y", 0.0) == 0.5);
  const std::string two_bp = kHead + "<breakpointDef bpID=\"B\"><bpVals>0 1</bpVals></breakpointDef>\n"
                                     "<breakpointDef bpID=\"B\"><bpVals>0 2</bpVals></breakpointDef>\n</DAVEfunc>\n";
  CHECK_THAT(message(two_bp), Catch::Contains("edge.dml:6:") && Catch::Contains("bpID 'B' is defined twice"));
  const std::string two_gt =
      kHead + "<breakpointDef bpID=\"B\"><bpVals>0 1</bpVals></breakpointDef>\n"
              "<griddedTableDef gtID=\"T\"><breakpointRefs><bpRef bpID=\"B\"/></breakpointRefs><dataTable>1 2</dataTable></griddedTableDef>\n"
              "<griddedTableDef gtID=\"T\"><breakpointRefs><bpRef bpID=\"B\"/></breakpointRefs><dataTable>3 4</dataTable></griddedTableDef>\n"
              "</DAVEfunc>\n";
  CHECK_THAT(message(two_gt), Catch::Contains("edge.dml:7:") && Catch::Contains("gtID 'T' is defined twice"));
  // A function, then a calculation of the same variable: the block took the calculation and
  // the import the table. Refused, as the other order already was.
  const std::string twice =
      kHead + "<breakpointDef bpID=\"B\"><bpVals>0 1</bpVals></breakpointDef>\n"
              "<function name=\"f\"><independentVarRef varID=\"x\"/><dependentVarRef varID=\"y\"/><functionDefn>"
              "<griddedTableDef><breakpointRefs><bpRef bpID=\"B\"/></breakpointRefs><dataTable>1 2</dataTable></griddedTableDef>"
              "</functionDefn></function>\n"
              "<variableDef name=\"y\" varID=\"y\"><calculation><math><apply><times/><ci>x</ci><cn>100</cn></apply></math>"
              "</calculation><isOutput/></variableDef>\n</DAVEfunc>\n";
  CHECK_THAT(message(twice), Catch::Contains("edge.dml:7:") && Catch::Contains("'y' is already defined by a function"));
  // &#0; ended the text at the NUL: 20&#0;55 was read as 20, and 3 values passed for 2.
  CHECK_THAT(message(table_1d("0 1", "10 20&#0;55")), Catch::Contains("edge.dml:7:") && Catch::Contains("NUL"));
  CHECK_THAT(message(table_1d("0 1", "10 20&#x000;55")), Catch::Contains("NUL"));
  CHECK(output(Model::parse(table_1d("0 1", "10 20&#32;"), "edge.dml"), "y", 0.5) == 15.0);  // a space is fine
}

TEST_CASE("DAVE-ML ungridded: a point far outside the hull takes the nearest hull value", "[daveml][limits][tables]") {
  // The unit square with 1, 2, 3, 4 at its corners. From (X, 1) for large X the nearest hull
  // point is the corner (1, 1), value 4; from (X, 0) it is (1, 0), value 2. At X = 1e160 the
  // squared distances overflowed and the value was NaN.
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<DAVEfunc>\n"
      "<variableDef name=\"x\" varID=\"x\"><isInput/></variableDef>\n"
      "<variableDef name=\"z\" varID=\"z\"><isInput/></variableDef>\n"
      "<variableDef name=\"y\" varID=\"y\"><isOutput/></variableDef>\n"
      "<ungriddedTableDef utID=\"U\"><dataPoint>0 0 1</dataPoint><dataPoint>1 0 2</dataPoint>"
      "<dataPoint>0 1 3</dataPoint><dataPoint>1 1 4</dataPoint></ungriddedTableDef>\n"
      "<function name=\"f\"><independentVarRef varID=\"x\"/><independentVarRef varID=\"z\"/><dependentVarRef varID=\"y\"/>"
      "<functionDefn><ungriddedTableRef utID=\"U\"/></functionDefn></function>\n</DAVEfunc>\n";
  const Model m = Model::parse(xml, "hull.dml");
  for (const double X : {10.0, 1e10, 1e160, 1e300}) {
    INFO("X = " << X);
    CHECK(output(m, "y", X, 1.0) == 4.0);
    CHECK(output(m, "y", X, 0.0) == 2.0);
    CHECK(output(m, "y", -X, 1.0) == 3.0);
    CHECK(output(m, "y", 0.5, -X) == Approx(1.5));  // below the bottom edge's middle
  }
  CHECK(output(m, "y", INFINITY, 1.0) == 4.0);  // an infinite coordinate is taken as 1e300
  // Past 1e300 the point is brought to 1e300 along its direction: (1e308, 1) is then
  // (1e300, 1e-8), by the right edge's lower end.
  CHECK(output(m, "y", 1e308, 1.0) == Approx(2.0).margin(1e-7));
  CHECK(output(m, "y", 0.5, 0.5) == Approx(2.5));  // inside: the bilinear-looking plane's value
}
