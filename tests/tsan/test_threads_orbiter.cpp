// The threaded paths on the real orbiter model, for the ThreadSanitizer build (cmake/tsan.cmake,
// `./run.sh sanitize`): one loaded diagram flown by two threads at once, and a Monte Carlo
// study on a pool of two threads. Each also checks the result against the same work done in
// turn, so it means something in any build.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/host/montecarlo/driver.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;
namespace fs = std::filesystem;

namespace {
const std::string kModel = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml";

// 60 s of entry from the listing's initial state with one parameter moved; the altitude,
// speed, bank and aileron every step.
std::vector<double> fly(const std::shared_ptr<const Diagram>& d, const char* param, double value) {
  Simulation sim(d);
  sim.set_param(param, value);
  sim.options().steps_per_second = 25;
  const auto h = *d->find_signal("h_ft"), v = *d->find_signal("V_fps"), phi = *d->find_signal("body.phi_deg"),
             da = *d->find_signal("autopilot.dela_deg");
  std::vector<double> trace;
  sim.set_observer([&](const Simulation& s) {
    for (auto id : {h, v, phi, da}) trace.push_back(s.signal(id));
  });
  sim.run_until(60.0);
  return trace;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("orbiter: 4 runs in 2 threads from one loaded diagram equal the same runs in turn",
          "[tsan][concurrency]") {
  const auto d = Diagram::load(kModel);
  struct Case { const char* param; double value; };
  const Case cases[4] = {{"GCNB", 0.8}, {"GCNB", 1.2}, {"PHIDGIC", -10.0}, {"YOFF", 0.5}};
  std::vector<double> serial[4], parallel[4];
  for (int i = 0; i < 4; ++i) serial[i] = fly(d, cases[i].param, cases[i].value);
  std::thread a([&] { for (int i : {0, 2}) parallel[i] = fly(d, cases[i].param, cases[i].value); });
  std::thread b([&] { for (int i : {1, 3}) parallel[i] = fly(d, cases[i].param, cases[i].value); });
  a.join();
  b.join();
  for (int i = 0; i < 4; ++i) {
    INFO("case " << i);
    REQUIRE(serial[i].size() >= 4u * 1500u);   // 60 s at 25 steps/s, 4 signals
    CHECK(same_bits(serial[i], parallel[i]));
  }
  // The cases differ from one another (the comparison above is not of four equal runs).
  CHECK_FALSE(same_bits(serial[0], serial[1]));
}

TEST_CASE("montecarlo: an orbiter study on 2 threads writes the files it writes on 1",
          "[tsan][montecarlo]") {
  const fs::path dir = fs::temp_directory_path() / ("arfds_tsan_mc_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "study.lua") <<
      "local mc = montecarlo\n"
      "local model = arfds.load('" + kModel + "')\n"
      "return {\n"
      "  dispersions = {GCNB = mc.normal(1.0, 0.1), WYRG = mc.uniform(-20, 20)},\n"
      "  metrics = {final = {'h_ft', 'V_fps'}, peak = {'qbar_psf'}},\n"
      "  success = {'t_max'},\n"
      "  case = function(c)\n"
      "    local run = model:run{name = c.name, params = c.params}\n"
      "    run:report(c.report)\n"
      "    return run:go(10)\n"
      "  end,\n"
      "}\n";
  for (unsigned jobs : {1u, 2u}) {
    mc::StudyOptions o;
    o.script = dir / "study.lua";
    o.out_dir = dir / ("j" + std::to_string(jobs));
    o.runs = 6;
    o.seed = 11;
    o.jobs = jobs;
    o.quiet = true;
    const mc::StudyOutcome r = mc::run_study(o, nullptr);
    INFO(r.error);
    REQUIRE(r.exit_code == 0);
    CHECK(r.ran == 6u);
    CHECK(r.failures == 0u);
  }
  for (const char* f : {"runs.csv", "summary.json"}) {
    INFO(f);
    const std::string one = slurp(dir / "j1" / f);
    CHECK_FALSE(one.empty());
    CHECK(one == slurp(dir / "j2" / f));
  }
  fs::remove_all(dir);
}
