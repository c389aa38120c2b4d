// DAVE-ML tables beyond linear gridded ones, on small hand-written files with values worked
// out by hand: the discrete interpolations (DAVE-ML 2.0.2 section 6.3), the natural cubic
// spline, ungridded tables (linear on the Delaunay triangulation, held at the hull), and the
// minValue / maxValue limits of variables.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "daveml/model.hpp"
#include "engine/kernel/error.hpp"

using namespace arfds;
using daveml::Model;

namespace {
const char* kHead =
    "<?xml version=\"1.0\"?>\n<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n<fileHeader name=\"t\"/>\n"
    "<variableDef name=\"x\" varID=\"x\" units=\"nd\"><isInput/></variableDef>\n"
    "<variableDef name=\"y\" varID=\"y\" units=\"nd\"><isInput/></variableDef>\n"
    "<variableDef name=\"z\" varID=\"z\" units=\"nd\"><isOutput/></variableDef>\n";

// A 1-D gridded table z(x) on the standard's example breakpoints [1, 3, 4, 6, 7.5].
std::string table_1d(const std::string& attrs, const std::string& values = "10, 30, 20, 60, 0") {
  return std::string(kHead) + "<breakpointDef bpID=\"X\"><bpVals>1, 3, 4, 6, 7.5</bpVals></breakpointDef>\n" +
         "<function name=\"f\"><independentVarRef varID=\"x\" " + attrs + "/><dependentVarRef varID=\"z\"/>\n" +
         "<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID=\"X\"/></breakpointRefs>"
         "<dataTable>" + values + "</dataTable></griddedTableDef></functionDefn></function>\n</DAVEfunc>\n";
}

struct Eval {
  Model m;
  std::vector<double> s;
  explicit Eval(const std::string& xml) : m(Model::parse(xml, "t.dml")), s(m.scratch_size()) { m.reset(s.data()); }
  double operator()(double x, double y = 0.0) {
    s[*m.find("x")] = x;
    s[*m.find("y")] = y;
    m.evaluate(s.data());
    return s[*m.find("z")];
  }
};

std::string message(const std::string& xml) {
  try {
    Model::parse(xml, "bad.dml");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("interpolate=discrete, floor, ceiling: the breakpoints' values as DAVE-ML defines them", "[daveml][tables]") {
  Eval d(table_1d("interpolate=\"discrete\""));  // nearest breakpoint, a midpoint rounded up
  CHECK(d(1.99) == 10);
  CHECK(d(2.0) == 30);  // midway between 1 and 3
  CHECK(d(3.49) == 30);
  CHECK(d(3.5) == 20);
  CHECK(d(5.0) == 60);
  CHECK(d(6.74) == 60);
  CHECK(d(6.75) == 0);
  CHECK(d(-100) == 10);  // outside: the end values (extrapolate has no meaning here)
  CHECK(d(100) == 0);
  Eval f(table_1d("interpolate=\"floor\" extrapolate=\"both\""));  // holds the last breakpoint passed
  CHECK(f(1.0) == 10);
  CHECK(f(2.999) == 10);
  CHECK(f(3.0) == 30);
  CHECK(f(5.9) == 20);
  CHECK(f(7.4) == 60);
  CHECK(f(7.5) == 0);
  CHECK(f(0.0) == 10);
  Eval c(table_1d("interpolate=\"ceiling\""));  // takes the next breakpoint's value once one is passed
  CHECK(c(1.0) == 10);
  CHECK(c(1.001) == 30);
  CHECK(c(3.0) == 30);
  CHECK(c(3.001) == 20);
  CHECK(c(6.5) == 0);
  CHECK(c(0.0) == 10);
  CHECK(std::isnan(c(std::nan(""))));
  Eval l(table_1d("interpolate=\"linear\""));
  CHECK(l(2.0) == Approx(20).epsilon(1e-15));
}

TEST_CASE("interpolate per axis: floor in one input, linear in the other", "[daveml][tables]") {
  // z(x, y) = 10 x + y on x in {0, 1, 2}, y in {0, 10}: floor along x, linear along y.
  const std::string xml = std::string(kHead) +
                          "<breakpointDef bpID=\"X\"><bpVals>0 1 2</bpVals></breakpointDef>\n"
                          "<breakpointDef bpID=\"Y\"><bpVals>0 10</bpVals></breakpointDef>\n"
                          "<function name=\"f\"><independentVarRef varID=\"x\" interpolate=\"floor\"/>"
                          "<independentVarRef varID=\"y\"/><dependentVarRef varID=\"z\"/>\n"
                          "<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID=\"X\"/><bpRef bpID=\"Y\"/></breakpointRefs>"
                          "<dataTable>0 10  10 20  20 30</dataTable></griddedTableDef></functionDefn></function>\n</DAVEfunc>\n";
  Eval e(xml);
  CHECK(e(0.7, 2.5) == Approx(0 + 2.5).epsilon(1e-15));
  CHECK(e(1.2, 7.0) == Approx(10 + 7.0).epsilon(1e-15));
  CHECK(e(2.0, 10.0) == Approx(30).epsilon(1e-15));
}

TEST_CASE("interpolate=cubicSpline: the natural cubic spline", "[daveml][tables]") {
  // Through (0, 0), (1, 1), (2, 0) the natural spline is 1.5 x - 0.5 x^3 on [0, 1] (by hand:
  // M0 = M2 = 0, (2/3) M1 = -2), symmetric about x = 1.
  const std::string three = std::string(kHead) + "<breakpointDef bpID=\"X\"><bpVals>0 1 2</bpVals></breakpointDef>\n" +
                            "<function name=\"f\"><independentVarRef varID=\"x\" interpolate=\"cubicSpline\"/>"
                            "<dependentVarRef varID=\"z\"/>\n<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID=\"X\"/>"
                            "</breakpointRefs><dataTable>0 1 0</dataTable></griddedTableDef></functionDefn></function>\n</DAVEfunc>\n";
  Eval s(three);
  for (double x : {0.0, 0.25, 0.5, 0.9, 1.0}) CHECK(s(x) == Approx(1.5 * x - 0.5 * x * x * x).margin(1e-15));
  CHECK(s(1.5) == Approx(s(0.5)).epsilon(1e-15));
  CHECK(s(-1.0) == 0.0);  // held at the ends (extrapolate neither)
  CHECK(s(3.0) == 0.0);
  // A straight line through uneven breakpoints is its own natural spline.
  Eval line(table_1d("interpolate=\"cubicSpline\"", "3, 7, 9, 13, 16"));
  for (double x : {1.0, 2.2, 3.0, 3.7, 5.5, 7.5}) CHECK(line(x) == Approx(2 * x + 1).epsilon(1e-13));
  // The spline through the example data: slope and curvature continuous at the inner
  // breakpoints, no curvature at the ends.
  Eval sp(table_1d("interpolate=\"cubicSpline\""));
  const double h = 1e-4;
  for (double b : {3.0, 4.0, 6.0}) {
    const double left = (3 * sp(b) - 4 * sp(b - h) + sp(b - 2 * h)) / (2 * h);  // second-order one-sided
    const double right = (-3 * sp(b) + 4 * sp(b + h) - sp(b + 2 * h)) / (2 * h);
    CHECK(left == Approx(right).margin(1e-4));
    CHECK(sp(b) == Approx(b == 3.0 ? 30 : b == 4.0 ? 20 : 60).margin(1e-12));
  }
  for (double b : {1.0 + 2 * h, 7.5 - 2 * h}) {
    const double curv = (sp(b + h) - 2 * sp(b) + sp(b - h)) / (h * h);
    CHECK(std::fabs(curv) < 1e-1);
  }
}

TEST_CASE("ungridded tables: linear on the Delaunay triangulation, held at the hull", "[daveml][tables]") {
  auto ungridded = [](const std::string& points, const std::string& refs) {
    return std::string(kHead) + "<ungriddedTableDef utID=\"U\">" + points + "</ungriddedTableDef>\n" +
           "<function name=\"f\">" + refs + "<dependentVarRef varID=\"z\"/><functionDefn><ungriddedTableRef utID=\"U\"/>"
           "</functionDefn></function>\n</DAVEfunc>\n";
  };
  // One input, the points out of order: straight lines between neighbours.
  Eval one(ungridded("<dataPoint>3, 30</dataPoint><dataPoint>1, 10</dataPoint><dataPoint>2, 40</dataPoint>",
                     "<independentVarRef varID=\"x\"/>"));
  CHECK(one(1.5) == Approx(25).epsilon(1e-15));
  CHECK(one(2.5) == Approx(35).epsilon(1e-15));
  CHECK(one(2.0) == 40);
  CHECK(one(0.0) == 10);
  CHECK(one(9.0) == 30);
  // Two inputs: a plane through scattered points is reproduced exactly inside their hull,
  // whatever the triangles.
  auto plane = [](double a, double b) { return 2.0 + 3.0 * a - 5.0 * b; };
  const double P[][2] = {{0, 0}, {4, 0.5}, {1, 3}, {3.5, 2.5}, {2, 1.2}, {0.3, 1.9}, {2.8, -0.4}, {1.1, 0.6}};
  std::string pts;
  for (const auto& p : P)
    pts += "<dataPoint>" + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(plane(p[0], p[1])) +
           "</dataPoint>\n";
  Eval pl(ungridded(pts, "<independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/>"));
  for (const auto& q : {std::array<double, 2>{1.0, 1.0}, {2.5, 0.3}, {3.0, 2.0}, {0.5, 1.5}, {2.0, 1.2}})
    CHECK(pl(q[0], q[1]) == Approx(plane(q[0], q[1])).margin(1e-5));  // the points are written to 6 decimals
  // Points on a regular 6 x 5 grid (every four neighbours on one circle, the degenerate case
  // of a Delaunay triangulation): the plane again, anywhere inside, no hole.
  std::string grid;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j)
      grid += "<dataPoint>" + std::to_string(0.5 * i) + " " + std::to_string(0.25 * j) + " " +
              std::to_string(plane(0.5 * i, 0.25 * j)) + "</dataPoint>";
  Eval g(ungridded(grid, "<independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/>"));
  for (int k = 0; k <= 40; ++k) {
    const double a = 2.5 * k / 40.0, b = 1.0 * ((k * 7) % 41) / 40.0;
    CHECK(g(a, b) == Approx(plane(a, b)).margin(1e-5));
  }
  // A unit square, 1 at (1, 1), 0 at the other corners, 0.5 at the centre: the triangulation
  // is the four triangles about the centre; values by hand from barycentric weights.
  const std::string sq =
      "<dataPoint>0 0 0</dataPoint><dataPoint>1 0 0</dataPoint><dataPoint>0 1 0</dataPoint>"
      "<dataPoint>1 1 1</dataPoint><dataPoint>0.5 0.5 0.5</dataPoint>";
  Eval s(ungridded(sq, "<independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/>"));
  CHECK(s(0.5, 0.25) == Approx(0.25).epsilon(1e-14));  // lower triangle: weight 0.5 on the centre
  CHECK(s(0.75, 0.5) == Approx(0.5).epsilon(1e-14));   // right triangle: 0.25 (1,1) + 0.5 centre
  CHECK(s(0.5, 0.75) == Approx(0.5).epsilon(1e-14));   // upper: the mirror of the last about x = y
  CHECK(s(0.25, 0.75) == Approx(0.25).epsilon(1e-14));  // upper: 0.5 centre, 0 on (1, 1)
  CHECK(s(2.0, 0.5) == Approx(0.5).epsilon(1e-14));    // outside: the nearest hull point, (1, 0.5)
  CHECK(s(-1.0, -1.0) == 0.0);                         // nearest: the corner (0, 0)
  CHECK(s(3.0, 3.0) == 1.0);
  CHECK(std::isnan(s(std::nan(""), 0.5)));
  // The triangles do not depend on the inputs' units: y in thousandths gives the same values.
  const std::string sq_milli =
      "<dataPoint>0 0 0</dataPoint><dataPoint>1 0 0</dataPoint><dataPoint>0 1000 0</dataPoint>"
      "<dataPoint>1 1000 1</dataPoint><dataPoint>0.5 500 0.5</dataPoint>";
  Eval m(ungridded(sq_milli, "<independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/>"));
  CHECK(m(0.5, 250) == Approx(0.25).epsilon(1e-14));
  CHECK(m(0.75, 500) == Approx(0.5).epsilon(1e-14));
  // An inline definition inside the function, with the function's input limits.
  Eval in(std::string(kHead) + "<function name=\"f\"><independentVarRef varID=\"x\" min=\"1.5\"/><dependentVarRef varID=\"z\"/>"
          "<functionDefn><ungriddedTableDef><dataPoint>1 10</dataPoint><dataPoint>2 20</dataPoint></ungriddedTableDef>"
          "</functionDefn></function>\n</DAVEfunc>\n");
  CHECK(in(1.75) == Approx(17.5).epsilon(1e-15));
  CHECK(in(0.0) == Approx(15).epsilon(1e-15));  // limited to min = 1.5

  // What is refused names the element and its line (line 7: the table's).
  const std::string two = "<independentVarRef varID=\"x\"/><independentVarRef varID=\"y\"/>";
  CHECK_THAT(message(ungridded("<dataPoint>0 0 1</dataPoint><dataPoint>0 0 2</dataPoint><dataPoint>1 1 2</dataPoint>", two)),
             Catch::Contains("bad.dml:7:") && Catch::Contains("<ungriddedTableDef>") && Catch::Contains("same coordinates"));
  CHECK_THAT(message(ungridded("<dataPoint>0 0 1</dataPoint><dataPoint>1 1 2</dataPoint><dataPoint>2 2 2</dataPoint>", two)),
             Catch::Contains("bad.dml:7:") && Catch::Contains("one line"));
  CHECK_THAT(message(ungridded("<dataPoint>0 0 1</dataPoint>\n<dataPoint>1 2</dataPoint>", two)),
             Catch::Contains("bad.dml:8:") && Catch::Contains("<dataPoint>") && Catch::Contains("2 coordinates and a value"));
  CHECK_THAT(message(ungridded("<dataPoint>-1e308 0 1</dataPoint><dataPoint>1e308 1 2</dataPoint><dataPoint>0 2 2</dataPoint>", two)),
             Catch::Contains("bad.dml:7:") && Catch::Contains("span"));
  std::string many;
  for (int i = 0; i < 4097; ++i) many += "<dataPoint>" + std::to_string(i % 64) + " " + std::to_string(i / 64) + " 0</dataPoint>";
  CHECK_THAT(message(ungridded(many, two)), Catch::Contains("bad.dml:7:") && Catch::Contains("at most 4096"));
  CHECK_THAT(message(ungridded("<dataPoint>0 0 0 1</dataPoint>", two + "<independentVarRef varID=\"z\"/>")),
             Catch::Contains("bad.dml:7:") && Catch::Contains("3 inputs"));
  CHECK_THAT(message(ungridded("<dataPoint>0 1</dataPoint>", "\n<independentVarRef varID=\"x\" extrapolate=\"both\"/>")),
             Catch::Contains("bad.dml:9:") && Catch::Contains("<independentVarRef>") && Catch::Contains("neither"));
  CHECK_THAT(message(std::string(kHead) + "<function name=\"f\"><independentVarRef varID=\"x\"/><dependentVarRef varID=\"z\"/>"
                     "<functionDefn><ungriddedTableRef utID=\"nope\"/></functionDefn></function>\n</DAVEfunc>\n"),
             Catch::Contains("bad.dml:7:") && Catch::Contains("nope"));
}

TEST_CASE("interpolation forms the reader refuses name the element and its line", "[daveml][tables]") {
  CHECK_THAT(message(table_1d("interpolate=\"quadraticSpline\"")),
             Catch::Contains("bad.dml:8:") && Catch::Contains("<independentVarRef>") && Catch::Contains("quadraticSpline"));
  CHECK_THAT(message(table_1d("interpolate=\"cubicSpline\" extrapolate=\"max\"")),
             Catch::Contains("bad.dml:8:") && Catch::Contains("cubicSpline") && Catch::Contains("extrapolate"));
  CHECK_THAT(message(table_1d("interpolate=\"bilinear\"")), Catch::Contains("bad.dml:8:") && Catch::Contains("bilinear"));
}

TEST_CASE("minValue and maxValue limit inputs and results", "[daveml][tables]") {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<DAVEfunc>\n<fileHeader name=\"t\"/>\n"
      "<variableDef name=\"x\" varID=\"x\" units=\"nd\" minValue=\"-1\" maxValue=\"2\"><isInput/></variableDef>\n"
      "<variableDef name=\"y\" varID=\"y\" units=\"nd\"><isInput/></variableDef>\n"
      "<variableDef name=\"z\" varID=\"z\" units=\"nd\" maxValue=\"5\"><calculation><math><apply><plus/><ci>x</ci><ci>y</ci>"
      "</apply></math></calculation><isOutput/></variableDef>\n</DAVEfunc>\n";
  Eval e(xml);
  CHECK(e(1.0, 1.0) == 2.0);
  CHECK(e(10.0, 1.0) == 3.0);    // x limited to 2
  CHECK(e(-10.0, 1.0) == 0.0);   // x limited to -1
  CHECK(e(1.0, 100.0) == 5.0);   // z limited to 5
  CHECK(e(1.0, -100.0) == -99.0);
  CHECK_THAT(message("<DAVEfunc>\n<variableDef name=\"a\" varID=\"a\" minValue=\"2\" maxValue=\"1\"/>\n</DAVEfunc>\n"),
             Catch::Contains("bad.dml:2:") && Catch::Contains("minValue"));
}
