// A diagram's `run_options:` section (docs/diagrams.md): the run options come from the run
// parameters it names, and from no other. A model without the section that happens to use
// the listing's names (IDELT, ISKEM, FS2, TIC, CNGRATE, OFTEN) as ordinary parameters runs
// with the default options, and its parameters keep their values.
#include <catch2/catch.hpp>

#include "engine/kernel/diagram.hpp"
#include "json_read.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;

namespace {

// fall.yaml's model without run_options, with the listing's names as ordinary parameters
// and one of them (IDELT) used as a gain: scaled = IDELT * cmd.
const char* kPlain = R"(diagram: plain
parameters:
  IDELT: {value: 10, unit: "-", doc: an ordinary gain that happens to be called IDELT}
  ISKEM: {value: 7, unit: "-", doc: not a scheme number}
  FS2: {value: 1, unit: "-", doc: not the predictor switch}
  TIC: {value: 5, unit: s, doc: not the start time}
  CNGRATE: {value: 0, unit: s, doc: not a recording time}
  OFTEN: {value: 1, unit: s, doc: not a recording interval}
inputs: [cmd]
blocks:
  - {name: clock, type: scn_clock}
  - {name: scaled, type: scn_gain, inputs: {u: cmd}, params: {k: IDELT}}
outputs:
  t_s: clock.y
  y: scaled.y
)";

}  // namespace

TEST_CASE("without run_options, the listing's names are ordinary parameters", "[api][run_options]") {
  Workspace w;
  w.write("plain.yaml", kPlain);
  const auto d = Diagram::load(w.dir / "scen/plain.yaml");
  const RunOptionParams& m = d->run_option_params();
  CHECK_FALSE(m.steps_per_second);
  CHECK_FALSE(m.scheme);
  CHECK_FALSE(m.predictor_only);
  CHECK_FALSE(m.t0);
  CHECK_FALSE(m.single_step);
  CHECK_FALSE(m.record_every_step_until);
  CHECK_FALSE(m.record_every);

  const auto o = w.run("plain.lua", R"(
local m = arfds.load("plain.yaml")
local r = m:run{}
r:set("cmd", 1)
r:record{signals = {"t_s", "y"}}
local res = r:go(2)
local o = m:run{name = "opt", steps_per_second = 50}
o:record{signals = {"t_s"}}
return {res, o:go(1)}
)");
  REQUIRE(o.exit_code == 0);
  // RunOptions' defaults: 25 steps/s RK2 from t = 0 (not IDELT = 10, ISKEM = 7 (which
  // would be refused as a scheme), TIC = 5), recording every step (not OFTEN = 1 s).
  CHECK(o.runs[0].result.steps == 50);
  const auto man = test_json::parse(slurp(w.out() / "run1/manifest.json"));
  CHECK(man["options"]["steps_per_second"].num == 25);
  CHECK(man["options"]["scheme"].str == "RK2");
  CHECK_FALSE(man["options"]["predictor_only"].b);
  CHECK(man["options"]["t0_s"].num == 0);
  const auto l = lines(slurp(w.out() / "run1/record.csv"));
  REQUIRE(l.size() == 1 + 51);  // t = 0, 0.04, ..., 2 s
  CHECK(std::strtod(split(l[1], ',')[0].c_str(), nullptr) == 0.0);
  CHECK(std::strtod(split(l[2], ',')[0].c_str(), nullptr) == Approx(0.04).epsilon(1e-12));
  // IDELT is the gain it is declared as.
  CHECK(std::strtod(split(l[51], ',')[2].c_str(), nullptr) == 10.0);
  // An option given to the run is not copied into a parameter the model does not map.
  const auto man2 = test_json::parse(slurp(w.out() / "opt/manifest.json"));
  CHECK(man2["options"]["steps_per_second"].num == 50);
  for (const auto& p : man2["parameters"].arr)
    if (p["name"].str == "IDELT") CHECK(p["value"].num == 10);
  CHECK(o.runs[1].result.steps == 50);
}

TEST_CASE("run_options maps run options to parameters of any name", "[api][run_options]") {
  Workspace w;
  std::string yaml = kPlain;
  yaml.replace(yaml.find("inputs: [cmd]"), 0,
               "  STEPS: {value: 10, unit: 1/s, doc: steps per second}\n"
               "  METHOD: {value: 2, unit: \"-\", doc: RK4}\n"
               "  START: {value: 1, unit: s, doc: start time}\n"
               "run_options: {steps_per_second: STEPS, scheme: METHOD, t0: START}\n");
  w.write("mapped.yaml", yaml);
  const auto o = w.run("mapped.lua", R"(
local r = arfds.load("mapped.yaml"):run{}
r:record{signals = {"t_s"}}
return r:go(3)
)");
  REQUIRE(o.exit_code == 0);
  CHECK(o.runs[0].result.steps == 20);  // 1 s to 3 s at 10 steps/s
  const auto man = test_json::parse(slurp(w.out() / "run1/manifest.json"));
  CHECK(man["options"]["steps_per_second"].num == 10);
  CHECK(man["options"]["scheme"].str == "RK4");
  CHECK(man["options"]["t0_s"].num == 1);
  const auto l = lines(slurp(w.out() / "run1/record.csv"));
  CHECK(std::strtod(split(l[1], ',')[1].c_str(), nullptr) == 1.0);  // clock at t0
}

TEST_CASE("a wrong run_options section fails at load, naming file, line and the mistake", "[api][run_options]") {
  Workspace w;
  auto load = [&](const std::string& name, const std::string& section) {
    std::string yaml = kPlain;
    yaml.replace(yaml.find("inputs: [cmd]"), 0, section);
    w.write(name, yaml);
    return Diagram::load(w.dir / "scen" / name);
  };
  CHECK_THROWS_WITH(load("a.yaml", "run_options: {step_per_second: IDELT}\n"),
                    Contains("a.yaml:9") && Contains("unknown run option 'step_per_second'") &&
                        Contains("did you mean: steps_per_second"));
  CHECK_THROWS_WITH(load("b.yaml", "run_options: {scheme: ISKME}\n"),
                    Contains("b.yaml:9") && Contains("unknown run parameter 'ISKME'"));
  CHECK_THROWS_WITH(load("c.yaml", "run_options: {record_every: OFTEN}\n"),
                    Contains("c.yaml:9") && Contains("go together"));
  CHECK_THROWS_WITH(load("d.yaml", "run_options: [IDELT]\n"), Contains("d.yaml:9") && Contains("must be a map"));
  // In a subsystem file: refused (the options are the whole run's).
  w.write("sub.yaml", "diagram: sub\nparameters:\n  R: {value: 5, unit: 1/s, doc: rate}\n"
                      "run_options: {steps_per_second: R}\nblocks:\n  - {name: c, type: scn_clock}\n");
  w.write("top.yaml", "diagram: top\nsubsystems:\n  - {name: s, file: sub.yaml}\n");
  CHECK_THROWS_WITH(Diagram::load(w.dir / "scen/top.yaml"),
                    Contains("sub.yaml:4") && Contains("belongs in the top-level diagram"));
}
