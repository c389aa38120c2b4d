// The DAVE-ML reader on small hand-written files: every MathML operator against the C++
// expression it means, the file's extrapolation and limits on a gridded table, the
// messages for unsupported constructs (element and line), and no allocation per evaluation.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "../common/alloc_counter.hpp"
#include "daveml/model.hpp"
#include "daveml_test_util.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;
using daveml::Model;

namespace {
std::string file(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n"
         "<fileHeader name=\"t\"/>\n"
         "<variableDef name=\"x\" varID=\"x\" units=\"nd\"><isInput/></variableDef>\n"
         "<variableDef name=\"y\" varID=\"y\" units=\"nd\"><isInput/></variableDef>\n" +
         body + "</DAVEfunc>\n";
}
std::string calc(const std::string& mathml) {
  return "<variableDef name=\"out\" varID=\"out\" units=\"nd\"><calculation><math xmlns=\"http://www.w3.org/1998/Math/MathML\">" +
         mathml + "</math></calculation><isOutput/></variableDef>\n";
}
double eval(const std::string& mathml, double x, double y) {
  const Model m = Model::parse(file(calc(mathml)), "t.dml");
  std::vector<double> v(m.scratch_size());
  m.reset(v.data());
  v[*m.find("x")] = x;
  v[*m.find("y")] = y;
  m.evaluate(v.data());
  return v[*m.find("out")];
}
std::string ap(const std::string& op, const std::string& args) { return "<apply><" + op + "/>" + args + "</apply>"; }
const std::string X = "<ci>x</ci>", Y = "<ci>y</ci>";
}  // namespace

TEST_CASE("MathML operators mean what MathML says", "[daveml]") {
  const double x = 0.7, y = -1.3;
  CHECK(eval(ap("plus", X + Y + "<cn>2</cn>"), x, y) == x + y + 2);
  CHECK(eval(ap("minus", X + Y), x, y) == x - y);
  CHECK(eval(ap("minus", X), x, y) == -x);
  CHECK(eval(ap("times", X + Y + X), x, y) == x * y * x);
  CHECK(eval(ap("divide", X + Y), x, y) == x / y);
  CHECK(eval(ap("power", X + "<cn>3</cn>"), x, y) == std::pow(x, 3.0));
  CHECK(eval(ap("abs", Y), x, y) == std::fabs(y));
  CHECK(eval(ap("min", X + Y + "<cn>-5</cn>"), x, y) == -5);
  CHECK(eval(ap("max", X + Y), x, y) == x);
  CHECK(eval(ap("sin", X), x, y) == std::sin(x));
  CHECK(eval(ap("cos", X), x, y) == std::cos(x));
  CHECK(eval(ap("tan", X), x, y) == std::tan(x));
  CHECK(eval(ap("arctan", X), x, y) == std::atan(x));
  CHECK(eval(ap("root", X), x, y) == std::sqrt(x));
  CHECK(eval(ap("sqrt", X), x, y) == std::sqrt(x));
  CHECK(eval(ap("exp", Y), x, y) == std::exp(y));
  CHECK(eval(ap("ln", X), x, y) == std::log(x));
  CHECK(eval(ap("log", X), x, y) == std::log10(x));
  CHECK(eval("<apply><csymbol definitionURL=\"http://daveml.org/function_spaces.html#atan2\">atan2</csymbol>" + X + Y +
                 "</apply>",
             x, y) == std::atan2(x, y));
  CHECK(eval(ap("lt", X + Y), x, y) == 0);
  CHECK(eval(ap("gt", X + Y), x, y) == 1);
  CHECK(eval(ap("leq", X + X), x, y) == 1);
  CHECK(eval(ap("geq", Y + X), x, y) == 0);
  CHECK(eval(ap("eq", X + X), x, y) == 1);
  CHECK(eval(ap("neq", X + X), x, y) == 0);
  CHECK(eval(ap("and", ap("gt", X + Y) + ap("lt", Y + X)), x, y) == 1);
  CHECK(eval(ap("or", ap("lt", X + Y) + ap("gt", Y + X)), x, y) == 0);
  CHECK(eval(ap("not", ap("lt", X + Y)), x, y) == 1);
  CHECK(eval("<pi/>", x, y) == M_PI);
  CHECK(eval("<cn type=\"e-notation\">1.5<sep/>3</cn>", x, y) == 1500.0);
  // piecewise: the first true piece, else otherwise; nested inside an expression.
  const std::string pw = "<piecewise><piece>" + X + ap("lt", X + "<cn>0</cn>") + "</piece><piece><cn>10</cn>" +
                         ap("lt", X + "<cn>1</cn>") + "</piece><otherwise>" + Y + "</otherwise></piecewise>";
  for (double xv : {-2.0, 0.5, 3.0}) {
    const double want = xv < 0 ? xv : xv < 1 ? 10.0 : y;
    CHECK(eval(ap("plus", "<apply>" + pw + "</apply><cn>1</cn>"), xv, y) == want + 1);
  }
  // No otherwise and no true piece: undefined in MathML, NaN here.
  CHECK(std::isnan(eval("<piecewise><piece>" + X + ap("lt", X + "<cn>0</cn>") + "</piece></piecewise>", 1.0, y)));
}

