// The aero blocks wired in a diagram: aero_database -> viscous_interaction ->
// aero_forces, with rcs_moments. Checks the wiring against the library functions,
// a gain set by run-parameter name, and propellant integrated over time.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../common/alloc_counter.hpp"  // the one file of test_physics that counts operator new
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"
#include "engine/kernel/block.hpp"
#include "models/physics/aero_database.hpp"
#include "models/physics/aero_forces.hpp"

using namespace arfds;

namespace {

const std::string kVehicle = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/vehicle.yaml";

// The aero_database block `db` on the diagram inputs of the same names (YAML list entry).
std::string db_block() {
  return R"(  - name: db
    type: aero_database
    inputs: {mach: mach, alpha_deg: alpha_deg, de_deg: de_deg, dsb_deg: dsb_deg, dbf_deg: dbf_deg,
             del_deg: del_deg, der_deg: der_deg}
    params: {vehicle: )" + kVehicle + R"(}
)";
}

std::string diagram_yaml() {
  std::string coefs;
  for (std::size_t c = 0; c + 1 < kAeroCoefCount; ++c) {  // all but CHQ
    const std::string n(kAeroCoefNames[c]);
    coefs += (c ? ", " : "") + n + ": db." + n;
  }
  return R"(
inputs: [mach, alpha_deg, de_deg, dsb_deg, dbf_deg, del_deg, der_deg, qbar, V, alpha, beta,
         p, q, r, da, dr, rho, T, mu, rolp, roln, pitp, pitn, yawp, yawn]
parameters:
  GCNB: {value: 1.0, unit: "-", doc: gain on Cn_beta}
blocks:
)" + db_block() + R"(  - name: visc
    type: viscous_interaction
    inputs: {mach: mach, V_fps: V, rho_slugft3: rho, T_amb_R: T, mu_slugfts: mu, alpha_rad: alpha,
             CL: db.CL, CD: db.CD}
    params: {vehicle: )" + kVehicle + R"(}
  - name: rcs
    type: rcs_moments
    rate: step
    inputs: {ROLP: rolp, ROLN: roln, PITP: pitp, PITN: pitn, YAWP: yawp, YAWN: yawn,
             qbar_psf: qbar, mach: mach}
    params: {vehicle: )" + kVehicle + R"(}
  - name: f
    type: aero_forces
    inputs: {)" + coefs + R"(, qbar_psf: qbar, V_fps: V, alpha_rad: alpha, beta_rad: beta,
             p_radps: p, q_radps: q, r_radps: r, delta_a_deg: da, delta_r_deg: dr,
             CLV: visc.CLV, CDV: visc.CDV, CMV: visc.CMV, EMX: rcs.EMX, EMY: rcs.EMY, EMZ: rcs.EMZ}
    params: {vehicle: )" + kVehicle + R"(, GCNB: GCNB}
)";
}

void set_flight(Simulation& sim) {
  const double alpha_deg = 34.0, beta_deg = 0.8;
  const std::pair<const char*, double> v[] = {
      {"mach", 20.0}, {"alpha_deg", alpha_deg}, {"de_deg", -3.0}, {"dsb_deg", 0.0},
      {"dbf_deg", -11.7}, {"del_deg", -1.0}, {"der_deg", -5.0}, {"qbar", 12.0}, {"V", 20000.0},
      {"alpha", alpha_deg * M_PI / 180.0}, {"beta", beta_deg * M_PI / 180.0}, {"p", 0.01},
      {"q", 0.0}, {"r", -0.005}, {"da", 2.0}, {"dr", 0.0}, {"rho", 1.2e-7}, {"T", 420.0},
      {"mu", 3.1e-7}, {"rolp", 0}, {"roln", 0}, {"pitp", 0}, {"pitn", 0}, {"yawp", 2}, {"yawn", 0}};
  for (const auto& [name, value] : v) sim.set_input(*sim.diagram().find_signal(name), value);
}

}  // namespace

TEST_CASE("aero blocks: diagram outputs equal the library functions", "[aero][blocks]") {
  auto d = Diagram::load_string(diagram_yaml(), "aero_blocks.yaml");
  Simulation sim(d);
  sim.start();
  set_flight(sim);
  sim.evaluate();
  // The same flight condition through the library directly.
  const AeroDatabase db = AeroDatabase::load(kVehicle);
  FlightCondition fc;
  fc[FlightVar::Mach] = 20.0;
  fc[FlightVar::AlphaDeg] = 34.0;
  fc[FlightVar::DeDeg] = -3.0;
  fc[FlightVar::DsbDeg] = 0.0;
  fc[FlightVar::DbfDeg] = -11.7;
  fc[FlightVar::DelDeg] = -1.0;
  fc[FlightVar::DerDeg] = -5.0;
  AeroCoefficients c;
  db.evaluate(fc, c);
  CHECK(sim.signal("db.CL") == c[AeroCoef::CL]);
  CHECK(sim.signal("db.CHER") == c[AeroCoef::CHER]);
  CHECK(sim.signal("db.CHEL") == c[AeroCoef::CHEL]);
  // Viscous model active at this high-altitude point, and its increment reaches CLT.
  CHECK(sim.signal("visc.VBAR") > 0.007);
  CHECK(sim.signal("visc.CDV") != 0.0);
  CHECK(sim.signal("f.CD1") == Approx(c[AeroCoef::CD] + sim.signal("visc.CDV")).epsilon(1e-14));
  // Two positive yaw jets at 12 psf: EMZ = 28675.5 * 2 * K_N (1.02).
  CHECK(sim.signal("rcs.EMZ") == Approx(28675.5 * 2 * 1.02).epsilon(1e-12));
  // Yaw moment includes it, plus the default YOFF = 0.125 ft transfer -(XOFF*FY - YOFF*FX).
  const double qsb = 12.0 * 2690.0 * 78.056666667;
  const double cn = sim.signal("f.Cn");
  CHECK(sim.signal("f.N") == Approx(qsb * cn + sim.signal("rcs.EMZ") + 0.125 * sim.signal("f.Fx")).epsilon(1e-12));
  CHECK(sim.signal("f.ACCEL") > 0.0);
}

