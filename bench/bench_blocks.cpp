// Per-step costs of the block library's hot paths (targets: well under 50 ns each).
#include <benchmark/benchmark.h>

#include "bench/build_context.hpp"

#include <string>

#include "blocks/convolution.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"
#include "blocks/modlag.hpp"
#include "blocks/table_nd.hpp"

namespace {

// A 2-D aero lookup (CL vs mach, alpha) at points sweeping the table.
void BM_TableND_2D_CL(benchmark::State& st) {
  auto t = arfds::TableND::load_csv(std::string(ARFDS_SOURCE_DIR) +
                                    "/../shared/reference/orbiter-aero/CL.csv");
  double p[2] = {1.3, -9.0};
  for (auto _ : st) {
    double v = t.eval(p);
    benchmark::DoNotOptimize(v);
    p[0] += 0.37;
    if (p[0] > 29.0) p[0] -= 27.7;
    p[1] += 0.77;
    if (p[1] > 49.0) p[1] -= 58.0;
  }
}
BENCHMARK(BM_TableND_2D_CL);

void BM_TableND_3D_CLE(benchmark::State& st) {
  auto t = arfds::TableND::load_csv(std::string(ARFDS_SOURCE_DIR) +
                                    "/../shared/reference/orbiter-aero/CLE.csv");
  double p[3] = {1.3, -9.0, -39};
  for (auto _ : st) {
    double v = t.eval(p);
    benchmark::DoNotOptimize(v);
    p[0] += 0.37;
    if (p[0] > 29.0) p[0] -= 27.7;
    p[1] += 0.77;
    if (p[1] > 49.0) p[1] -= 58.0;
    p[2] += 1.3;
    if (p[2] > 19.0) p[2] -= 58.0;
  }
}
BENCHMARK(BM_TableND_3D_CLE);

// One CONVO1 update (NTERM 3) and the table-DI output equation, per step.
void BM_Convolution_FirstOrder(benchmark::State& st) {
  const auto c = arfds::conv::pq1(2.5, 0.04);
  double x = 0.0, u = 0.3;
  for (auto _ : st) {
    x = arfds::conv::convo1(c, 3, x, u, 0.1, -0.01);
    double y = arfds::conv::first_order_output(arfds::conv::FirstOrderForm::GainLead,
                                               {1.0, -0.05, 1.0}, c.W, x, u);
    benchmark::DoNotOptimize(y);
    u = -u;
  }
  benchmark::DoNotOptimize(x);
}
BENCHMARK(BM_Convolution_FirstOrder);

void BM_Convolution_SecondOrder(benchmark::State& st) {
  const auto c = arfds::conv::pq2(1.4, 25.0, 0.04);
  arfds::conv::Vec2 x;
  double u = 0.3;
  for (auto _ : st) {
    x = arfds::conv::convo2(c, 3, x, u, 0.1, -0.01);
    benchmark::DoNotOptimize(x);
    u = -u;
  }
}
BENCHMARK(BM_Convolution_SecondOrder);

// One MODLAG update (listing 006166), alternating between linear and rate-limited regimes.
void BM_Modlag(benchmark::State& st) {
  const arfds::ModlagLimits lim{-20.0, 20.0, -35.0, 20.0};
  double y = 0.0, upast = 0.0, u = 5.0;
  for (auto _ : st) {
    y = arfds::modlag_step(u, y, 10.0, lim, upast, y, 0.04);
    benchmark::DoNotOptimize(y);
    upast = u;
    u = u > 0 ? -1.0 : 5.0;
  }
}
BENCHMARK(BM_Modlag);

// Whole engine step (RK4, 4 passes) of a diagram of the three block wrappers above, for
// the per-block cost including the engine's dispatch.
void BM_SimulationStep_ConvModlagLookup(benchmark::State& st) {
  const std::string cl = std::string(ARFDS_SOURCE_DIR) + "/../shared/reference/orbiter-aero/CL.csv";
  auto d = arfds::Diagram::load_string(R"Y(
blocks:
  - {name: one, type: constant, params: {value: 1.0}}
  - {name: t, type: integrator, inputs: {u: one}}
  - {name: c, type: convolution_first_order, inputs: {u: t}, params: {W: 2.0, nterm: 2}}
  - {name: m, type: modlag, inputs: {u: c}, params: {gain: 10, rate_min: -5, rate_max: 5, min: -35, max: 20}}
  - {name: a, type: constant, params: {value: 5.0}}
  - {name: l, type: lookup, inputs: [a, m], params: {file: )Y" + cl + R"Y(}}
)Y");
  arfds::Simulation sim(d);
  sim.options().scheme = arfds::Scheme::RK4;
  sim.start();
  for (auto _ : st) sim.step();
  benchmark::DoNotOptimize(sim.signal("l.y"));
}
BENCHMARK(BM_SimulationStep_ConvModlagLookup);

}  // namespace

BENCHMARK_MAIN();
