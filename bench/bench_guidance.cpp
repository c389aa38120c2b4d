// One entry-guidance pass (guidance::step, listing 002100-003646) in each phase, from the
// same state every iteration. Each pass's input waits for the previous pass's output (a
// zero-valued dependence), so the time is the pass's latency, as in the simulation, where
// the next pass's state depends on this one's commands; without it the processor would
// overlap consecutive passes. Run: ./build/bench_guidance
#include <benchmark/benchmark.h>

#include "bench/build_context.hpp"

#include <cmath>
#include <string>

#include "models/orbiter/entry_guidance.hpp"

namespace arfds::guidance {
namespace {

const Constants& constants() {
  static const Constants k =
      load_constants(std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/guidance.yaml");
  return k;
}

// Near the listing's trajectory at speed v (ft/s): above 20,000 ft/s at the entry point
// (000457-000461), else about 1,500 nmi from the runway; L/D 1.25.
Inputs inputs_at(double v_fps, double h_ft) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  Inputs in{};
  in.v_fps = v_fps;
  in.vinert_fps = v_fps + 1200.0;
  in.ha_ft = h_ft;
  in.hadot_fps = -150.0;
  in.reh_ft = 20902910.0 + h_ft;
  const bool entry = v_fps > 20000.0;
  in.sin_gclat = std::sin((entry ? 47.84 : 40.0) * kDeg);
  in.cos_gclat = std::cos((entry ? 47.84 : 40.0) * kDeg);
  in.rlon_rad = (entry ? 17.2 : -150.0) * kDeg;
  in.psie_rad = (entry ? 336.72 - 360.0 : 60.0) * kDeg;
  in.gamma_rad = -0.01;
  in.ccl1 = 0.75;
  in.ccd1 = 0.6;
  in.cy_side = 0.0;
  in.qso_fps2 = 40.0;
  return in;
}

// state.range(0): V in ft/s; the phase the guidance settles in is reported.
void BM_GuidancePass(benchmark::State& state) {
  const Constants& k = constants();
  const double v = static_cast<double>(state.range(0));
  const Inputs in0 = inputs_at(v, v > 20000 ? 240000.0 : (v > 9000 ? 180000.0 : 120000.0));
  State s0{};
  reset(k, s0, 0, 0);
  Outputs o{};
  for (int i = 0; i < 5; ++i) step(k, s0, in0, o);  // past the phase switches
  Inputs in = in0;
  double chain = 0.0;
  for (auto _ : state) {
    State s = s0;
    in.v_fps = in0.v_fps + chain;  // chain is 0: a dependence, not a change
    step(k, s, in, o);
    chain = o.phicm_deg * 0.0;
    benchmark::DoNotOptimize(chain);
  }
  state.counters["phase"] = o.islect;
}
BENCHMARK(BM_GuidancePass)->Arg(24000)->Arg(19000)->Arg(12000)->Arg(6000);

}  // namespace
}  // namespace arfds::guidance

BENCHMARK_MAIN();
