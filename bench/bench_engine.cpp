// Scheduling overhead: a 1,000-block diagram stepped with RK2 (2 passes a
// step). Reported per block per pass. Run: ./build/bench_engine
#include <benchmark/benchmark.h>

#include "bench/build_context.hpp"

#include <sstream>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/registry.hpp"
#include "engine/kernel/simulation.hpp"

namespace arfds {
namespace {
// The cheapest useful block: y = k*u + 1, so the chain never collapses to 0.
class BenchAffine final : public Block {
 public:
  explicit BenchAffine(BlockSetup& s) : u_(s.input("u")), y_(s.output("y")), k_(s.param("k")) {}
  void output(Context& c) const override { out(c, y_, param(c, k_) * in(c, u_) + 1.0); }

 private:
  std::uint32_t u_, y_, k_;
};
ARFDS_REGISTER_BLOCK(BenchAffine, "bench_affine", "y = k u + 1", (std::vector<ParamDoc>{pd::run("k", "-", "gain", 0.5)}), {"u"}, {"y"})

std::string chain_yaml(int n) {
  std::ostringstream y;
  y << "inputs: [u0]\nblocks:\n";
  for (int i = 0; i < n; ++i)
    y << "  - {name: b" << i << ", type: bench_affine, inputs: {u: " << (i ? "b" + std::to_string(i - 1) : "u0") << "}}\n";
  return y.str();
}

// Steps an n-block diagram with RK2 and reports CPU time per block per pass.
void run_scheduler(benchmark::State& state, const std::string& yaml, int n) {
  auto d = Diagram::load_string(yaml);
  Simulation sim(d);
  sim.options().scheme = Scheme::RK2;
  sim.start();
  for (auto _ : state) sim.step();
  const double passes = static_cast<double>(state.iterations()) * sim.passes_per_step();
  state.counters["ns_per_block_pass"] =
      benchmark::Counter(passes * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  benchmark::DoNotOptimize(sim.signal("b" + std::to_string(n - 1)));
}

void BM_Scheduler1000Blocks(benchmark::State& state) { run_scheduler(state, chain_yaml(1000), 1000); }
BENCHMARK(BM_Scheduler1000Blocks)->Unit(benchmark::kMicrosecond);

// The same 1,000 blocks side by side, each reading the diagram input: no block waits for
// the one before it, so this is the scheduler's own cost per block (dispatch and the
// block's few loads and stores) without the chain's store-to-load latency.
std::string fan_yaml(int n) {
  std::ostringstream y;
  y << "inputs: [u0]\nblocks:\n";
  for (int i = 0; i < n; ++i) y << "  - {name: b" << i << ", type: bench_affine, inputs: {u: u0}}\n";
  return y.str();
}

void BM_Scheduler1000IndependentBlocks(benchmark::State& state) {
  run_scheduler(state, fan_yaml(1000), 1000);
}
BENCHMARK(BM_Scheduler1000IndependentBlocks)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace arfds

BENCHMARK_MAIN();
