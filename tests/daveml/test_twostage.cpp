// The two-stage rocket built from NASA's DAVE-ML files (models/twostage) flown by its Lua
// scenario: the scenario itself fails unless the final orbit's perigee (from the inertial
// state, two-body) is above 100 km; here its record shows the mass history matching the
// propellant used: mass = 314,000 kg - stage-1 fuel before staging, 99,000 kg - stage-2 fuel
// after; each stage's fuel used = its constant flow x burn time, stopping at the tank's
// capacity within one step's flow.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "../physics/csv_reader.hpp"
#include "engine/scenario_host.hpp"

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
