// Changing mass and propulsion: the rocket_engine block against the rocket equation
// (constant thrust and mass flow, vacuum, no gravity: dv = Isp g0 ln(m0/m1)), its burnout,
// tables and moment about the CG; and NASA's two-stage rocket files (twostage_prop.dml,
// twostage_inertia.dml) giving a mass history equal to the initial mass less the propellant
// the engine model says it burned.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "daveml_test_util.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;

namespace {
const double kG0 = 9.80665 / 0.3048;  // ft/s^2
const char* kRocket = R"Y(diagram: rocket
blocks:
  - {name: eng, type: rocket_engine, inputs: {propellant_slug: prop}, params: {thrust_lbf: 50000, isp_s: 300, x_ft: -10, y_ft: 0.5, z_ft: -0.2}}
  - {name: burn, type: gain, inputs: {u: eng.mdot_slug_s}, params: {k: -1}}
  - {name: prop, type: integrator, inputs: {u: burn}, params: {initial: 400}}
  - {name: dry, type: constant, params: {value: 600}}
  - {name: mass, type: sum, inputs: [dry, prop]}
  - {name: acc, type: divide, inputs: {a: eng.Fx_lbf, b: mass}}
  - {name: v, type: integrator, inputs: {u: acc}}
)Y";
}  // namespace

TEST_CASE("point-mass rocket: constant thrust and mass flow give the rocket equation", "[propulsion]") {
  Simulation s(Diagram::load_string(kRocket));
  s.options().scheme = Scheme::RK4;
  s.options().steps_per_second = 100;
  s.start();
  s.run_until(20.0);
  const double mdot = 50000.0 / (300.0 * kG0);
  const double m1 = 1000.0 - mdot * 20.0;
  CHECK(s.signal("prop") == Approx(400.0 - mdot * 20.0).epsilon(1e-12));
  const double dv = 300.0 * kG0 * std::log(1000.0 / m1);
  CHECK(std::fabs(s.signal("v") - dv) <= 1e-9 * dv);
  // The thrust's moment about the CG: r x (T, 0, 0) with r = (-10, 0.5, -0.2) ft.
  CHECK(s.signal("eng.M_ftlbf") == Approx(-0.2 * 50000.0));
  CHECK(s.signal("eng.N_ftlbf") == Approx(-0.5 * 50000.0));
  CHECK(s.signal("eng.L_ftlbf") == 0.0);
}

TEST_CASE("burnout: the engine stops when the propellant is used up", "[propulsion]") {
  Simulation s(Diagram::load_string(kRocket));
  s.options().scheme = Scheme::RK4;
  s.options().steps_per_second = 100;
  s.start();
  s.run_until(100.0);  // burnout at 400 / mdot = 77.2 s
  const double mdot = 50000.0 / (300.0 * kG0);
  CHECK(s.signal("eng.thrust_lbf") == 0.0);
  CHECK(s.signal("prop") <= 0.0);
  CHECK(s.signal("prop") > -mdot * 0.01);  // within the step that crossed zero
  const double dv = 300.0 * kG0 * std::log(1000.0 / 600.0);
  CHECK(s.signal("v") == Approx(dv).epsilon(1e-3));
}

