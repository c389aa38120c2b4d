// The two-stage rocket built from NASA's DAVE-ML files (models/twostage) flown by its Lua
// scenario: the scenario itself fails unless the final orbit's perigee (from the inertial
// state, two-body) is above 100 km; here its record shows the mass history matching the
// propellant used: mass = 314,000 kg - stage-1 fuel before staging, 99,000 kg - stage-2 fuel
// after; each stage's fuel used = its constant flow x burn time, stopping at the tank's
// capacity within one step's flow. Staging is an event: separation T_COAST after stage-1
// burnout, wherever that falls; from then on the drag comes from the upper stage's data set
// and the thrust from stage 2's.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>
#include <filesystem>
#include <string>

#include "../physics/csv_reader.hpp"
#include "daveml/model.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/host/scenario_host.hpp"
#include "engine/kernel/simulation.hpp"

namespace fs = std::filesystem;

TEST_CASE("two-stage rocket from DAVE-ML flies to orbit from a Lua scenario", "[daveml][twostage]") {
  const fs::path out = fs::temp_directory_path() / ("arfds_twostage_" + std::to_string(::getpid()));
  fs::remove_all(out);
  arfds::ScenarioOptions o;
  o.out_dir = out;
  o.quiet = true;
  const auto r = arfds::run_scenario(fs::path(ARFDS_SOURCE_DIR) / "scenarios/twostage.lua", o);
  INFO(r.error);
  REQUIRE(r.exit_code == 0);  // perigee above 100 km
  const auto t = arfds::test::read_csv((out / "twostage_ascent/record.csv").string());
  const int ct = t.column("t [s]"), cm = t.column("inertia.XMASS [kg]"), c1 = t.column("used1_kg [-]"),
            c2 = t.column("used2_kg [-]"), cs = t.column("staged [-]"), cth = t.column("prop.thrust [N]"),
            ch = t.column("body.height_gd_ft [ft]");
  REQUIRE(t.rows.size() > 2000);
  const double mdot1 = 17.0e6 / (360.0 * 9.8066), mdot2 = 5.0e6 / (390.0 * 9.8066), h = 1.0 / 50;
  double worst = 0;
  for (const auto& row : t.rows) {
    // The fuel used may pass a tank's capacity by part of a step's flow; the file's
    // remaining fraction is limited to [0, 1] (its minValue / maxValue).
    const double want = row[cs] > 0.5 ? 99000.0 - std::min(row[c2], 80000.0) : 314000.0 - std::min(row[c1], 180000.0);
    worst = std::max(worst, std::fabs(row[cm] - want) / want);
    if (row[ct] <= 37.0) CHECK(row[c1] == Approx(mdot1 * row[ct]).margin(1e-6));
  }
  CHECK(worst < 1e-12);
  const auto& last = t.rows.back();
  CHECK(last[c1] >= 180000.0);
  CHECK(last[c1] < 180000.0 + mdot1 * h);
  CHECK(last[c2] >= 80000.0);
  CHECK(last[c2] < 80000.0 + mdot2 * h);
  CHECK(last[cth] == 0.0);
  CHECK(last[cm] == Approx(19000.0).margin(mdot2 * h));  // stage 2's burnout mass
  CHECK(last[ch] * 0.3048 > 100e3);
  fs::remove_all(out);
}

