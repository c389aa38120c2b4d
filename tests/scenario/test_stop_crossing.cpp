// Stop conditions located between steps by linear interpolation, against
// analytic crossings of the falling ramp h = H0 - SINK t (data/fall.yaml)
// with V = ACCEL_GAIN * cmd * t.
#include <catch2/catch.hpp>

#include "json_read.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;

namespace {
double value(const RunResult& r, const std::string& name) {
  for (const auto& [k, v] : r.values)
    if (k == name) return v;
  FAIL("no value " << name);
  return 0;
}
}  // namespace

TEST_CASE("a signal threshold crossing is reported at the analytic time and state", "[stop]") {
  Workspace w;
  const auto o = w.run("cross.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{params = {SINK_FPS = 30}, steps_per_second = 25}
r:set("cmd", 1)
r:record{signals = {"h_ft", "V_fps"}}
r:stop_when("interface", {signal = "h_ft", below = 500})
return r:go(100)
)");
  REQUIRE(o.exit_code == 0);
  REQUIRE(o.runs.size() == 1);
  const RunResult& r = o.runs[0].result;
  // h = 1000 - 30 t = 500 at t = 50/3 s, between steps 16.64 and 16.68 s.
  CHECK(r.stop_reason == "interface");
  CHECK(r.interpolated);
  CHECK(r.t_s == Approx(50.0 / 3.0).epsilon(1e-12));
  CHECK(value(r, "h_ft") == Approx(500.0).epsilon(1e-12));
  // V = 2 * 1 * t, linear, so interpolation is exact: 100/3 ft/s.
  CHECK(value(r, "V_fps") == Approx(100.0 / 3.0).epsilon(1e-12));
  CHECK(r.steps == 417);  // the step at 16.68 s detected it
  // The CSV ends with the crossing row, not the step after it.
  const auto l = lines(slurp(w.out() / "run1/record.csv"));
  const auto last = split(l.back(), ',');
  CHECK(std::strtod(last[0].c_str(), nullptr) == Approx(50.0 / 3.0).epsilon(1e-12));
  CHECK(std::strtod(last[1].c_str(), nullptr) == Approx(500.0).epsilon(1e-12));
}

TEST_CASE("script stop conditions: numbers interpolate, booleans stop at the step", "[stop]") {
  Workspace w;
  const auto o = w.run("conds.lua", R"(
local m = arfds.load("fall.yaml")
local a = m:run{name = "number"}
a:report{"t_s"}
a:stop_when("t=10.02", function(run) return 10.02 - run:get("t_s") end)
local b = m:run{name = "boolean"}
b:report{"t_s"}
b:stop_when("t>=5.01", function(run) return run:get("t_s") >= 5.01 end)
local c = m:run{name = "earliest"}
c:stop_when("late", {signal = "h_ft", below = 100})
c:stop_when("early", {signal = "t_s", above = 3.01})
return {a:go(50), b:go(50), c:go(50)}
)");
  REQUIRE(o.exit_code == 0);
  REQUIRE(o.runs.size() == 3);
  CHECK(o.runs[0].result.t_s == Approx(10.02).epsilon(1e-12));
  CHECK(o.runs[0].result.interpolated);
  CHECK(value(o.runs[0].result, "t_s") == Approx(10.02).epsilon(1e-12));
  // A boolean has no distance: the run stops at the first step where it holds.
  CHECK(o.runs[1].result.t_s == Approx(5.04).epsilon(1e-12));
  CHECK_FALSE(o.runs[1].result.interpolated);
  CHECK(o.runs[2].result.stop_reason == "early");
  CHECK(o.runs[2].result.t_s == Approx(3.01).epsilon(1e-12));
}

