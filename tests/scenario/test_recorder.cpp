// The recorder: the listing's record schedule, CSV with units, atomic files.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "engine/host/recorder.hpp"
#include "json_read.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;

TEST_CASE("record schedule follows listing 006113-006124", "[recorder]") {
  // CNGRATE = 1 s, OFTEN = 2 s, h = 0.04 s: every step up to t = 1 s (steps
  // 0..25, 26 rows), then t = 2, 4, 6 s only (AMOD(T+.0025, OFTEN) <= .005).
  const RecordSchedule s{1.0, 2.0};
  const double h = 0.04;
  std::vector<double> due;
  for (int n = 0; n <= 175; ++n)  // t up to 7 s
    if (s.due(n * h, h)) due.push_back(n * h);
  REQUIRE(due.size() == 26 + 3);
  CHECK(due[25] == Approx(1.0));
  CHECK(due[26] == Approx(2.0));
  CHECK(due[27] == Approx(4.0));
  CHECK(due[28] == Approx(6.0));
  // OFTEN <= 0: every step.
  CHECK(RecordSchedule{0.0, 0.0}.due(123.44, h));
}

TEST_CASE("an output file appears only when committed", "[recorder]") {
  Workspace w;
  const auto f = w.dir / "x.csv";
  {
    AtomicFile a(f);
    a.write("half");
    CHECK_FALSE(std::filesystem::exists(f));
  }  // destroyed without commit
  CHECK_FALSE(std::filesystem::exists(f));
  CHECK_FALSE(std::filesystem::exists(w.dir / "x.csv.partial"));
  AtomicFile b(f);
  b.write("whole\n");
  b.commit();
  CHECK(slurp(f) == "whole\n");
  CHECK_FALSE(std::filesystem::exists(w.dir / "x.csv.partial"));
  // A commit that cannot rename (a folder is in the way) says why; the removal of the
  // partial file after it used to overwrite the reason with "Success".
  const auto blocked = w.dir / "y.csv";
  AtomicFile c(blocked);
  c.write("lost\n");
  std::filesystem::create_directories(blocked / "sub");  // in the way after the file was opened
  CHECK_THROWS_WITH(c.commit(), Catch::Contains("cannot finish") && Catch::Contains("Is a directory") &&
                                    !Catch::Contains("Success"));
  CHECK_FALSE(std::filesystem::exists(w.dir / "y.csv.partial"));
  // In the way already: refused before anything is written.
  CHECK_THROWS_WITH(AtomicFile(blocked), Catch::Contains("a directory, not a file (only a regular file is replaced)"));
}

TEST_CASE("two live runs cannot write into one folder; one after the other can", "[recorder]") {
  Workspace w;
  const auto dir = w.dir / "out";
  OutputDirClaim a(dir, "first");
  CHECK_THROWS_WITH(OutputDirClaim(dir, "second"),
                    Catch::Contains("run 'second' cannot write into") && Catch::Contains("run 'first' is writing there"));
  // The same folder spelt another way is the same folder.
  CHECK_THROWS_WITH(OutputDirClaim(w.dir / "out" / "." / "", "third"), Catch::Contains("run 'first' is writing there"));
  CHECK_THROWS_WITH(OutputDirClaim(w.dir / "sub" / ".." / "out", "fourth"), Catch::Contains("run 'first' is writing there"));
  OutputDirClaim other(w.dir / "out2", "other");  // another folder is free
  a.release();
  OutputDirClaim b(dir, "second");  // free again once the first let go
  OutputDirClaim moved(std::move(b));
  CHECK_THROWS(OutputDirClaim(dir, "fifth"));  // still held, by the moved-to claim
}

