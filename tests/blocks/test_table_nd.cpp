// TableND against hand interpolation and the orbiter-aero CSV files; its hinted
// search against the plain one, and TableGroup against each table's own eval.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "blocks/table_nd.hpp"
#include "engine/kernel/error.hpp"

using arfds::TableND;
using Catch::Detail::Approx;

namespace {
std::string aero(const std::string& n) {
  return std::string(ARFDS_SHARED_DIR) + "/reference/orbiter-aero/" + n + ".csv";
}
std::string write_tmp(const std::string& name, const std::string& text) {
  std::string p = std::string("/tmp/arfds_test_blocks_") + name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST_CASE("TableND 1-D interpolates linearly and clamps", "[table]") {
  auto t = TableND::from_grid({"x"}, {{0.0, 1.0, 3.0}}, {10.0, 20.0, 0.0});
  double x = 0.5;
  CHECK(t.eval(&x) == Approx(15.0));
  x = 2.0;  // halfway between 20 and 0
  CHECK(t.eval(&x) == Approx(10.0));
  x = -5.0;
  CHECK(t.eval(&x) == 10.0);
  x = 99.0;
  CHECK(t.eval(&x) == 0.0);
  x = 1.0;
  CHECK(t.eval(&x) == 20.0);
  std::uint64_t n = 0;
  x = -1;
  t.eval_counted(&x, n);
  x = 0.0;  // on the end breakpoint: not out of range
  t.eval_counted(&x, n);
  x = 3.5;
  t.eval_counted(&x, n);
  CHECK(n == 2);
  x = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(t.eval(&x)));
}

TEST_CASE("TableND 2-D bilinear against hand calculation", "[table]") {
  // f(x,y) on x in {0,2}, y in {0,10,20}; rows x-major (last axis fastest).
  auto t = TableND::from_grid({"x", "y"}, {{0.0, 2.0}, {0.0, 10.0, 20.0}},
                              {1.0, 2.0, 4.0,    // x=0
                               3.0, 6.0, 8.0});  // x=2
  double p[2] = {0.5, 15.0};
  // x frac 0.25, y in [10,20] frac 0.5: at x=0: 3, at x=2: 7 -> 3 + 0.25*4 = 4
  CHECK(t.eval(p) == Approx(4.0));
  double q[2] = {3.0, -1.0};  // clamped to (2, 0)
  CHECK(t.eval(q) == 3.0);
  // A bilinear function is reproduced exactly: f = 1 + 2x + 0.1y + 0.05xy
  std::vector<double> v;
  std::vector<double> xs{-1, 0, 2.5, 4}, ys{0, 1, 3, 7, 8};
  for (double xx : xs)
    for (double yy : ys) v.push_back(1 + 2 * xx + 0.1 * yy + 0.05 * xx * yy);
  auto b = TableND::from_grid({}, {xs, ys}, v);
  for (double xx = -1; xx <= 4; xx += 0.37)
    for (double yy = 0; yy <= 8; yy += 0.53) {
      double pt[2] = {xx, yy};
      CHECK(b.eval(pt) == Approx(1 + 2 * xx + 0.1 * yy + 0.05 * xx * yy).epsilon(1e-12));
    }
}

TEST_CASE("TableND 3-D and 4-D reproduce a multilinear function exactly", "[table]") {
  auto f = [](const double* x) {
    return 0.5 + x[0] - 2 * x[1] + 0.25 * x[2] + 0.1 * x[0] * x[1] * x[2] - 0.3 * x[1] * x[3] +
           x[3];
  };
  std::vector<std::vector<double>> bp{{0, 1, 2}, {-1, 0.5, 3}, {0, 4}, {1, 2, 5, 6}};
  std::vector<double> v;
  double g[4];
  for (double a : bp[0])
    for (double b : bp[1])
      for (double c : bp[2])
        for (double d : bp[3]) {
          g[0] = a; g[1] = b; g[2] = c; g[3] = d;
          v.push_back(f(g));
        }
  auto t = TableND::from_grid({}, bp, v);
  for (double a = 0; a <= 2; a += 0.3)
    for (double b = -1; b <= 3; b += 0.7)
      for (double c = 0; c <= 4; c += 1.1)
        for (double d = 1; d <= 6; d += 0.9) {
          double pt[4] = {a, b, c, d};
          CHECK(t.eval(pt) == Approx(f(pt)).margin(1e-12));
        }
  // 3-D clamping at a corner
  auto t3 = TableND::from_grid({}, {{0, 1}, {0, 1}, {0, 1}}, {0, 1, 2, 3, 4, 5, 6, 7});
  double hi[3] = {9, 9, 9}, mid[3] = {0.5, 0.5, 0.5}, c[3] = {1, 0, 1};
  CHECK(t3.eval(hi) == 7.0);
  CHECK(t3.eval(mid) == Approx(3.5));
  CHECK(t3.eval(c) == 5.0);  // index 1*4 + 0*2 + 1
}

TEST_CASE("TableND rejects bad grids", "[table]") {
  CHECK_THROWS_AS(TableND::from_grid({}, {{0, 0}}, {1, 2}), std::invalid_argument);
  CHECK_THROWS_AS(TableND::from_grid({}, {{0, 1}}, {1, 2, 3}), std::invalid_argument);
  CHECK_THROWS_AS(TableND::from_grid({}, {}, {}), std::invalid_argument);
}

TEST_CASE("TableND loads orbiter CL.csv and matches its rows", "[table][csv]") {
  auto t = TableND::load_csv(aero("CL"));
  REQUIRE(t.dims() == 2);
  CHECK(t.axis_names()[0] == "mach");
  CHECK(t.axis_names()[1] == "alpha_deg");
  CHECK(t.axis("alpha_deg") == 1);
  CHECK_THROWS(t.axis("beta"));
  CHECK(t.name() == "CL");
  // Independent re-read of the file: every row is a grid point and evaluates to its value.
  std::ifstream in(aero("CL"));
  std::string line;
  int rows = 0;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) { header = true; continue; }
    double m, a, v;
    REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf", &m, &a, &v) == 3);
    double p[2] = {m, a};
    CHECK(t.eval(p) == v);
    ++rows;
  }
  CHECK(rows == static_cast<int>(t.values().size()));
  // First rows of CL.csv: mach 1.1, alpha -10 -> -0.64225, alpha -5 -> -0.35685.
  double p[2] = {1.1, -7.5};
  CHECK(t.eval(p) == Approx((-0.64225 + -0.35685) / 2));
  double below[2] = {0.5, -20};  // clamped to the first cell
  std::uint64_t n = 0;
  CHECK(t.eval_counted(below, n) == -0.64225);
  CHECK(n == 1);
}