namespace {
struct Staging {
  double t_burnout = -1, t_staged = -1;
  int steps = 0, before = 0, after = 0;  // steps checked before and after staging
  double worst_cd = 0;                   // |CD - the active data set's CD|, relative
  bool thrust_ok = true;
  double cd1_at_staging = 0, cd2_at_staging = 0;
};
// Flies the two-stage diagram 0..t_end s (RK4, 50 Hz) with stage 1's usable fuel cap1_kg,
// checking at every step the drag coefficient against the data set staging says is active
// (each file's model evaluated here at the step's alpha and beta) and the thrust against
// the stage that should fire.
Staging fly_staging(double cap1_kg, double t_end) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(ARFDS_SOURCE_DIR) / "models/twostage";
  const auto d = arfds::Diagram::load(dir / "twostage.yaml");
  const auto m1 = arfds::daveml::Model::load((dir / "twostage_aero.dml").string());
  const auto m2 = arfds::daveml::Model::load((dir / "twostage_stage2_aero.dml").string());
  std::vector<double> s1(m1.scratch_size()), s2(m2.scratch_size());
  m1.reset(s1.data());
  m2.reset(s2.data());
  auto cd = [](const arfds::daveml::Model& m, std::vector<double>& s, double a, double b) {
    s[*m.find("alpha")] = a;
    s[*m.find("beta")] = b;
    m.evaluate(s.data());
    return s[*m.find("totalCoefficientOfDrag")];
  };
  arfds::Simulation sim(d);
  const std::pair<const char*, double> ic[] = {
      {"body.ic_lat_gd_deg", 28.5}, {"body.ic_lon_deg", -80.6}, {"body.ic_height_ft", 10.0}, {"body.ic_pitch_deg", 89.5},
      {"body.ic_yaw_deg", 90.0},    {"cap1.value", cap1_kg}};
  for (const auto& [k, v] : ic) sim.set_param(k, v);
  sim.options().scheme = arfds::Scheme::RK4;
  sim.options().steps_per_second = 50;
  Staging w;
  sim.set_observer([&](const arfds::Simulation& x) {
    const double t = x.time(), a = x.signal("body.alpha_deg"), b = x.signal("body.beta_deg");
    const bool staged = x.signal("staged") > 0.5, burnt = x.signal("used1_kg") >= cap1_kg;
    if (burnt && w.t_burnout < 0) w.t_burnout = t;
    if (staged && w.t_staged < 0) {
      w.t_staged = t;
      w.cd1_at_staging = cd(m1, s1, a, b);
      w.cd2_at_staging = cd(m2, s2, a, b);
    }
    const double want = staged ? cd(m2, s2, a, b) : cd(m1, s1, a, b);
    w.worst_cd = std::max(w.worst_cd, std::fabs(x.signal("cd") - want) / want);
    const double thrust = x.signal("prop.thrust");
    w.thrust_ok = w.thrust_ok && (staged ? thrust == 5.0e6 : burnt ? thrust == 0.0 : thrust == 17.0e6);
    ++w.steps;
    (staged ? w.after : w.before) += 1;
  });
  sim.start();
  sim.run_until(t_end);
  return w;
}
}  // namespace

TEST_CASE("two-stage staging is an event: separation after stage-1 burnout switches the aerodynamic data set",
          "[daveml][twostage]") {
  const double mdot1 = 17.0e6 / (360.0 * 9.8066), h = 1.0 / 50, coast = 22.6;
  for (const double cap1 : {180000.0, 150000.0}) {  // a smaller tank: an earlier burnout, an earlier staging
    const Staging w = fly_staging(cap1, 70.0);
    std::printf("stage 1 of %.0f kg: burnout at %.2f s (flow: %.3f s), separation at %.2f s; CD %.3f -> %.3f; "
                "|CD - active data set| %.2g over %d steps\n",
                cap1, w.t_burnout, cap1 / mdot1, w.t_staged, w.cd1_at_staging, w.cd2_at_staging, w.worst_cd, w.steps);
    CHECK(w.t_burnout >= cap1 / mdot1);
    CHECK(w.t_burnout <= cap1 / mdot1 + h + 1e-9);
    CHECK(w.t_staged - w.t_burnout >= coast - h - 1e-9);
    CHECK(w.t_staged - w.t_burnout <= coast + h + 1e-9);
    CHECK(w.before > 100);
    CHECK(w.after > 100);
    CHECK(w.worst_cd < 1e-14);  // the stack's data before separation, the upper stage's after
    CHECK(w.cd2_at_staging > 1.5 * w.cd1_at_staging);  // the two data sets differ where they switch
    CHECK(w.thrust_ok);  // 17 MN while stage 1 has fuel, nothing in the coast, 5 MN from separation
  }
}