TEST_CASE("gridded tables: linear interpolation, the file's extrapolation and limits", "[daveml]") {
  // z = 2 a + 3 b on a 3 x 2 grid; a's axis extrapolates both ways, b's neither, and a is
  // limited to [-10, 3] by the independentVarRef.
  const std::string body = R"X(
<variableDef name="z" varID="z" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="A"><bpVals>0, 1, 2</bpVals></breakpointDef>
<breakpointDef bpID="B"><bpVals>0, 10</bpVals></breakpointDef>
<griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="A"/><bpRef bpID="B"/></breakpointRefs>
<dataTable> 0, 30, <!-- a = 0 --> 2, 32, 4, 34 </dataTable></griddedTableDef>
<function name="zf"><independentVarRef varID="x" min="-10" max="3" extrapolate="both"/>
<independentVarRef varID="y" extrapolate="neither"/><dependentVarRef varID="z"/>
<functionDefn><griddedTableRef gtID="T"/></functionDefn></function>
)X";
  const Model m = Model::parse(file(body), "t.dml");
  std::vector<double> v(m.scratch_size());
  auto z = [&](double a, double b) {
    m.reset(v.data());
    v[*m.find("x")] = a;
    v[*m.find("y")] = b;
    m.evaluate(v.data());
    return v[*m.find("z")];
  };
  CHECK(z(0.5, 5) == Approx(2 * 0.5 + 3 * 5).epsilon(1e-15));
  CHECK(z(1.5, 2.5) == Approx(2 * 1.5 + 3 * 2.5).epsilon(1e-15));
  CHECK(z(-1, 5) == Approx(-2 + 15).epsilon(1e-15));     // extrapolated below
  CHECK(z(2.5, 5) == Approx(5 + 15).epsilon(1e-15));     // extrapolated above
  CHECK(z(7, 5) == Approx(2 * 3 + 15).epsilon(1e-15));   // limited at max = 3
  CHECK(z(-20, 5) == Approx(-20 + 15).epsilon(1e-15));   // limited at min = -10
  CHECK(z(1, 50) == Approx(2 + 30).epsilon(1e-15));      // b clamped at 10
  CHECK(z(1, -5) == Approx(2).epsilon(1e-15));           // b clamped at 0
}

TEST_CASE("a constant initialValue written as arithmetic, as orbital_sphere_inertia.dml does", "[daveml]") {
  const Model m = Model::load(test::daveml_dir() + "/orbital_sphere_inertia.dml");
  std::vector<double> v(m.scratch_size());
  m.reset(v.data());
  m.evaluate(v.data());
  CHECK(v[*m.find("XIXX")] == Approx(0.4 * M_PI).epsilon(1e-15));
}