TEST_CASE("TableND loads every orbiter aero table (3-D ones too)", "[table][csv]") {
  const char* names[] = {"CD", "CDBF", "CDE", "CDSB", "CHB", "CHBF", "CHEL", "CHER", "CHQ",
                         "CHR", "CHSB", "CL", "CLB", "CLBF", "CLBSB", "CLDA", "CLDR", "CLE",
                         "CLP", "CLR", "CLSB", "CM", "CMBF", "CME", "CMQ", "CMSB", "CNB",
                         "CNBSB", "CNDA", "CNDR", "CNP", "CNR", "CYB", "CYBSB", "CYDA", "CYDR"};
  for (const char* n : names) {
    INFO(n);
    auto t = TableND::load_csv(aero(n));
    CHECK(t.dims() >= 2);
    CHECK(t.axis_names()[0] == "mach");
  }
  auto cle = TableND::load_csv(aero("CLE"));
  REQUIRE(cle.dims() == 3);
  CHECK(cle.axis_names()[2] == "de_deg");
  // Grid point from the file's first rows: mach 1.1, alpha -10, de -40 -> -0.398; de -35 -> -0.377
  double p[3] = {1.1, -10, -37.5};
  CHECK(cle.eval(p) == Approx((-0.398 + -0.377) / 2));
  // CLE is zero at de = 0 (README: "zero at 0 deg") at any mach/alpha inside the grid.
  double z[3] = {7.3, 21.7, 0.0};
  CHECK(cle.eval(z) == Approx(0.0).margin(1e-15));
}