namespace {
// The diagram with SINALP/COSALP from two trig blocks wired into visc and f (as orbiter.yaml
// does); `which` picks the ports: "both", or "sin" alone (a load error).
std::string wired_sin_cos_yaml(const std::string& which) {
  std::string y = diagram_yaml();
  const std::string alpha_port = "alpha_rad: alpha,", blocks = "blocks:\n";
  const std::string ports = which == "both" ? " sin_alpha: sa, cos_alpha: ca," : " sin_alpha: sa,";
  for (std::size_t at = 0; (at = y.find(alpha_port, at)) != std::string::npos;) {
    at += alpha_port.size();
    y.insert(at, ports);
  }
  y.insert(y.find(blocks) + blocks.size(),
           "  - {name: sa, type: trig, inputs: {u: alpha}, params: {fn: sin}}\n"
           "  - {name: ca, type: trig, inputs: {u: alpha}, params: {fn: cos}}\n");
  return y;
}
}  // namespace

TEST_CASE("aero blocks: sin_alpha/cos_alpha wired give the same bits as alpha_rad alone", "[aero][blocks]") {
  auto plain = Diagram::load_string(diagram_yaml(), "aero_blocks.yaml");
  auto wired = Diagram::load_string(wired_sin_cos_yaml("both"), "aero_wired.yaml");
  Simulation a(plain), b(wired);
  a.start();
  b.start();
  set_flight(a);
  set_flight(b);
  a.evaluate();
  b.evaluate();
  REQUIRE(b.signal("visc.VBAR") > 0.007);  // the viscous increments use sin/cos here
  for (const char* s : {"visc.CLV", "visc.CDV", "f.Fx", "f.Fz", "f.M", "f.N", "f.ACCEL", "f.ax", "f.az"})
    CHECK(b.signal(s) == a.signal(s));
  CHECK(b.signal("f.Fx") != 0.0);
  // One of the pair alone is a load error naming the block and the two ports.
  try {
    Diagram::load_string(wired_sin_cos_yaml("sin"), "aero_half.yaml");
    FAIL("no error");
  } catch (const LoadError& e) {
    const std::string m = e.what();
    CHECK(m.find("aero_half.yaml:") != std::string::npos);
    CHECK(m.find("'visc'") != std::string::npos);
    CHECK(m.find("sin_alpha and cos_alpha go together") != std::string::npos);
  }
}

TEST_CASE("aero blocks: GCNB set by name doubles the Cn_beta contribution", "[aero][blocks]") {
  auto d = Diagram::load_string(diagram_yaml(), "aero_blocks.yaml");
  double n[3];
  for (int k = 0; k < 3; ++k) {
    Simulation sim(d);
    sim.set_param("GCNB", double(k));
    sim.start();
    set_flight(sim);
    sim.evaluate();
    n[k] = sim.signal("f.N");
  }
  const AeroDatabase db = AeroDatabase::load(kVehicle);
  FlightCondition fc;
  fc[FlightVar::Mach] = 20.0;
  fc[FlightVar::AlphaDeg] = 34.0;
  const double cnb = db.evaluate(AeroCoef::CNB, fc);
  const double term = 12.0 * 2690.0 * 78.056666667 * cnb * 0.8;  // qbar S b CNB beta_deg
  CHECK(n[1] - n[0] == Approx(term).epsilon(1e-9));
  CHECK(n[2] - n[0] == Approx(2.0 * term).epsilon(1e-9));
}

TEST_CASE("aero blocks: FUELUSE grows by TISPH x jets x time", "[rcs][blocks]") {
  auto d = Diagram::load_string(diagram_yaml(), "aero_blocks.yaml");
  Simulation sim(d);
  sim.options().steps_per_second = 25.0;
  sim.start();
  set_flight(sim);
  sim.run_until(1.0);
  sim.evaluate();
  const double f1 = sim.signal("rcs.FUELUSE");
  sim.run_until(3.0);
  sim.evaluate();
  const double f3 = sim.signal("rcs.FUELUSE");
  // Two jets for 2 s at 750 lbf / 242 s per jet.
  CHECK(f3 - f1 == Approx(750.0 / 242.0 * 2.0 * 2.0).epsilon(1e-9));
  CHECK(f1 > 0.0);
}

