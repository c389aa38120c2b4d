// A run parameter changed between steps (Simulation::set_param_live, engine/kernel/live_param.cpp),
// checked against closed-form solutions: the change takes effect from the step it is made
// at, constants a block derived from the parameter at reset are derived again, the state is
// kept, and what cannot change live is refused with the run unchanged.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/host/scenario_host.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;
using Catch::Matchers::Contains;

namespace {

// Constants (blocks fixed for the run) one = 1 and c = 1; a lag 1/(s+W) of one, integrated
// by convolution (its PQ coefficients derived from W at reset); an integrator y' = k c from
// y(0) = 0.5 (RK2); a limiter of y to [-1, 1].
const char* kModel = R"(
diagram: live
blocks:
  - {name: one, type: constant, params: {value: 1.0}}
  - {name: lag, type: convolution_first_order, inputs: [one], params: {form: 1/(s+W), W: 1.0}}
  - {name: c, type: constant, params: {value: 1.0}}
  - {name: int, type: integrator, inputs: [c], params: {k: 1.0, initial: 0.5}}
  - {name: lim, type: limiter, inputs: [int], params: {min: -1.0, max: 1.0}}
)";

std::uint32_t pid(const Simulation& s, const char* n) { return *s.diagram().find_param(n); }

std::string refusal(Simulation& s, const char* name, double v) {
  try {
    s.set_param_live(pid(s, name), v);
  } catch (const RunError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("a parameter changed between steps: constants derived again, state kept", "[console][live]") {
  auto d = Diagram::load_string(kModel);
  Simulation s(d);
  s.options().steps_per_second = 100;
  s.run_until(1.0);  // t = 1 s, the major pass done
  const double lag1 = s.signal("lag.x");
  CHECK(lag1 == Approx(1.0 - std::exp(-1.0)).epsilon(1e-12));  // (1 - e^-Wt)/W, W = 1
  CHECK(s.signal("int.y") == Approx(1.5).epsilon(1e-12));

  // W: the convolution's PQ(h) are derived again; its state x(1) is kept.
  s.set_param_live(pid(s, "lag.W"), 4.0);
  // The constant (fixed for the run, evaluated once): planned again, its new value at once.
  s.set_param_live(pid(s, "c.value"), 2.0);
  CHECK(s.signal("c.y") == 2.0);
  // The integrator's gain, read on every pass.
  s.set_param_live(pid(s, "int.k"), 3.0);
  s.run_until(2.0);
  // From t = 1 s: x' = 1 - 4 x from x(1), so x = 1/4 + (x(1) - 1/4) e^{-4 (t - 1)}.
  CHECK(s.signal("lag.x") == Approx(0.25 + (lag1 - 0.25) * std::exp(-4.0)).epsilon(1e-12));
  // From the next pass on: the step from t = 1 s has its derivative at t = 1 s from before
  // the change (k c = 1) and its second RK2 pass after it (3 * 2); then y' = 6.
  const double h = 0.01;
  CHECK(s.signal("int.y") == Approx(1.5 + 0.5 * h * (1.0 + 6.0) + 99 * h * 6.0).epsilon(1e-12));
  CHECK(s.param(pid(s, "lag.W")) == 4.0);
}

TEST_CASE("a parameter that cannot change live is refused and the run is unchanged", "[console][live]") {
  auto d = Diagram::load_string(kModel);
  Simulation s(d);
  s.options().steps_per_second = 100;
  s.run_until(0.5);
  const Simulation::Snapshot before = s.snapshot();
  // An initial condition (init() sets the integrator's continuous state from it).
  CHECK_THAT(refusal(s, "int.initial", 2.0), Contains("initial condition of block 'int'") && Contains("RESET"));
  // The lag's initial state: init() sets it, and it has moved since reset.
  CHECK_THAT(refusal(s, "lag.initial", 0.25), Contains("state of block 'lag'") && Contains("changed since reset"));
  // A value the block's own check at reset refuses (min > max): the block's message.
  CHECK_THAT(refusal(s, "lim.min", 5.0), Contains("'lim.min' = 5") && Contains("block 'lim'"));
  CHECK_THAT(refusal(s, "lag.W", NAN), Contains("must be finite"));
  const Simulation::Snapshot after = s.snapshot();
  CHECK(after.params == before.params);
  CHECK(after.x == before.x);
  CHECK(std::memcmp(after.work.data(), before.work.data(), after.work.size() * sizeof(after.work[0])) == 0);
  // Before the run starts it is an ordinary parameter.
  Simulation fresh(d);
  fresh.options().steps_per_second = 100;
  fresh.set_param_live(pid(fresh, "int.initial"), 2.0);
  fresh.run_until(0.1);
  CHECK(fresh.signal("int.y") == Approx(2.1).epsilon(1e-12));
}

TEST_CASE("a scenario's run:set of a parameter during the run, and record_after", "[console][live]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("arfds_live_param_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "live.yaml") << kModel;
    std::ofstream(dir / "live.lua") << R"(
local m = arfds.load("live.yaml")
local r = m:run{name = "live", steps_per_second = 100}
r:record{signals = {"lag.x", "int.y"}, every = 0.25}
r:record_after(0.5)
r:at(1.0, function(run) run:set("lag.W", 4.0) end)
r:go(1.5)
)";
  }
  ScenarioOptions o;
  o.out_dir = dir / "out";
  o.quiet = true;
  const ScenarioOutcome out = run_scenario(dir / "live.lua", o);
  INFO(out.error);
  REQUIRE(out.exit_code == 0);
  std::ifstream in(dir / "out/live/record.csv");
  std::string header, line;
  std::getline(in, header);
  std::vector<double> t, x;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string a, b;
    std::getline(ls, a, ',');
    std::getline(ls, b, ',');
    t.push_back(std::stod(a));
    x.push_back(std::stod(b));
  }
  // Rows only after t = 0.5 s (record_after), to the stop at 1.5 s.
  REQUIRE(t.size() >= 3);
  CHECK(t.front() == Approx(0.75));
  CHECK(t[1] == Approx(1.0));
  const double x1 = 1.0 - std::exp(-1.0);
  CHECK(x[1] == Approx(x1).epsilon(1e-8));
  CHECK(t[2] == Approx(1.25));
  CHECK(x[2] == Approx(0.25 + (x1 - 0.25) * std::exp(-1.0)).epsilon(1e-8));  // W = 4 from t = 1 s
  // The change is in the event log.
  std::ifstream ev(dir / "out/live/events.jsonl");
  std::stringstream evs;
  evs << ev.rdbuf();
  CHECK_THAT(evs.str(), Contains("\"param\"") && Contains("lag.W") && !Contains("\"reset\""));
  fs::remove_all(dir);
}