TEST_CASE("TableND CSV errors name file and line", "[table][csv]") {
  auto bad_num = write_tmp("bad_num.csv", "# c\nx,value\n0,1\n1,abc\n");
  try {
    TableND::load_csv(bad_num);
    FAIL("no throw");
  } catch (const arfds::LoadError& e) {
    CHECK(e.where().line == 4);
    CHECK(std::string(e.what()).find("bad_num.csv:4") != std::string::npos);
  }
  auto missing = write_tmp("missing.csv", "x,y,value\n0,0,1\n0,1,2\n1,0,3\n");
  CHECK_THROWS_WITH(TableND::load_csv(missing), Catch::Contains("incomplete grid"));
  auto order = write_tmp("order.csv", "x,y,value\n0,0,1\n1,0,3\n0,1,2\n1,1,4\n");
  CHECK_THROWS_WITH(TableND::load_csv(order), Catch::Contains("order.csv:3"));
  auto nohdr = write_tmp("nohdr.csv", "x,y\n0,0\n");
  CHECK_THROWS_WITH(TableND::load_csv(nohdr), Catch::Contains("value"));
  CHECK_THROWS_AS(TableND::load_csv("/nonexistent/file.csv"), arfds::LoadError);
  auto ok = write_tmp("ok.csv", "# name: T\nx,y,value\n0,0,1\n0,1,2\n1,0,3\n1,1,4\n");
  auto t = TableND::load_csv(ok);
  double p[2] = {0.5, 0.5};
  CHECK(t.eval(p) == Approx(2.5));
}

TEST_CASE("TableND::eval_counted_excess gives eval's value and the largest excess per axis", "[table]") {
  const auto t = TableND::from_grid({"a", "b"}, {{0.0, 1.0, 3.0}, {-2.0, 2.0}}, {1, 2, 3, 4, 5, 6});
  double below[2] = {0, 0}, above[2] = {0, 0};
  std::uint64_t n = 0;
  // Inside, on an edge, then outside on each side of each axis.
  const double pts[][2] = {{0.5, 0.0}, {3.0, -2.0}, {-0.5, 1.0}, {4.0, 5.0}, {-2.0, -2.5}, {3.5, 2.0}};
  for (const auto& p : pts) CHECK(t.eval_counted_excess(p, n, below, above) == t.eval(p));
  CHECK(n == 4);  // the last four lie outside
  CHECK(below[0] == 2.0);   // 0 - (-2)
  CHECK(above[0] == 1.0);   // 4 - 3
  CHECK(below[1] == 0.5);   // -2 - (-2.5)
  CHECK(above[1] == 3.0);   // 5 - 2
  // A one-breakpoint axis: every other value is outside.
  const auto one = TableND::from_grid({"k"}, {{7.0}}, {42.0});
  double b1 = 0, a1 = 0;
  std::uint64_t m = 0;
  const double x1 = 7.0, x2 = 9.5, x3 = 6.0;
  CHECK(one.eval_counted_excess(&x1, m, &b1, &a1) == 42.0);
  CHECK(one.eval_counted_excess(&x2, m, &b1, &a1) == 42.0);
  CHECK(one.eval_counted_excess(&x3, m, &b1, &a1) == 42.0);
  CHECK(m == 2);
  CHECK(a1 == 2.5);
  CHECK(b1 == 1.0);
}