TEST_CASE("CSV has units in the header and round-trips doubles", "[recorder]") {
  Workspace w;
  CsvRecorder c;
  c.open(w.dir / "r.csv", {{"h_ft", "ft", ""}, {"q", "", ""}});
  const double v1[] = {0.1, 1.0 / 3.0};
  const double v2[] = {-1e300, 5e-324};
  c.row(0.0, v1);
  c.row(0.04, v2);
  c.commit();
  const auto l = lines(slurp(w.dir / "r.csv"));
  REQUIRE(l.size() == 3);
  CHECK(l[0] == "t [s],h_ft [ft],q [-]");
  const auto r1 = split(l[1], ',');
  CHECK(std::strtod(r1[1].c_str(), nullptr) == 0.1);
  CHECK(std::strtod(r1[2].c_str(), nullptr) == 1.0 / 3.0);  // bit-exact with %.17g
  const auto r2 = split(l[2], ',');
  CHECK(std::strtod(r2[0].c_str(), nullptr) == 0.04);
  CHECK(std::strtod(r2[2].c_str(), nullptr) == 5e-324);
}

TEST_CASE("event log lines are JSON objects with t, kind, text, values", "[recorder]") {
  Workspace w;
  EventLog e;
  e.open(w.dir / "e.jsonl");
  e.add(1.5, "override", "a \"quoted\"\nline", {{"x", 2.5}});
  e.add(2.0, "stop", "done");
  e.commit();
  const auto l = lines(slurp(w.dir / "e.jsonl"));
  REQUIRE(l.size() == 2);
  const auto a = test_json::parse(l[0]);
  CHECK(a["t"].num == 1.5);
  CHECK(a["kind"].str == "override");
  CHECK(a["text"].str == "a \"quoted\"\nline");
  CHECK(a["values"]["x"].num == 2.5);
  CHECK(test_json::parse(l[1])["values"].obj.empty());
}

TEST_CASE("record{columns=, time_column=} writes the given headers verbatim", "[recorder]") {
  Workspace w;
  const auto o = w.run("alias.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{name = "a", params = {cmd = 1}}
r:record{signals = {"h_ft", "V_fps", "h_ft"}, columns = {"altitudeMsl_ft", "speed_ft_s", "again"},
         time_column = "time", every = 0}
r:go(0.08)
local s = m:run{name = "b"}
local ok, err = pcall(function() s:record{signals = {"h_ft"}, columns = {"x", "y"}} end)
assert(not ok and err:find("2 names for 1 signals"), err)
ok, err = pcall(function() s:record{signals = {"h_ft"}, columns = {"x,y"}} end)
assert(not ok and err:find("without commas"), err)
return {}
)");
  INFO(o.error);
  REQUIRE(o.exit_code == 0);
  const auto l = lines(slurp(o.out_dir / "a" / "record.csv"));
  REQUIRE(l.size() == 4);  // header, t = 0, 0.04, 0.08
  CHECK(l[0] == "time,altitudeMsl_ft,speed_ft_s,again");
  const auto r = split(l[2], ',');
  CHECK(std::strtod(r[0].c_str(), nullptr) == Approx(0.04));
  CHECK(std::strtod(r[1].c_str(), nullptr) == Approx(1000 - 30 * 0.04));
  CHECK(r[1] == r[3]);
  const auto m = test_json::parse(slurp(o.out_dir / "a" / "manifest.json"));
  CHECK(m["recorded_columns"].arr.size() == 3);
  CHECK(m["recorded_time_column"].str == "time");
}

TEST_CASE("values are written exactly as printf's %.17g writes them", "[recorder]") {
  // append_double (std::to_chars) against the C library's own formatting: random bit
  // patterns (every exponent, subnormals), integers, powers of ten, signed zeros, the
  // extremes and the non-finite values.
  std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 0.1, 1e16, 1e17, 123456789012345678.0,
                           1e-5, 1e-4, 1e21, 5e-324, 2.2250738585072014e-308,
                           std::numeric_limits<double>::max(), -std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  for (int e = -320; e <= 308; ++e) v.push_back(std::pow(10.0, e));
  std::uint64_t x = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < 200000; ++i) {  // splitmix64: a fixed, portable sequence
    x += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    double d;
    std::memcpy(&d, &z, sizeof d);
    v.push_back(d);
  }
  std::size_t differ = 0;
  std::string first;
  for (double d : v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", d);
    std::string s;
    append_double(s, d);
    if (s != b && differ++ == 0) first = s + " against " + b;
  }
  INFO(first);
  CHECK(differ == 0);
  CHECK(format_double(0.1) == "0.10000000000000001");
}
