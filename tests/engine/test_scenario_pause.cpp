// ScenarioRun::advance: a run paused at its limit and carried on by go() or advance() is the
// run of one go(), bit for bit (rows, commands, the interpolated stop), on x' = K x, whose RK2
// (Heun) solution is x_n = (1 + hK + (hK)^2/2)^n exactly.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/host/scenario_run.hpp"

using namespace arfds;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<const Diagram> growth() {
  const fs::path dir = fs::temp_directory_path() / ("arfds-pause-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / "growth.yaml";
  std::ofstream(f) << "diagram: growth\n"
                      "parameters:\n"
                      "  K: {value: -1.0, unit: \"1/s\", doc: growth rate}\n"
                      "blocks:\n"
                      "  - {name: x, type: integrator, inputs: {u: g}, params: {initial: 1.0}}\n"
                      "  - {name: g, type: gain, inputs: {u: x}, params: {k: K}}\n";
  auto d = Diagram::load(f);
  fs::remove_all(dir);
  return d;
}

// What a run leaves: its rows (RunHooks::row) and what its commands saw.
struct Flight {
  std::vector<double> rows;
  std::vector<double> seen;
  RunHooks hooks;
  std::unique_ptr<ScenarioRun> run;
  explicit Flight(const std::shared_ptr<const Diagram>& d) : run(std::make_unique<ScenarioRun>(d, "r")) {
    hooks.row = [this](const ScenarioRun&, double t, const double* v) {
      rows.push_back(t);
      rows.push_back(v[0]);
    };
    run->set_hooks(&hooks);
    run->set_steps_per_second(25);
    run->set_scheme(Scheme::RK2);
    run->record({"x"}, 0.2);
    run->every(0.1, [this] { seen.push_back(run->time()); });
    run->stop_when_signal("low", "x", ScenarioRun::Crossing::Below, 0.3);
  }
};

double heun(int n) {
  const double z = -0.04;
  return std::pow(1.0 + z + z * z / 2.0, n);
}

}  // namespace

TEST_CASE("a paused run carried on is the run of one go(), bit for bit", "[scenario_run][pause]") {
  const auto d = growth();
  Flight one(d);
  const RunResult ref = one.run->go(10.0);
  REQUIRE(ref.stop_reason == "low");
  REQUIRE(ref.interpolated);

  Flight parts(d);
  RunResult p = parts.run->advance(0.5);  // the last step not after 0.5 s: 0.48 s
  CHECK(p.paused);
  CHECK(p.stop_reason == "t_max");
  CHECK(p.t_s == Approx(0.48));
  CHECK(parts.run->paused());
  CHECK_FALSE(parts.run->finished());
  CHECK(parts.run->get("x") == Approx(heun(12)).epsilon(1e-14));
  p = parts.run->advance(std::numeric_limits<double>::infinity(), 7);
  CHECK(p.stop_reason == "steps");
  CHECK(p.steps == 19);
  CHECK(parts.run->advance(0.1).steps == 19);  // a time already passed: no step
  CHECK(parts.run->advance(1e9, 0).steps == 19);
  // The crossing (x = 0.3 near t = 1.2 s) is between the next two steps: its interpolation
  // uses the state before this pause.
  const int n_cross = static_cast<int>(std::ceil(std::log(0.3) / std::log(heun(1))));
  p = parts.run->advance(1e9, n_cross - 1 - 19);
  CHECK(p.paused);
  const RunResult r = parts.run->go(10.0);
  CHECK(parts.run->finished());
  CHECK_FALSE(parts.run->paused());
  CHECK_FALSE(r.paused);
  CHECK(r.stop_reason == "low");
  CHECK(r.steps == ref.steps);
  CHECK(r.steps == n_cross);
  CHECK(r.t_s == ref.t_s);  // exactly
  CHECK(r.values == ref.values);
  CHECK(parts.rows == one.rows);
  CHECK(parts.seen == one.seen);
}

TEST_CASE("go() on a paused run at its time ends it there", "[scenario_run][pause]") {
  const auto d = growth();
  Flight f(d);
  f.run->advance(std::numeric_limits<double>::infinity(), 5);
  const RunResult r = f.run->go(f.run->time());
  CHECK(r.stop_reason == "t_max");
  CHECK(r.steps == 5);
  CHECK(f.run->finished());
  // The closing row at 0.2 s is on the schedule already: written once.
  REQUIRE(f.rows.size() == 4);
  CHECK(f.rows[0] == 0.0);
  CHECK(f.rows[1] == 1.0);
  CHECK(f.rows[2] == Approx(0.2));
  CHECK(f.rows[3] == Approx(heun(5)).epsilon(1e-14));
  CHECK_THROWS_AS(f.run->advance(1.0), RunError);
}