TEST_CASE("unsupported or wrong constructs name the element and its line", "[daveml][errors]") {
  auto msg = [](const std::string& xml) -> std::string {
    try {
      Model::parse(xml, "bad.dml");
    } catch (const LoadError& e) {
      return e.what();
    }
    return "no error";
  };
  // Line 6 is the body's first line (the header takes five).
  CHECK_THAT(msg(file("<ungriddedTableDef utID=\"u\"/>\n")), Catch::Contains("bad.dml:6:") && Catch::Contains("<ungriddedTableDef>") &&
                                                                  Catch::Contains("no dataPoint"));
  CHECK_THAT(msg(file(calc(ap("factorial", X)))), Catch::Contains("bad.dml:6:") && Catch::Contains("<factorial>"));
  CHECK_THAT(msg(file("\n" + calc("<ci>nobody</ci>"))), Catch::Contains("bad.dml:7:") && Catch::Contains("nobody"));
  CHECK_THAT(msg(file(calc(ap("divide", X)))), Catch::Contains("takes 2 arguments"));
  CHECK_THAT(msg(file("<breakpointDef bpID=\"A\"><bpVals>0, 2, 1</bpVals></breakpointDef>\n")),
             Catch::Contains("bad.dml:6:") && Catch::Contains("increase strictly"));
  CHECK_THAT(msg(file(R"X(<variableDef name="z" varID="z"/>
<breakpointDef bpID="A"><bpVals>0, 1</bpVals></breakpointDef>
<function name="f"><independentVarRef varID="x" interpolate="quadraticSpline"/><dependentVarRef varID="z"/>
<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="A"/></breakpointRefs><dataTable>1 2</dataTable></griddedTableDef></functionDefn></function>
)X")),
             Catch::Contains("bad.dml:8:") && Catch::Contains("<independentVarRef>") && Catch::Contains("quadraticSpline"));
  CHECK_THAT(msg(file(R"X(<variableDef name="z" varID="z"/>
<breakpointDef bpID="A"><bpVals>0, 1</bpVals></breakpointDef>
<griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="A"/></breakpointRefs><dataTable>1 2 3</dataTable></griddedTableDef>
)X")),
             Catch::Contains("bad.dml:8:") && Catch::Contains("3 values") && Catch::Contains("grid of 2"));
  CHECK_THAT(msg(file("<variableDef name=\"a\" varID=\"a\"><calculation><math>" + ap("plus", "<ci>b</ci>") +
                      "</math></calculation></variableDef>\n<variableDef name=\"b\" varID=\"b\"><calculation><math>" +
                      ap("plus", "<ci>a</ci>") + "</math></calculation></variableDef>\n")),
             Catch::Contains("depends on itself"));
  CHECK_THAT(msg("<DAVEfunc><variableDef"), Catch::Contains("bad.dml:1:") && Catch::Contains("XML"));
  CHECK_THAT(msg(file("<variableDef name=\"q\" varID=\"q\" initialValue=\"1e400\"/>\n")), Catch::Contains("not a finite number"));
  CHECK_THAT(msg(file(calc("<cn type=\"e-notation\">1<sep/></cn>"))), Catch::Contains("bad.dml:6:") && Catch::Contains("e-notation"));
  CHECK_THROWS_AS(Model::load("/nonexistent/x.dml"), LoadError);
}

TEST_CASE("evaluating the F-16 aero model allocates nothing", "[daveml][alloc]") {
  if (!test::kAllocCounting) {
    WARN("SKIPPED: allocation counting is off under AddressSanitizer");
    return;
  }
  const Model m = Model::load(test::daveml_dir() + "/F16_aero.dml");
  std::vector<double> v(m.scratch_size());
  m.reset(v.data());
  test::g_allocs = 0;
  test::g_counting = true;
  for (int i = 0; i < 100; ++i) {
    v[*m.find("alpha")] = -10 + 0.5 * i;
    m.evaluate(v.data());
  }
  test::g_counting = false;
  CHECK(test::g_allocs.load() == 0);
}

TEST_CASE("the daveml block allocates nothing per step", "[daveml][alloc]") {
  if (!test::kAllocCounting) {
    WARN("SKIPPED: allocation counting is off under AddressSanitizer");
    return;
  }
  const auto d = Diagram::load_string("diagram: t\nblocks:\n  - {name: a, type: sine, params: {amplitude: 20, frequency: 0.3}}\n"
                                      "  - {name: v, type: constant, params: {value: 300}}\n"
                                      "  - {name: m, type: daveml, params: {file: \"" + test::daveml_dir() +
                                      "/F16_aero.dml\"}, inputs: {alpha: a, beta: a, vt: v}}\n");
  Simulation sim(d);
  sim.start();
  sim.step();
  test::g_allocs = 0;
  test::g_counting = true;
  for (int i = 0; i < 200; ++i) sim.step();
  test::g_counting = false;
  CHECK(test::g_allocs.load() == 0);
  CHECK(std::isfinite(sim.signal("m.cx")));
}
