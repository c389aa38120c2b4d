// Physics micro-benchmarks: one atmosphere evaluation and one equations-of-motion
// derivative evaluation (kinematics + derivatives), at the listing's entry interface.
#include <benchmark/benchmark.h>

#include "bench/build_context.hpp"

#include "models/physics/atmosphere.hpp"
#include "models/physics/eom.hpp"
#include "models/physics/initial_conditions.hpp"

using namespace arfds::physics;

static void BM_Atmosphere1962(benchmark::State& st) {
  double z = 0.0;
  for (auto _ : st) {
    z = z > 120000.0 ? 0.0 : z + 997.0;  // sweep the layers
    benchmark::DoNotOptimize(us1962(z));
  }
}
BENCHMARK(BM_Atmosphere1962);

static void BM_Atmosphere1962Listing(benchmark::State& st) {
  double z = 0.0;
  for (auto _ : st) {
    z = z > 120000.0 ? 0.0 : z + 997.0;
    benchmark::DoNotOptimize(us1962_atmos3(z));
  }
}
BENCHMARK(BM_Atmosphere1962Listing);

static void BM_EomDerivative(benchmark::State& st) {
  const EarthModel e = earth_preset("arfds_oblate");
  const MassProperties m = MassProperties::from(182986.0 / kLbmPerSlug, 759000, 5765000, 5912000, 0, 131000, 0);
  ListingInitialConditions ic;
  ic.altitude_ft = 400000; ic.lat_gc_deg = 47.84; ic.lon_deg = 17.2; ic.v_relative_ft_s = 26046;
  ic.gamma_deg = -0.84; ic.psi_e_deg = 336.72; ic.alpha_deg = 34.25; ic.phi_deg = -15;
  RigidBodyState x = state_from_listing_ic(e, ic);
  const BodyLoads loads{-1000, 50, -20000, 100, -5000, 30};
  RigidBodyState xd;
  double t = 0;
  for (auto _ : st) {
    Kinematics k;
    compute_kinematics(e, x, t, {0, 0, 0}, nullptr, k);
    compute_derivatives(m, x, k, loads, xd);
    benchmark::DoNotOptimize(xd);
    t += 1e-9;
  }
}
BENCHMARK(BM_EomDerivative);

static void BM_GeodeticOutputs(benchmark::State& st) {
  const EarthModel e = earth_preset("wgs84");
  GeodeticInitialConditions ic;
  ic.lat_gd_deg = 47; ic.height_ft = 300000;
  const RigidBodyState x = state_from_geodetic_ic(e, ic);
  Kinematics k;
  compute_kinematics(e, x, 0, {}, nullptr, k);
  for (auto _ : st) benchmark::DoNotOptimize(compute_geodetic(e, x, 0, k));
}
BENCHMARK(BM_GeodeticOutputs);

BENCHMARK_MAIN();
