// The nominal entry as a benchmark: 25 steps/s, RK2, ten signals recorded at 1 Hz into
// memory, from the listing's initial conditions to the interface (h < 70,000 ft and
// V < 1,500 ft/s). BM_LoadOrbiter times what comes before it: loading the orbiter diagram
// again in a process that loaded it before (engine/kernel/loaded_models.hpp: every file read
// and compared with what the diagram was built from); BM_LoadOrbiterFirst the first load in
// a process (every YAML file, the aerodynamic tables, the builder's two walks, the plan).
// Run: ./build/bench_nominal
#include <benchmark/benchmark.h>

#include "bench/build_context.hpp"

#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/loaded_models.hpp"
#include "engine/kernel/simulation.hpp"

namespace arfds {
namespace {

void BM_NominalEntry(benchmark::State& state) {
  auto d = Diagram::load(std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml");
  const char* names[] = {"h_ft", "V_fps", "phase", "range_nmi", "qbar_psf", "body.alpha_deg",
                         "body.phi_deg", "body.beta_deg", "guidance.alpha_cmd_deg", "guidance.bank_cmd_deg"};
  std::vector<std::uint32_t> rec;
  for (auto n : names) rec.push_back(*d->find_signal(n));
  const auto h = *d->find_signal("h_ft"), v = *d->find_signal("V_fps");
  std::vector<double> samples;
  samples.reserve(2000 * rec.size());
  std::int64_t steps = 0;
  for (auto _ : state) {
    samples.clear();
    Simulation sim(d);
    sim.options().steps_per_second = 25;
    sim.options().scheme = Scheme::RK2;
    sim.start();
    for (;;) {
      sim.evaluate();
      if (sim.context().step % 25 == 0)
        for (auto id : rec) samples.push_back(sim.signal(id));
      if ((sim.signal(h) < 70000 && sim.signal(v) < 1500) || sim.signal(h) <= 0) break;
      sim.step();
    }
    steps += sim.steps_taken();
    const auto plan = sim.plan_stats();
    state.counters["fixed"] = static_cast<double>(plan.fixed);
    state.counters["copies"] = static_cast<double>(plan.copies);
    state.counters["major"] = static_cast<double>(plan.major);
    state.counters["minor"] = static_cast<double>(plan.minor);
    state.counters["major_runs"] = static_cast<double>(plan.major_runs);
    state.counters["minor_runs"] = static_cast<double>(plan.minor_runs);
    state.counters["tape_ops"] = static_cast<double>(plan.tape_ops);
    state.counters["compiled_tapes"] = static_cast<double>(plan.compiled_tapes);
    benchmark::DoNotOptimize(samples.data());
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_NominalEntry)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LoadOrbiter(benchmark::State& state) {
  const std::string file = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml";
  for (auto _ : state) {
    auto d = Diagram::load(file);
    benchmark::DoNotOptimize(d.get());
  }
}
BENCHMARK(BM_LoadOrbiter)->Unit(benchmark::kMillisecond)->UseRealTime();

// The first load in a process (an `arfds run`): no diagram built before to reuse, so every
// file is parsed or taken from the input cache and every block built. Clearing the loaded
// models frees the diagram the iteration before built, as BM_LoadOrbiter did before they
// were kept.
void BM_LoadOrbiterFirst(benchmark::State& state) {
  const std::string file = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml";
  for (auto _ : state) {
    loaded_models::clear();
    auto d = Diagram::load(file);
    benchmark::DoNotOptimize(d.get());
  }
}
BENCHMARK(BM_LoadOrbiterFirst)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace arfds

BENCHMARK_MAIN();