TEST_CASE("rocket_engine tables in time and altitude, throttle and enable", "[propulsion]") {
  const auto dir = std::filesystem::temp_directory_path() / ("arfds_eng_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "thrust.csv") << "time_s,value\n0,1000\n10,2000\n";
  std::ofstream(dir / "isp.csv") << "altitude_ft,value\n0,250\n100000,350\n";
  std::ofstream(dir / "e.yaml") << "diagram: e\nblocks:\n"
      "  - {name: h, type: constant, params: {value: 50000}}\n"
      "  - {name: thr, type: constant, params: {value: 0.5}}\n"
      "  - {name: on, type: step, params: {time: 8, initial: 1, final: 0}}\n"
      "  - {name: eng, type: rocket_engine, inputs: {altitude_ft: h, throttle: thr, enable: on},"
      " params: {thrust_file: thrust.csv, isp_file: isp.csv, ignition_s: 2}}\n";
  Simulation s(Diagram::load(dir / "e.yaml"));
  s.options().steps_per_second = 10;
  s.start();
  s.evaluate();
  CHECK(s.signal("eng.thrust_lbf") == 0.0);  // before ignition
  s.run_until(7.0);                          // 5 s after ignition: 1500 lbf x throttle 0.5
  CHECK(s.signal("eng.thrust_lbf") == Approx(750.0));
  CHECK(s.signal("eng.mdot_slug_s") == Approx(750.0 / (300.0 * kG0)));
  s.run_until(9.0);  // staged off by `enable`
  CHECK(s.signal("eng.thrust_lbf") == 0.0);
  CHECK(s.signal("eng.mdot_slug_s") == 0.0);
  std::ofstream(dir / "bad.yaml") << "diagram: b\nblocks:\n"
      "  - {name: eng, type: rocket_engine, params: {thrust_file: isp.csv, isp_s: 300}}\n";
  CHECK_THROWS_WITH(Diagram::load(dir / "bad.yaml"), Catch::Contains("altitude_ft"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("two-stage rocket (DAVE-ML): mass = liftoff mass - propellant burned", "[propulsion][daveml]") {
  const std::string d = test::daveml_dir();
  const auto diag = Diagram::load_string("diagram: t\nblocks:\n"
      "  - {name: one, type: constant, params: {value: 1}}\n"
      "  - {name: prop, type: daveml, params: {file: \"" + d + "/twostage_prop.dml\"}, inputs: {stg1firing: one}}\n"
      "  - {name: used, type: integrator, inputs: {u: prop.mdot}}\n"
      "  - {name: inertia, type: daveml, params: {file: \"" + d + "/twostage_inertia.dml\"}, inputs: {stg1fuelUsed: used}}\n");
  Simulation s(diag);
  s.options().scheme = Scheme::RK4;
  s.options().steps_per_second = 10;
  s.start();
  const double mdot = 17.0e6 / (360.0 * 9.8066);  // the file's g0
  for (double t : {10.0, 20.0, 35.0}) {  // stage 1's 180,000 kg last 37.4 s
    s.run_until(t);
    CHECK(s.signal("used") == Approx(mdot * t).epsilon(1e-12));
    CHECK(s.signal("inertia.XMASS") == Approx(314000.0 - s.signal("used")).epsilon(1e-12));
  }
}

TEST_CASE("moment_transfer: moments about the aerodynamic reference point moved to the CG", "[propulsion][frames]") {
  // Lift (body -z) of 1000 lbf with the CG 1 ft ahead of the reference point: a nose-down
  // 1000 ft-lbf about the CG; a side force of 200 lbf with the CG 0.5 ft below the
  // reference: roll moment r x F with r = (0, 0, -0.5) -> L = -ry Fz... = 0.5 * 200 = +100.
  const auto d = Diagram::load_string(R"Y(diagram: t
blocks:
  - {name: fx, type: constant, params: {value: 0}}
  - {name: fy, type: constant, params: {value: 200}}
  - {name: fz, type: constant, params: {value: -1000}}
  - {name: m0, type: constant, params: {value: 50}}
  - {name: dz, type: constant, params: {value: 0.5}}
  - {name: mt, type: moment_transfer, inputs: {Fx_lbf: fx, Fy_lbf: fy, Fz_lbf: fz, L_ftlbf: m0, M_ftlbf: m0, N_ftlbf: m0, dz_ft: dz},
     params: {dx_ft: 1.0}}
)Y");
  Simulation s(d);
  s.evaluate();
  // r = -(1, 0, 0.5); r x F = (ry Fz - rz Fy, rz Fx - rx Fz, rx Fy - ry Fx)
  CHECK(s.signal("mt.L_ftlbf") == Approx(50 + (0 * -1000 - (-0.5) * 200)));
  CHECK(s.signal("mt.M_ftlbf") == Approx(50 + ((-0.5) * 0 - (-1.0) * (-1000))));
  CHECK(s.signal("mt.N_ftlbf") == Approx(50 + ((-1.0) * 200 - 0 * 0)));
  CHECK(s.signal("mt.M_ftlbf") == Approx(50 - 1000));  // nose down: the CG ahead is stabilising
  CHECK(s.signal("mt.Fz_lbf") == -1000);
}

TEST_CASE("two-stage rocket staging: stage 1 burns out, the vehicle drops to stage 2's mass", "[propulsion][daveml]") {
  // Stage 1 fires while its fuel lasts (180,000 kg at 17 MN, Isp 360 s: 37.4 s); staging at
  // 40 s sets stagedFlag and lights stage 2 (5 MN, Isp 390 s: 80,000 kg last 61.2 s).
  // twostage_inertia.dml then gives stage 2's mass, 99,000 kg less the stage-2 fuel burned.
  const std::string dir = test::daveml_dir();
  const auto diag = Diagram::load_string("diagram: t\nblocks:\n"
      "  - {name: cap1, type: constant, params: {value: 180000}}\n"
      "  - {name: s1on, type: compare, inputs: {a: used1, b: cap1}, params: {op: lt}}\n"
      "  - {name: staged, type: step, params: {time: 40}}\n"
      "  - {name: s1, type: switch, inputs: {cond: s1on, a: one, b: zero}}\n"
      "  - {name: one, type: constant, params: {value: 1}}\n"
      "  - {name: zero, type: constant, params: {value: 0}}\n"
      "  - {name: prop1, type: daveml, params: {file: \"" + dir + "/twostage_prop.dml\"}, inputs: {stg1firing: s1}}\n"
      "  - {name: prop2, type: daveml, params: {file: \"" + dir + "/twostage_prop.dml\"}, inputs: {stg2firing: staged}}\n"
      "  - {name: used1, type: integrator, inputs: {u: prop1.mdot}}\n"
      "  - {name: used2, type: integrator, inputs: {u: prop2.mdot}}\n"
      "  - {name: inertia, type: daveml, params: {file: \"" + dir + "/twostage_inertia.dml\"},"
      " inputs: {stagedFlag: staged, stg1fuelUsed: used1, stg2fuelUsed: used2}}\n");
  Simulation s(diag);
  s.options().scheme = Scheme::RK4;
  s.options().steps_per_second = 10;
  s.start();
  const double mdot1 = 17.0e6 / (360.0 * 9.8066), mdot2 = 5.0e6 / (390.0 * 9.8066);
  s.run_until(30.0);
  CHECK(s.signal("inertia.XMASS") == Approx(314000.0 - mdot1 * 30.0).epsilon(1e-12));
  s.run_until(39.0);  // burnt out (within one step of the 180,000 kg), not yet staged
  CHECK(s.signal("used1") == Approx(180000.0).margin(mdot1 * 0.1));
  CHECK(s.signal("inertia.XMASS") == Approx(134000.0).margin(mdot1 * 0.1));
  s.run_until(100.0);  // staged at 40 s: stage 2 alone, 60 s of its burn
  CHECK(s.signal("used2") == Approx(mdot2 * 60.0).margin(mdot2 * 0.1));
  CHECK(s.signal("inertia.XMASS") == Approx(99000.0 - s.signal("used2")).epsilon(1e-12));
}
