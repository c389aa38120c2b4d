// One loaded diagram, many runs at once: every mutable value is per run.
#include <catch2/catch.hpp>

#include <cstring>
#include <thread>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;

namespace {
const char* kModel = R"(
blocks:
  - {name: clock, type: test_clock}
  - {name: probe, type: test_probe, inputs: {u: ode}, rate: step}
  - {name: fb, type: test_gain, inputs: {u: ode}, params: {k: -1.0}}
  - {name: ode, type: test_ode, inputs: {u: fb}, params: {problem: 2, x0: 1.0}}
)";

std::vector<double> run_case(const std::shared_ptr<const Diagram>& d, double k) {
  Simulation sim(d);
  sim.set_param("fb.k", -k);
  sim.options().scheme = Scheme::RK4;
  std::vector<double> trace;
  sim.set_observer([&](const Simulation& s) { trace.push_back(s.signal("ode.y")); });
  sim.run_until(5.0);
  trace.push_back(sim.signal("probe.held"));
  return trace;
}
}  // namespace

TEST_CASE("4 cases in 2 threads are bit-identical to running them in turn", "[concurrency]") {
  auto d = Diagram::load_string(kModel);
  const double ks[4] = {0.5, 1.0, 1.5, 2.0};
  std::vector<std::vector<double>> serial(4), parallel(4);
  for (int i = 0; i < 4; ++i) serial[i] = run_case(d, ks[i]);
  std::thread a([&] { parallel[0] = run_case(d, ks[0]); parallel[2] = run_case(d, ks[2]); });
  std::thread b([&] { parallel[1] = run_case(d, ks[1]); parallel[3] = run_case(d, ks[3]); });
  a.join();
  b.join();
  for (int i = 0; i < 4; ++i) {
    REQUIRE(serial[i].size() == parallel[i].size());
    CHECK(std::memcmp(serial[i].data(), parallel[i].data(), serial[i].size() * sizeof(double)) == 0);
  }
  // And the runs really differ (the parameter is per run): x(5) = exp(-5k).
  CHECK(serial[0][serial[0].size() - 2] == Approx(std::exp(-2.5)).epsilon(1e-6));
  CHECK(serial[3][serial[3].size() - 2] == Approx(std::exp(-10.0)).epsilon(1e-5));
}