namespace {
// The message of the load error of an rcs_moments block (line 4 of "bad.yaml") reading
// `vehicle`; "" when the diagram loads.
std::string rcs_load_error(const std::string& vehicle) {
  const std::string yaml = R"(
inputs: [u]
blocks:
  - {name: rcs, type: rcs_moments, inputs: {ROLP: u, ROLN: u, PITP: u, PITN: u, YAWP: u, YAWN: u, qbar_psf: u, mach: u},
     params: {vehicle: )" + vehicle + R"(}}
)";
  try {
    Diagram::load_string(yaml, "bad.yaml");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("aero blocks: a missing vehicle file is a load error naming the block", "[aero][blocks]") {
  const std::string m = rcs_load_error("/nonexistent/vehicle.yaml");
  CHECK_THAT(m, Catch::Contains("bad.yaml:4") && Catch::Contains("'rcs'") &&
                    Catch::Contains("/nonexistent/vehicle.yaml"));
}

TEST_CASE("aero blocks: clamped data-base lookups are summarized per table", "[aero][blocks][clamps]") {
  auto d = Diagram::load_string(diagram_yaml(), "aero_blocks");
  Simulation sim(d);
  sim.options().steps_per_second = 10.0;
  set_flight(sim);
  // Mach 40 lies above every table's Mach range; alpha, the deflections inside.
  sim.set_input(*d->find_signal("mach"), 40.0);
  sim.start();
  sim.run_until(0.5);  // major passes at t = 0, 0.1, ..., 0.5: 6
  std::vector<Finding> found;
  for (const auto& b : d->blocks()) b->summarize(sim.context(), found);
  const AeroDatabase db = AeroDatabase::load(kVehicle);
  std::size_t tables = 0;
  for (const auto& f : found) {
    INFO(f.what);
    CHECK(f.block == "db");
    CHECK(f.count == 6);
    CHECK(f.first_t_s == 0.0);
    REQUIRE(f.axes.size() >= 2);
    CHECK(f.axes[0].name == "mach");
    // The excess is 40 minus that table's own last Mach breakpoint, read from the table.
    const std::string coef = f.what.substr(7, f.what.find('\'', 7) - 7);
    const auto id = aero_coef_from_name(coef);
    REQUIRE(id);
    CHECK(f.axes[0].above == Approx(40.0 - db.table(*id).breakpoints(0).back()));
    CHECK(f.axes[0].below == 0.0);
    for (std::size_t a = 1; a < f.axes.size(); ++a) CHECK(f.axes[a].above + f.axes[a].below == 0.0);
    ++tables;
  }
  CHECK(tables == kAeroCoefCount);  // every table has a Mach axis
}

TEST_CASE("aero blocks: the data base allocates nothing per step, clamped or not", "[aero][blocks][alloc]") {
  if (!arfds::test::kAllocCounting) {
    WARN("SKIPPED: allocation counting is off under AddressSanitizer (the normal build checks it)");
    return;
  }
  const std::string yaml = R"(
inputs: [mach, alpha_deg, de_deg, dsb_deg, dbf_deg, del_deg, der_deg]
blocks:
)" + db_block() + R"()";
  auto d = Diagram::load_string(yaml, "aero_alloc.yaml");
  for (double mach : {20.0, 40.0}) {  // inside; above every table (the clamp records)
    Simulation sim(d);
    sim.options().scheme = Scheme::RK4;  // minor passes too
    sim.start();
    sim.set_input(*d->find_signal("mach"), mach);
    sim.set_input(*d->find_signal("alpha_deg"), 34.0);
    sim.step();
    const std::uint32_t de = *d->find_signal("de_deg");
    arfds::test::g_allocs = 0;
    arfds::test::g_counting = true;
    for (int i = 0; i < 50; ++i) {
      sim.set_input(de, -3.0 + 0.1 * i);  // a moving input
      sim.step();
    }
    arfds::test::g_counting = false;
    CHECK(arfds::test::g_allocs.load() == 0);
    CHECK(sim.signal("db.CL") != 0.0);
  }
}

TEST_CASE("aero blocks: a YAML mistake in the vehicle file names the vehicle file's line", "[aero][blocks]") {
  // The four aero blocks read one vehicle file (parsed once per load); a syntax error in it
  // is reported at its own file and line, inside the message of the block that read it.
  const auto dir = std::filesystem::temp_directory_path() / "arfds_vehicle_syntax_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "vehicle.yaml";
  std::ofstream(file) << "aero:\n  directory: .\n  coefficients: [1, 2]]\nweight_lb: 1\n";
  const std::string m = rcs_load_error(file.string());
  CHECK_THAT(m, Catch::Contains("bad.yaml:4") && Catch::Contains("'rcs'") &&
                    Catch::Contains(file.string() + ":3"));
  std::filesystem::remove_all(dir);
}
