// Linear analysis of the orbiter (docs/linear.md, "Speed"), at t = 1500 s of the nominal
// entry with the guidance commands held: the sampled model with the pitch loop broken at
// the elevon command (68 states), the same plus its margins, and the continuous airframe.
// Run: ./build/bench_linear
#include <benchmark/benchmark.h>

#include "linear/analysis.hpp"

namespace arfds::linear {
namespace {

OperatingPoint& op() {
  static OperatingPoint p = [] {
    OperatingPointSpec s;
    s.at_s = 1500.0;
    s.stop = {"h_ft<70000", "V_fps<1500"};
    s.hold = {"guidance.alpha_cmd_deg", "guidance.bank_cmd_deg"};
    return OperatingPoint(Diagram::load(std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml"), s);
  }();
  return p;
}

void BM_LinearizeOrbiterSampled(benchmark::State& state) {
  for (auto _ : state) {
    const LinearModel m = linearize_discrete(op(), {"autopilot.elevator.dlec.y"}, {"autopilot.elevator.dlec.y"});
    benchmark::DoNotOptimize(m.A.data());
  }
}
BENCHMARK(BM_LinearizeOrbiterSampled)->Unit(benchmark::kMillisecond);

void BM_PitchMarginsOrbiter(benchmark::State& state) {
  for (auto _ : state) {
    const LinearModel m = linearize_discrete(op(), {"autopilot.elevator.dlec.y"}, {"autopilot.elevator.dlec.y"});
    const Margins r = loop_margins(m, 0, 0, 1e-3, 1e3, 400);
    benchmark::DoNotOptimize(r.gain_margin_db);
  }
}
BENCHMARK(BM_PitchMarginsOrbiter)->Unit(benchmark::kMillisecond);

void BM_LinearizeOrbiterContinuous(benchmark::State& state) {
  for (auto _ : state) {
    const LinearModel m = linearize_continuous(op(), {"autopilot.delel_deg", "autopilot.deler_deg"}, {"body.q_deg_s"});
    benchmark::DoNotOptimize(m.A.data());
  }
}
BENCHMARK(BM_LinearizeOrbiterContinuous)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace arfds::linear
BENCHMARK_MAIN();
