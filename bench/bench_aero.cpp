// One full aerodynamic evaluation: every data-base lookup (36 tables), the
// viscous-interaction model, the RCS interference moments and the total
// coefficient, force and moment equations.
#include <benchmark/benchmark.h>

#include "bench/build_context.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include <yaml-cpp/yaml.h>

#include "models/physics/aero_database.hpp"
#include "models/physics/aero_forces.hpp"
#include "models/physics/aero_yaml.hpp"
#include "models/physics/aero_vehicle.hpp"
#include "models/physics/rcs_interference.hpp"
#include "models/physics/viscous_interaction.hpp"

namespace {

const std::string kVehicle = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/vehicle.yaml";

// The data base benchmarks' flight condition: Mach 18.3, body flap -11.7 deg (alpha is swept).
arfds::FlightCondition hypersonic() {
  arfds::FlightCondition fc;
  fc[arfds::FlightVar::Mach] = 18.3;
  fc[arfds::FlightVar::DbfDeg] = -11.7;
  return fc;
}

void BM_AeroFullEvaluation(benchmark::State& state) {
  using namespace arfds;
  const AeroDatabase db = AeroDatabase::load(kVehicle);
  const AeroVehicle v = AeroVehicle::load(kVehicle);
  const RcsInterference rcs = RcsInterference::load(kVehicle);
  const ViscousConstants vk = ViscousConstants::from_node(aero_yaml::load_file(kVehicle), kVehicle);
  AeroForceConstants k;
  k.s_ft2 = v.s_ft2;
  k.chord_ft = v.chord_ft;
  k.span_ft = v.span_ft;
  k.mass_slug = v.mass_slug();
  k.yoff_ft = v.yoff_ft;
  const AeroGains g;
  FlightCondition fc;
  fc[FlightVar::Mach] = 18.3;
  fc[FlightVar::AlphaDeg] = 34.1;
  fc[FlightVar::DeDeg] = -3.2;
  fc[FlightVar::DsbDeg] = 0.0;
  fc[FlightVar::DbfDeg] = -11.7;
  fc[FlightVar::DelDeg] = -2.9;
  fc[FlightVar::DerDeg] = -3.5;
  AeroCoefficients c;
  AeroForceOutputs o;
  double alpha = 34.1;
  for (auto _ : state) {
    alpha += 1e-9;  // defeat hoisting
    fc[FlightVar::AlphaDeg] = alpha;
    db.evaluate(fc, c);
    const double sinalp = std::sin(alpha * 0.0174533), cosalp = std::cos(alpha * 0.0174533);
    ViscousInputs vi{18.3, 18300.0, 2.0e-7, 420.0, 1.5e6, sinalp, cosalp,
                     c[AeroCoef::CL], c[AeroCoef::CD]};
    const ViscousResult vr = viscous_interaction(vk, vi, false);
    const RcsJetCounts n{1, 0, 0, 2, 1, 0};
    const RcsMoments m = rcs.moments(n, rcs.factors(12.0, 18.3));
    AeroForceInputs in;
    in.qbar_psf = 12.0;
    in.v_fps = 18300.0;
    in.sin_alpha = sinalp;
    in.cos_alpha = cosalp;
    in.beta_rad = 0.002;
    in.p_radps = 0.01;
    in.delta_a_deg = 0.3;
    in.clv = vr.clv;
    in.cdv = vr.cdv;
    in.cmv = vr.cmv;
    in.emx_ftlbf = m.emx_ftlbf;
    in.emy_ftlbf = m.emy_ftlbf;
    in.emz_ftlbf = m.emz_ftlbf;
    aero_forces_moments(c, g, k, in, o);
    benchmark::DoNotOptimize(o);
  }
}
BENCHMARK(BM_AeroFullEvaluation);

void BM_AeroDatabaseOnly(benchmark::State& state) {
  using namespace arfds;
  const AeroDatabase db = AeroDatabase::load(kVehicle);
  FlightCondition fc = hypersonic();
  AeroCoefficients c;
  double alpha = 34.1;
  for (auto _ : state) {
    alpha += 1e-9;
    fc[FlightVar::AlphaDeg] = alpha;
    db.evaluate(fc, c);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_AeroDatabaseOnly);

// The aero_database block's per-pass path: searches from the last pass's
// segments, each coefficient written straight to its signal slot.
void BM_AeroDatabasePerPass(benchmark::State& state) {
  using namespace arfds;
  const AeroDatabase db = AeroDatabase::load(kVehicle);
  FlightCondition fc = hypersonic();
  AeroDatabase::Located located{};
  std::uint32_t slot[AeroDatabase::kMaxLanes];
  for (std::size_t i = 0; i < db.lane_count(); ++i) slot[i] = static_cast<std::uint32_t>(db.lane_coef(i));
  AeroCoefficients c;
  double alpha = 34.1;
  for (auto _ : state) {
    alpha += 1e-9;
    fc[FlightVar::AlphaDeg] = alpha;
    db.evaluate(fc, located, c.v.data(), slot, nullptr);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_AeroDatabasePerPass);

}  // namespace

BENCHMARK_MAIN();