TEST_CASE("TableND::load_csv refuses a file over the input size limit before reading it", "[table][csv]") {
  // A sparse file one byte over the 64 MiB limit shared with the diagram loader.
  const std::string p = write_tmp("huge.csv", "x,value\n0,1\n");
  std::filesystem::resize_file(p, arfds::kMaxInputFileBytes + 1);
  CHECK(arfds::kMaxInputFileBytes == std::uintmax_t{64} << 20);
  CHECK_THROWS_WITH(TableND::load_csv(p), Catch::Contains("huge.csv") && Catch::Contains("the limit is 67108864"));
  std::filesystem::resize_file(p, 12);  // the same file within the limit loads
  CHECK(TableND::load_csv(p).values().size() == 1);
  std::filesystem::remove(p);
}

namespace {
// Bit patterns: locate_hinted and TableGroup promise the reference's bits (the
// sign of a zero, a NaN), not merely equal values.
std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
struct Lcg {  // reproducible, no <random> distribution differences between libraries
  std::uint64_t s;
  double uniform(double lo, double hi) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(s >> 11) / 9007199254740992.0;
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(uniform(0.0, 1.0) * n) % n; }
};
// Strictly increasing breakpoints, n of them, some of them 0.0.
std::vector<double> breakpoints(Lcg& r, std::size_t n) {
  std::vector<double> b;
  double x = r.uniform(-3.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double whole = std::round(x);
    b.push_back(r.below(4) == 0 && (b.empty() || whole > b.back()) ? whole : x);
    x = b.back() + r.uniform(0.1, 2.0);
  }
  return b;
}
}  // namespace

TEST_CASE("TableND::locate_hinted gives locate's segment, fraction and clamp bit for bit", "[table]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Lcg r{7};
  std::size_t hint_right = 0;
  for (std::size_t n : {1, 2, 3, 5, 13, 19}) {
    for (int set = 0; set < 20; ++set) {
      std::vector<double> b = breakpoints(r, n);
      // A breakpoint +0.0 met by x = -0.0: first (locate's frac is +0.0), or interior.
      if (set < 2 && set < static_cast<int>(n)) {
        const double z = b[set];
        for (double& p : b) p -= z;
        b[set] = 0.0;
      }
      // Adversarial values: every breakpoint, its neighbours one ulp away, signed
      // zeros, both infinities, NaN, far outside; then a slow walk and random jumps.
      std::vector<double> xs;
      for (double p : b)
        for (double x : {p, std::nextafter(p, -inf), std::nextafter(p, inf), -p})
          xs.push_back(x);
      for (double x : {0.0, -0.0, inf, -inf, nan, -nan, b.front() - 100.0, b.back() + 100.0})
        xs.push_back(x);
      double w = b.front() - 1.0;
      while (w < b.back() + 1.0) xs.push_back(w += r.uniform(0.0, 0.3));
      for (int j = 0; j < 200; ++j)
        xs.push_back(r.below(10) == 0 ? b[r.below(n)] : r.uniform(b.front() - 2.0, b.back() + 2.0));
      std::uint32_t hint = 0;
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const double x = xs[i];
        if (i % 17 == 0) hint = static_cast<std::uint32_t>(r.below(n + 3));  // any hint is safe
        if (i % 29 == 0) hint = 0xFFFFFFFFu;
        const std::uint32_t before = hint;
        TableND::AxisPoint want{}, got{};
        const bool cw = TableND::locate(b, x, want);
        const bool cg = TableND::locate_hinted(b.data(), b.size(), x, hint, got);
        INFO("n " << n << " x " << x << " hint " << before);
        REQUIRE(cg == cw);
        REQUIRE(got.index == want.index);
        REQUIRE(bits(got.frac) == bits(want.frac));
        REQUIRE(hint == want.index);  // the next hint
        hint_right += before == want.index;
      }
    }
  }
  CHECK(hint_right > 5000);  // so the two-comparison path was taken, and checked, often
}