TEST_CASE("a sweep returns a table of results", "[stop][sweep]") {
  Workspace w;
  const auto o = w.run("sweep.lua", R"(
local m = arfds.load("fall.yaml")
local results = {}
for i, sink in ipairs({30, 70, 45}) do
  local r = m:run{name = "sink" .. sink, params = {SINK_FPS = sink}}
  r:stop_when("h500", {signal = "h_ft", below = 500})
  results[i] = r:go(200)
end
return results
)");
  REQUIRE(o.exit_code == 0);
  const auto j = test_json::parse(o.results_json);
  REQUIRE(j.kind == test_json::Value::Array);
  REQUIRE(j.arr.size() == 3);
  const double sinks[] = {30, 70, 45};
  for (int i = 0; i < 3; ++i) {
    CHECK(j[i]["name"].str == "sink" + std::to_string(static_cast<int>(sinks[i])));
    CHECK(j[i]["stop_reason"].str == "h500");
    CHECK(j[i]["t"].num == Approx(500.0 / sinks[i]).epsilon(1e-12));
    CHECK(std::filesystem::exists(w.out() / j[i]["name"].str / "manifest.json"));
  }
  CHECK(test_json::parse(slurp(w.out() / "results.json")).arr.size() == 3);
}

TEST_CASE("an 'all' stop waits for every threshold and interpolates the later crossing", "[stop]") {
  Workspace w;
  // h = 1000 - 30 t crosses 700 at t = 10 s and 400 at t = 20 s; V = 2 t crosses 30 at 15 s.
  const auto o = w.run("all.lua", R"(
local m = arfds.load("fall.yaml")
local function fly(name, h_below, how)
  local r = m:run{name = name}
  r:set("cmd", 1)
  r:report{"h_ft", "V_fps"}
  if how == "native" then
    r:stop_when("both", {all = {{signal = "h_ft", below = h_below},
                                {signal = "V_fps", above = 30, scale = 15}}})
  else  -- the same distance written as a script function
    r:stop_when("both", function(run)
      return math.max(run:get("h_ft") - h_below, 15 * (30 - run:get("V_fps"))) end)
  end
  return r:go(100)
end
return {fly("v_later", 700, "native"), fly("h_later", 400, "native"),
        fly("v_later_fn", 700, "function"), fly("h_later_fn", 400, "function")}
)");
  REQUIRE(o.exit_code == 0);
  REQUIRE(o.runs.size() == 4);
  const RunResult& v_later = o.runs[0].result;
  const RunResult& h_later = o.runs[1].result;
  CHECK(v_later.stop_reason == "both");
  CHECK(v_later.t_s == Approx(15.0).epsilon(1e-12));
  CHECK(value(v_later, "V_fps") == Approx(30.0).epsilon(1e-12));
  CHECK(value(v_later, "h_ft") == Approx(550.0).epsilon(1e-12));
  CHECK(h_later.t_s == Approx(20.0).epsilon(1e-12));
  CHECK(value(h_later, "h_ft") == Approx(400.0).epsilon(1e-12));
  // The native conjunction computes the script's distance exactly: the same stop, bit for bit.
  CHECK(o.runs[2].result.t_s == v_later.t_s);
  CHECK(o.runs[3].result.t_s == h_later.t_s);
  CHECK(o.runs[2].result.steps == v_later.steps);
}

TEST_CASE("a malformed 'all' stop is one clear error", "[stop]") {
  Workspace w;
  const char* bad[][2] = {
      {"{all = {}}", "has no thresholds"},
      {"{all = {{signal = 'h_ft'}}}", "all[1]: give exactly one of below, above"},
      {"{all = {{signal = 'h_ft', below = 1}, 3}}", "all[2] must be a table"},
      {"{all = {{signal = 'h_ft', below = 1, scale = 0}}}", "scale must be a positive number"},
      {"{all = {{signal = 'h_ft', below = 1, scale = 'x'}}}", "scale must be a number"},
      {"{all = 'h_ft'}", "all = {{signal"},
  };
  for (const auto& [cond, msg] : bad) {
    const auto o = w.run("bad.lua", std::string("local r = arfds.load('fall.yaml'):run{}\nr:stop_when('s', ") +
                                        cond + ")\nreturn r:go(1)\n");
    INFO(cond);
    CHECK(o.exit_code != 0);
    CHECK_THAT(o.error, Catch::Matchers::Contains(msg));
  }
}
