// The scenario API (docs/scenarios.md), function by function, through scripts
// run by the host, with the files they leave read back.
#include <catch2/catch.hpp>

#include "json_read.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;

TEST_CASE("at, every, when, override and release act between steps", "[api]") {
  Workspace w;
  const auto o = w.run("cmds.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{}
r:set("cmd", 1)
local ticks, fired, toggles = {}, 0, 0
local seen = {}
r:every(1.0, function(run) ticks[#ticks + 1] = run:time() end)
r:at(2.0, function(run) run:override("V_fps", 123) end)
r:at(2.5, function(run) seen.during = run:get("V_fps") end)
r:at(3.0, function(run) run:release("V_fps") end)
r:at(3.2, function(run) seen.after = run:get("V_fps") end)
r:when(function(run) return run:get("h_ft") < 950 end, function(run) fired = fired + 1 end)
-- true on [1,2) and [3,4): two rising edges
r:when(function(run) return math.floor(run:time() + 1e-9) % 2 == 1 end, function() toggles = toggles + 1 end)
r:at(4.2, function(run) run:log("note", {x = 1.5}) end)
local res = r:go(4.5)
return {ticks = ticks, fired = fired, toggles = toggles, during = seen.during, after = seen.after, res = res}
)");
  REQUIRE(o.exit_code == 0);
  const auto j = test_json::parse(o.results_json);
  // every(1) from t0 = 0: 0, 1, 2, 3, 4 s.
  REQUIRE(j["ticks"].arr.size() == 5);
  for (int i = 0; i < 5; ++i) CHECK(j["ticks"][i].num == Approx(i).margin(1e-12));
  CHECK(j["fired"].num == 1);    // h < 950 from t = 5/3 s on: one edge
  CHECK(j["toggles"].num == 2);
  CHECK(j["during"].num == 123);  // overridden
  // Released: the integrator's own value, V = 2 t (its state was never overridden).
  CHECK(j["after"].num == Approx(2 * 3.2).epsilon(1e-12));
  CHECK(j["res"]["stop_reason"].str == "t_max");
  CHECK(j["res"]["t"].num == Approx(4.48));  // the last step not after t_max = 4.5 s

  // The event log, read back.
  std::vector<test_json::Value> ev;
  for (const auto& l : lines(slurp(w.out() / "run1/events.jsonl"))) ev.push_back(test_json::parse(l));
  auto find = [&](const std::string& kind) -> const test_json::Value& {
    for (const auto& e : ev)
      if (e["kind"].str == kind) return e;
    FAIL("no event " << kind);
    return ev.front();
  };
  CHECK(find("reset")["t"].num == 0);
  CHECK(find("override")["t"].num == Approx(2.0));
  CHECK(find("override")["values"]["V_fps"].num == 123);
  CHECK(find("release")["t"].num == Approx(3.0));
  CHECK(find("script")["text"].str == "note");
  CHECK(find("script")["values"]["x"].num == 1.5);
  CHECK(find("stop")["text"].str == "t_max");
  CHECK(ev.back()["kind"].str == "stop");
}

TEST_CASE("on_change calls the script only when a signal changes, with new and old values",
          "[api][on_change]") {
  // fall.yaml: V = integral of 2*cmd; cmd = 0, then 1 from 1 s, then 0 from 2 s. V is
  // 0, a ramp, then constant. Reference: the same run's record of V at every check --
  // on_change must fire exactly where the recorded value differs from the row before.
  Workspace w;
  const auto o = w.run("chg.lua", R"(
local r = arfds.load("fall.yaml"):run{}
r:record{signals = {"V_fps"}, every = 0}
r:set("cmd", 0)
r:at(1.0, function(run) run:set("cmd", 1) end)
r:at(1.5, function(run) run:set("cmd", 1) end)   -- the same value: no change
r:at(2.0, function(run) run:set("cmd", 0) end)
local v, c = {}, {}
r:on_change("V_fps", function(run, new, old)
  v[#v + 1] = {t = run:time(), new = new, old = old or "nil"}
end)
r:on_change("cmd", function(run, new, old)
  c[#c + 1] = {t = run:time(), new = new, old = old or "nil"}
end)
r:go(3.0)
return {v = v, c = c}
)");
  REQUIRE(o.exit_code == 0);
  const auto j = test_json::parse(o.results_json);
  std::vector<std::pair<double, double>> rows;  // (t, V) of every check
  for (const auto& l : lines(slurp(w.out() / "run1/record.csv"))) {
    if (l.empty() || l[0] == 't') continue;
    const auto comma = l.find(',');
    rows.emplace_back(std::stod(l.substr(0, comma)), std::stod(l.substr(comma + 1)));
  }
  REQUIRE(rows.size() == 76);  // 0, 0.04, ..., 3.0 s
  std::vector<std::pair<double, double>> changes{rows[0]};
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k].second != rows[k - 1].second) changes.push_back(rows[k]);
  const auto& v = j["v"].arr;
  REQUIRE(changes.size() > 20);  // the ramp: one change a step for about a second
  REQUIRE(v.size() == changes.size());
  CHECK(v[0]["old"].str == "nil");
  for (std::size_t k = 0; k < v.size(); ++k) {
    CHECK(v[k]["t"].num == Approx(changes[k].first).margin(1e-9));
    CHECK(v[k]["new"].num == Approx(changes[k].second).epsilon(1e-12));
    if (k > 0) CHECK(v[k]["old"].num == v[k - 1]["new"].num);  // the previous value
  }
  CHECK(v.back()["t"].num < 2.1);  // constant once cmd is 0 again
  const auto& c = j["c"].arr;
  REQUIRE(c.size() == 3);  // 0 at the first check, 1 at 1 s, 0 at 2 s (not at 1.5 s)
  CHECK(c[0]["old"].str == "nil");
  CHECK(c[1]["t"].num == Approx(1.0).margin(1e-9));
  CHECK(c[1]["old"].num == 0.0);
  CHECK(c[1]["new"].num == 1.0);
  CHECK(c[2]["t"].num == Approx(2.0).margin(1e-9));
  CHECK(c[2]["new"].num == 0.0);
}

TEST_CASE("when on signal thresholds fires where the function form does", "[api][when]") {
  // h = 1000 - 30 t reaches 950 ft at t = 5/3 s: the first check at or after is 1.68 s.
  Workspace w;
  const auto o = w.run("whn.lua", R"(
local r = arfds.load("fall.yaml"):run{}
r:at(1.0, function(run) run:set("cmd", 1) end)
local fired = {fn = {}, one = {}, fn_v = {}, above = {}, all = {}}
local function note(key) return function(run) fired[key][#fired[key] + 1] = run:time() end end
r:when(function(run) return run:get("h_ft") <= 950 end, note("fn"))
r:when({signal = "h_ft", below = 950}, note("one"))
r:when(function(run) return run:get("V_fps") >= 1.9 end, note("fn_v"))
r:when({signal = "V_fps", above = 1.9}, note("above"))
r:when({all = {{signal = "h_ft", below = 950}, {signal = "V_fps", above = 1.9}}}, note("all"))
r:go(3.0)
return fired
)");
  REQUIRE(o.exit_code == 0);
  const auto j = test_json::parse(o.results_json);
  for (const char* k : {"fn", "one", "fn_v", "above", "all"}) {
    INFO(k);
    REQUIRE(j[k].arr.size() == 1);  // edge-triggered: once, though true to the end
  }
  CHECK(j["fn"][0].num == Approx(1.68).margin(1e-9));
  CHECK(j["one"][0].num == j["fn"][0].num);
  CHECK(j["above"][0].num == j["fn_v"][0].num);
  CHECK(j["above"][0].num > j["one"][0].num);
  CHECK(j["all"][0].num == j["above"][0].num);  // the later of the two
  // Each firing is logged as the function form's is.
  int when_events = 0;
  for (const auto& l : lines(slurp(w.out() / "run1/events.jsonl")))
    when_events += test_json::parse(l)["kind"].str == "when";
  CHECK(when_events == 5);
}

TEST_CASE("threshold tables and on_change refuse mistakes with the script's line", "[api][errors]") {
  Workspace w;
  auto fails = [&](const std::string& name, const std::string& line2) {
    return w.run(name, "local r = arfds.load('fall.yaml'):run{}\n" + line2 + "\n");
  };
  SECTION("a misspelt key") {
    const auto o = fails("k1.lua", "r:when({signal = 'h_ft', bellow = 950}, function() end)");
    CHECK(o.exit_code == 3);  // an API call refused outside go: an input error, as check says
    CHECK_THAT(o.error, Contains("k1.lua:2:") && Contains("unknown key 'bellow'"));
  }
  SECTION("scale means nothing in when") {
    const auto o = fails("k2.lua", "r:when({signal = 'h_ft', below = 950, scale = 2}, function() end)");
    CHECK_THAT(o.error, Contains("k2.lua:2:") && Contains("unknown key 'scale'"));
  }
  SECTION("stop_when refuses an unknown key too") {
    const auto o = fails("k3.lua", "r:stop_when('x', {all = {{signal = 'h_ft', below = 9, scal = 2}}})");
    CHECK_THAT(o.error, Contains("k3.lua:2:") && Contains("all[1]") && Contains("unknown key 'scal'"));
  }
  SECTION("a list entry where a key belongs") {
    const auto o = fails("k4.lua", "r:when({'h_ft', below = 950}, function() end)");
    CHECK_THAT(o.error, Contains("k4.lua:2:") && Contains("unknown key '[1]'"));
  }
  SECTION("an unknown signal") {
    const auto o = fails("k5.lua", "r:on_change('nope', function() end)");
    CHECK_THAT(o.error, Contains("k5.lua:2:") && Contains("unknown signal 'nope'"));
  }
  SECTION("on_change needs a function") {
    const auto o = fails("k6.lua", "r:on_change('h_ft', 3)");
    CHECK_THAT(o.error, Contains("k6.lua:2:") && Contains("function"));
  }
  SECTION("an error in an on_change function names its line") {
    const auto o = w.run("k7.lua", "local r = arfds.load('fall.yaml'):run{}\n"
                                   "r:on_change('h_ft', function(run, new) error('bad ' .. new) end)\n"
                                   "r:go(1)\n");
    CHECK(o.exit_code == 1);
    CHECK_THAT(o.error, Contains("k7.lua:2:") && Contains("bad 1000"));
  }
}

TEST_CASE("record: CSV columns, units and the CNGRATE/OFTEN default", "[api][recorder]") {
  Workspace w;
  const auto o = w.run("rec.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{}
r:set("cmd", 1)
r:record{signals = {"h_ft", "V_fps", "cmd"}}
local e = m:run{name = "every"}
e:record{signals = {"t_s"}, every = 0.2}
local bad = m:run{name = "bad"}
bad:record{signals = {"t_s"}, every = 0.5}
local ok, err = pcall(function() bad:go(1) end)
return {r:go(6.5), e:go(1), err}
)");
  REQUIRE(o.exit_code == 0);
  const auto l = lines(slurp(w.out() / "run1/record.csv"));
  CHECK(l[0] == "t [s],h_ft [ft],V_fps [ft/s],cmd [-]");
  // fall.yaml: CNGRATE 1 s, OFTEN 2 s, IDELT 25/s: 26 rows to t = 1 s, then
  // 2, 4, 6 s, then the final state at the last step not after t_max = 6.5 s.
  REQUIRE(l.size() == 1 + 26 + 3 + 1);
  const double expect_t[] = {2.0, 4.0, 6.0, 6.48};
  for (int i = 0; i < 4; ++i) {
    const auto c = split(l[27 + i], ',');
    const double t = std::strtod(c[0].c_str(), nullptr);
    CHECK(t == Approx(expect_t[i]).epsilon(1e-12));
    CHECK(std::strtod(c[1].c_str(), nullptr) == Approx(1000 - 30 * t).epsilon(1e-12));
    CHECK(std::strtod(c[2].c_str(), nullptr) == Approx(2 * t).epsilon(1e-12));
  }
  const auto e = lines(slurp(w.out() / "every/record.csv"));
  REQUIRE(e.size() == 1 + 6);  // 0, 0.2, ..., 1.0 s
  CHECK(e[0] == "t [s],t_s [s]");
  CHECK(std::strtod(split(e[3], ',')[1].c_str(), nullptr) == Approx(0.4).epsilon(1e-12));
  // every 0.5 s is 12.5 steps of 0.04 s: refused rather than recorded unevenly.
  CHECK_THAT(test_json::parse(o.results_json)[2].str, Contains("not a whole number of steps"));
}

TEST_CASE("the manifest lists every parameter with its unit, the options and the version", "[api][manifest]") {
  Workspace w;
  const auto script = w.write("man.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{params = {SINK_FPS = 12.5}, steps_per_second = 50, scheme = "RK4"}
r:record{signals = {"h_ft"}}
return r:go(1)
)");
  ScenarioOptions opt;
  opt.out_dir = w.out();
  const auto o = run_scenario(script, opt);
  REQUIRE(o.exit_code == 0);
  const auto m = test_json::parse(slurp(w.out() / "run1/manifest.json"));
  CHECK(m["engine_version"].str == ARFDS_VERSION);
  CHECK(m["scenario_file"].str == std::filesystem::canonical(script).string());
  CHECK(m["diagram_name"].str == "fall");
  CHECK(m["date_utc"].str.size() == 20);
  CHECK_FALSE(m["platform"].str.empty());
  CHECK(m["options"]["steps_per_second"].num == 50);
  CHECK(m["options"]["scheme"].str == "RK4");
  CHECK(m["options"]["t_max_s"].num == 1);
  std::map<std::string, test_json::Value> ps;
  for (const auto& p : m["parameters"].arr) ps[p["name"].str] = p;
  // Every parameter of the diagram is there, declared and per-block ones.
  const auto d = Diagram::load(w.dir / "scen/fall.yaml");
  CHECK(ps.size() == d->params().size());
  CHECK(ps.at("SINK_FPS")["value"].num == 12.5);
  CHECK(ps.at("SINK_FPS")["unit"].str == "ft/s");
  CHECK(ps.at("SINK_FPS")["changed"].b);
  CHECK(ps.at("H0_FT")["value"].num == 1000);
  CHECK_FALSE(ps.at("H0_FT")["changed"].b);
  CHECK(ps.count("velocity.x0"));
  // Run options given to the run are copied into IDELT and ISKEM.
  CHECK(ps.at("IDELT")["value"].num == 50);
  CHECK(ps.at("ISKEM")["value"].num == 2);
  CHECK(m["result"]["steps"].num == 50);
}

TEST_CASE("IDELT and ISKEM parameters drive the run when no option is given", "[api]") {
  Workspace w;
  const auto o = w.run("idelt.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{params = {IDELT = 10, ISKEM = 3}}
return r:go(2)
)");
  REQUIRE(o.exit_code == 0);
  CHECK(o.runs[0].result.steps == 20);
  const auto m = test_json::parse(slurp(w.out() / "run1/manifest.json"));
  CHECK(m["options"]["scheme"].str == "AM2");
  const auto bad = w.run("iskem.lua", "local r = arfds.load('fall.yaml'):run{params = {ISKEM = 7}}\nreturn r:go(1)\n");
  CHECK(bad.exit_code == 1);  // found when go() starts
  CHECK_THAT(bad.error, Contains("ISKEM must be 1"));
}

TEST_CASE("run modes: reset computes initial conditions, hold evaluates without integrating", "[api][modes]") {
  Workspace w;
  const auto o = w.run("modes.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{params = {H0_FT = 2000, ["velocity.x0"] = 7}}
r:reset()
local ok_before, before = pcall(r.get, r, "h_ft")
local param_before = r:get("H0_FT")
r:hold()
local held, v_held, t_held = r:get("h_ft"), r:get("V_fps"), r:time()
r:hold()
local ok_set, err_set = pcall(function() r:set("velocity.x0", 1) end)
r:set("H0_FT", 1500)  -- during the run: a live change, y = y0 - rate t from now on
local res = r:go(1)
return {before_refused = not ok_before, before = before, param_before = param_before, held = held, v_held = v_held, t_held = t_held, t_after = r:time(),
        steps = res.steps, set_refused = not ok_set, err_set = err_set, h_after = r:get("h_ft")}
)");
  REQUIRE(o.exit_code == 0);
  const auto j = test_json::parse(o.results_json);
  // reset: block outputs not computed yet; reading one is an error (it once gave 0), a
  // parameter reads fine.
  CHECK(j["before_refused"].b);
  CHECK_THAT(j["before"].str, Contains("get('h_ft'): block outputs are computed by run:hold() or run:go()"));
  CHECK(j["param_before"].num == 2000);
  CHECK(j["held"].num == 2000);    // hold: outputs at the initial state
  CHECK(j["v_held"].num == 7);     // integrator initial condition
  CHECK(j["t_held"].num == 0);     // and no time passes
  CHECK(j["steps"].num == 25);
  CHECK(j["t_after"].num == Approx(1.0));
  // An initial condition cannot change during the run; a parameter read on every pass can.
  CHECK(j["set_refused"].b);
  CHECK_THAT(j["err_set"].str, Contains("initial condition of block 'velocity'") && Contains("RESET"));
  CHECK(j["h_after"].num == Approx(1500.0 - 30.0 * 1.0));
}

TEST_CASE("arfds.params and arfds.signals list names, values and units", "[api]") {
  Workspace w;
  const auto o = w.run("params.lua", R"(
local m = arfds.load("fall.yaml")
local p, s = {}, {}
for _, e in ipairs(arfds.params(m)) do p[e.name] = e end
for _, e in ipairs(arfds.signals(m)) do s[e.name] = e end
local r = m:run{params = {SINK_FPS = 3}}
local rp = {}
for _, e in ipairs(arfds.params(r)) do rp[e.name] = e.value end
return {h0 = p.H0_FT, sink_run = rp.SINK_FPS, alt = s["altitude.y"], cmd = s.cmd, n = #arfds.params(m)}
)");
  REQUIRE(o.exit_code == 0);
  const auto j = test_json::parse(o.results_json);
  CHECK(j["h0"]["value"].num == 1000);
  CHECK(j["h0"]["unit"].str == "ft");
  CHECK(j["h0"]["meaning"].str == "altitude at t = 0");
  CHECK(j["sink_run"].num == 3);
  CHECK(j["alt"]["unit"].str == "ft");
  CHECK(j["cmd"]["free_input"].b);
  CHECK(j["n"].num == static_cast<double>(Diagram::load(w.dir / "scen/fall.yaml")->params().size()));
}

TEST_CASE("script mistakes name the script's file and line", "[api][errors]") {
  Workspace w;
  SECTION("unknown parameter") {
    const auto o = w.run("e1.lua", "local m = arfds.load('fall.yaml')\nlocal r = m:run{params = {NOPE = 1}}\n");
    CHECK(o.exit_code == 3);  // input errors, as `arfds check` reports them
    CHECK_THAT(o.error, Contains("e1.lua:2:") && Contains("unknown parameter 'NOPE'"));
  }
  SECTION("unknown signal") {
    const auto o = w.run("e2.lua", "local r = arfds.load('fall.yaml'):run{}\nr:record{signals = {'h_ft', 'alt'}}\n");
    CHECK(o.exit_code == 3);
    CHECK_THAT(o.error, Contains("e2.lua:2:") && Contains("unknown signal 'alt'"));
  }
  SECTION("unknown run option") {
    const auto o = w.run("e3.lua", "local r = arfds.load('fall.yaml'):run{steps_per_sec = 5}\n");
    CHECK_THAT(o.error, Contains("e3.lua:1:") && Contains("unknown run option 'steps_per_sec'"));
  }
  SECTION("a diagram error is an input error with the YAML file:line") {
    w.write("bad.yaml", "blocks:\n  - {name: a, type: no_such_block}\n");
    const auto o = w.run("e4.lua", "\nlocal m = arfds.load('bad.yaml')\n");
    CHECK(o.exit_code == 3);
    CHECK_THAT(o.error, Contains("e4.lua:2:") && Contains("bad.yaml:2:") && Contains("unknown block type"));
  }
  SECTION("a syntax error is an input error") {
    const auto o = w.run("e5.lua", "local x = = 1\n");
    CHECK(o.exit_code == 3);
    CHECK_THAT(o.error, Contains("e5.lua:1:"));
  }
}

TEST_CASE("a script error leaves no output and reports file:line with a traceback", "[api][errors]") {
  Workspace w;
  SECTION("after a finished run") {
    const auto o = w.run("fail.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{}
r:record{signals = {"h_ft"}}
r:go(2)
local f = io.open("notes.txt", "w"); f:write("x"); f:close()
local function deeper() error("boom") end
deeper()
)");
    CHECK(o.exit_code == 1);
    CHECK_THAT(o.error, Contains("fail.lua:7: boom") && Contains("stack traceback:") && Contains("fail.lua:8"));
  }
  SECTION("inside a command, mid-run") {
    const auto o = w.run("failcb.lua", R"(
local r = arfds.load("fall.yaml"):run{}
r:record{signals = {"h_ft"}}
r:at(1.0, function(run)
  error("command failed")
end)
r:go(5)
)");
    CHECK(o.exit_code == 1);
    CHECK_THAT(o.error, Contains("failcb.lua:5: command failed") && Contains("stack traceback:"));
  }
  // Nothing at all: no output folder, no partial files anywhere.
  CHECK_FALSE(std::filesystem::exists(w.out()));
  for (const auto& e : std::filesystem::recursive_directory_iterator(w.dir)) {
    CHECK(e.path().string().find("partial") == std::string::npos);
    CHECK(e.path().filename() != "record.csv");
  }
}

TEST_CASE("check mode lists every unknown name and integrates nothing", "[api][check]") {
  Workspace w;
  const auto p = w.write("chk.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{params = {NOPE = 1, SINK_FPS = 2}}
r:set("ALSO_NOPE", 3)
r:record{signals = {"h_ft", "nosignal"}}
return r:go(1000)
)");
  ScenarioOptions opt;
  opt.check_only = true;
  opt.quiet = true;
  const auto o = run_scenario(p, opt);
  CHECK(o.exit_code == 3);
  REQUIRE(o.problems.size() == 3);
  CHECK_THAT(o.problems[0], Contains("chk.lua:3:") && Contains("NOPE"));
  CHECK_THAT(o.problems[1], Contains("chk.lua:4:") && Contains("ALSO_NOPE"));
  CHECK_THAT(o.problems[2], Contains("chk.lua:5:") && Contains("nosignal"));
  REQUIRE(o.runs.size() == 1);
  CHECK(o.runs[0].result.stop_reason == "check");
  CHECK(o.runs[0].result.steps == 0);
  CHECK(o.out_dir.empty());
}

TEST_CASE("the same scenario gives bit-identical CSV and events", "[api][determinism]") {
  Workspace w;
  const std::string script = R"(
local r = arfds.load("fall.yaml"):run{scheme = "AM4"}
r:set("cmd", 0.3)
r:record{signals = {"h_ft", "V_fps"}, every = 0}
r:at(0.5, function(run) run:override("V_fps", 1 / 3) end)
r:stop_when("low", {signal = "h_ft", below = 970.01})
return r:go(10)
)";
  ScenarioOptions a, b;
  a.out_dir = w.dir / "a";
  b.out_dir = w.dir / "b";
  REQUIRE(w.run("det.lua", script, a).exit_code == 0);
  REQUIRE(w.run("det.lua", script, b).exit_code == 0);
  CHECK(slurp(w.dir / "a/run1/record.csv") == slurp(w.dir / "b/run1/record.csv"));
  CHECK(slurp(w.dir / "a/run1/events.jsonl") == slurp(w.dir / "b/run1/events.jsonl"));
  CHECK(slurp(w.dir / "a/results.json") == slurp(w.dir / "b/results.json"));
}

TEST_CASE("report takes a list or {signals = ...}; a table with other keys is an error", "[api][report]") {
  // A table with named keys must not be ignored silently (a scenario would lose values).
  Workspace w;
  const auto ok = w.run("rep.lua", R"(
local m = arfds.load("fall.yaml")
local a = m:run{name = "a"}
a:set("cmd", 1)
a:report{"V_fps"}
local ra = a:go(1.0)
local b = m:run{name = "b"}
b:set("cmd", 1)
b:report{signals = {"V_fps"}}
local rb = b:go(1.0)
return {a = ra.V_fps, b = rb.V_fps}
)");
  REQUIRE(ok.exit_code == 0);
  const auto j = test_json::parse(ok.results_json);
  CHECK(j["a"].num == Approx(2.0));  // fall.yaml: V = 2 t with cmd = 1, at t = 1 s
  CHECK(j["b"].num == Approx(2.0));
  const auto bad = w.run("rep_bad.lua", R"(
local m = arfds.load("fall.yaml")
local r = m:run{}
r:report{sig = {"V_fps"}}
)");
  CHECK(bad.exit_code != 0);
  CHECK_THAT(bad.error, Contains("report") && Contains("key 'sig'"));
}