TEST_CASE("TableGroup evaluates every table of a grid as its own eval does, bit for bit", "[table]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Lcg r{11};
  int groups = 0;
  for (std::size_t dims : {2, 3})
    for (std::size_t count : {1, 2, 3, 6})
      for (int shape = 0; shape < 4; ++shape) {
        // shape 1: one breakpoint on axis 0; 2: on the last axis; 3: on axis 1.
        std::vector<std::vector<double>> bp;
        for (std::size_t a = 0; a < dims; ++a) {
          const bool one = (shape == 1 && a == 0) || (shape == 2 && a == dims - 1) ||
                           (shape == 3 && a == 1);
          bp.push_back(breakpoints(r, one ? 1 : 2 + r.below(6)));
        }
        std::size_t points = 1;
        for (const auto& b : bp) points *= b.size();
        std::vector<TableND> tables;
        for (std::size_t k = 0; k < count; ++k) {
          std::vector<double> v;
          for (std::size_t i = 0; i < points; ++i)
            v.push_back(r.below(8) == 0 ? -0.0 : r.uniform(-5.0, 5.0));
          tables.push_back(TableND::from_grid({}, bp, v));
        }
        std::vector<const TableND*> ptrs;
        for (const auto& t : tables) ptrs.push_back(&t);
        // The caller's axis numbers need not be 0, 1, 2.
        std::vector<std::uint32_t> ids{4, 1, 6};
        ids.resize(dims);
        const arfds::TableGroup g = arfds::TableGroup::build(ptrs, ids);
        REQUIRE(g.size() == count);
        REQUIRE(g.lanes() == (dims == 2 ? (count + 1) / 2 * 2 : count));
        ++groups;
        for (int trial = 0; trial < 300; ++trial) {
          double x[3];
          std::uint32_t index[8] = {};
          double frac[8] = {};
          for (std::size_t a = 0; a < dims; ++a) {
            const auto& b = bp[a];
            const int kind = static_cast<int>(r.below(6));
            x[a] = kind == 0   ? b[r.below(b.size())]                         // on a breakpoint
                   : kind == 1 ? (r.below(2) ? b.front() - 1.5 : b.back() + 1.5)  // outside
                   : kind == 2 && trial % 50 == 0 ? nan
                               : r.uniform(b.front(), b.back());
            TableND::AxisPoint at{};
            TableND::locate(b, x[a], at);
            index[ids[a]] = static_cast<std::uint32_t>(at.index);
            frac[ids[a]] = at.frac;
          }
          double out[8];
          g.eval_located(index, frac, out);
          // The scattered form, as the aero data base uses it: lane l to dst[slot[l]].
          double dst[16];
          std::uint32_t slot[8];
          for (std::size_t l = 0; l < g.lanes(); ++l) slot[l] = static_cast<std::uint32_t>(15 - 2 * l);
          g.eval_located(index, frac, dst, slot);
          for (std::size_t l = 0; l < g.lanes(); ++l) {
            const double want = tables[std::min(l, count - 1)].eval(x);  // padding: the last
            INFO("dims " << dims << " count " << count << " shape " << shape << " lane " << l);
            REQUIRE(bits(out[l]) == bits(want));
            REQUIRE(bits(dst[slot[l]]) == bits(want));
          }
        }
      }
  CHECK(groups == 32);
  // Tables on different grids, or of other dimensions, are refused.
  const auto a = TableND::from_grid({}, {{0, 1}, {0, 1}}, {1, 2, 3, 4});
  const auto b = TableND::from_grid({}, {{0, 2}, {0, 1}}, {1, 2, 3, 4});
  const auto c = TableND::from_grid({}, {{0, 1}}, {1, 2});
  CHECK_THROWS_AS(arfds::TableGroup::build({&a, &b}, {0, 1}), std::invalid_argument);
  CHECK_THROWS_AS(arfds::TableGroup::build({&c}, {0}), std::invalid_argument);
  CHECK_THROWS_AS(arfds::TableGroup::build({&a}, {0}), std::invalid_argument);
  CHECK_THROWS_AS(arfds::TableGroup::build({}, {0, 1}), std::invalid_argument);
}
