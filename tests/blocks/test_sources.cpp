// Source blocks (clock, step, ramp, sine, pulse, time_table, noise) run by the engine, each
// checked at every major pass against its formula; the noise against the statistics its
// definition implies and for reproducibility per seed.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;

namespace {
std::shared_ptr<const Diagram> load(const std::string& body) {
  return Diagram::load_string("diagram: t\nblocks:\n" + body);
}
// Runs to t_end at `rate` steps per second; calls f(sim) at every major pass.
template <class F>
void run(std::shared_ptr<const Diagram> d, double rate, double t_end, F&& f, double seed = -1) {
  Simulation s(d);
  s.options().steps_per_second = rate;
  if (seed >= 0) s.set_param("n.seed", seed);
  s.set_observer([&](const Simulation& sim) { f(sim); });
  s.start();
  s.run_until(t_end);
}
}  // namespace

TEST_CASE("clock, step, ramp, sine and pulse follow their formulas", "[sources]") {
  const auto d = load(R"Y(
  - {name: c, type: clock}
  - {name: st, type: step, params: {time: 0.3, initial: -2, final: 5}}
  - {name: r, type: ramp, params: {slope: 3, start: 0.25, initial: 1}}
  - {name: sn, type: sine, params: {amplitude: 2, frequency: 1.5, phase: 0.4, bias: -1}}
  - {name: p, type: pulse, params: {amplitude: 4, period: 0.2, width: 0.05, delay: 0.1}}
)Y");
  int n = 0;
  run(d, 100.0, 1.0, [&](const Simulation& s) {
    const double t = s.signal("c.y");
    CHECK(t == Approx(s.time()).margin(1e-12));
    CHECK(s.signal("st.y") == (t >= 0.3 ? 5.0 : -2.0));
    CHECK(s.signal("r.y") == Approx(1 + 3 * std::max(0.0, t - 0.25)).margin(1e-12));
    CHECK(s.signal("sn.y") == Approx(-1 + 2 * std::sin(2 * M_PI * 1.5 * t + 0.4)).margin(1e-12));
    // Pulses on [0.1, 0.15), [0.3, 0.35), ...: in steps of 0.01 s, on at step i when
    // i >= 10 and (i - 10) mod 20 < 5 (integers: exact at the edges).
    const long i = s.steps_taken();
    CHECK(s.signal("p.y") == (i >= 10 && (i - 10) % 20 < 5 ? 4.0 : 0.0));
    ++n;
  });
  CHECK(n >= 100);
}

TEST_CASE("pulse and noise refuse bad parameters at run start", "[sources]") {
  Simulation s(load("  - {name: p, type: pulse, params: {period: 0.2, width: 0.3}}\n"));
  CHECK_THROWS_AS(s.start(), RunError);
  Simulation z(load("  - {name: n, type: noise, params: {sigma: 1, period: 0}}\n"));
  CHECK_THROWS_AS(z.start(), RunError);
  CHECK_THROWS_AS(load("  - {name: n, type: noise, params: {kind: pink, sigma: 1, period: 1}}\n"), LoadError);
}

TEST_CASE("time_table interpolates a CSV time series and holds its ends", "[sources]") {
  const auto dir = std::filesystem::temp_directory_path() / ("arfds_tt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cmd.csv") << "# name: cmd\n# units: deg\ntime_s,value\n0.2,1\n0.6,5\n1.0,-3\n";
  std::ofstream(dir / "d.yaml") << "diagram: d\nblocks:\n  - {name: c, type: clock}\n"
                                   "  - {name: tt, type: time_table, params: {file: cmd.csv}}\n";
  const auto d = Diagram::load(dir / "d.yaml");
  run(d, 50.0, 1.4, [&](const Simulation& s) {
    const double t = s.signal("c.y");
    const double want = t <= 0.2 ? 1.0 : t <= 0.6 ? 1 + 4 * (t - 0.2) / 0.4 : t <= 1.0 ? 5 - 8 * (t - 0.6) / 0.4 : -3.0;
    CHECK(s.signal("tt.y") == Approx(want).margin(1e-12));
  });
  std::ofstream(dir / "bad.csv") << "time_s,value\n0.2,1\n0.1,5\n";
  std::ofstream(dir / "e.yaml") << "diagram: e\nblocks:\n  - {name: tt, type: time_table, params: {file: bad.csv}}\n";
  CHECK_THROWS_AS(Diagram::load(dir / "e.yaml"), LoadError);
  std::filesystem::remove_all(dir);
}

TEST_CASE("noise: statistics of white and band-limited noise, held samples, streams per seed", "[sources][noise]") {
  // White: N = 20000 held samples of N(1, 2^2), one per step.
  const auto white = load("  - {name: n, type: noise, params: {sigma: 2, mean: 1, period: 0.01}}\n");
  std::vector<double> x;
  run(white, 100.0, 200.0, [&](const Simulation& s) { x.push_back(s.signal("n.y")); });
  x.pop_back();  // the pass at t_end starts a new sample
  const double N = static_cast<double>(x.size());
  REQUIRE(N >= 19999);
  double m = 0;
  for (double v : x) m += v;
  m /= N;
  double var = 0, lag = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    var += (x[i] - m) * (x[i] - m);
    if (i) lag += (x[i] - m) * (x[i - 1] - m);
  }
  var /= N - 1;
  // 4-sigma bounds of the estimators for Gaussian samples.
  CHECK(std::fabs(m - 1.0) < 4 * 2 / std::sqrt(N));
  CHECK(std::fabs(var - 4.0) < 4 * 4.0 * std::sqrt(2 / N));
  CHECK(std::fabs(lag / (N - 1) / var) < 4 / std::sqrt(N));

  // Band-limited: psd 0.5 /Hz held 0.04 s -> sample variance 0.5/0.04 = 12.5; held over
  // the 4 steps of each sample.
  const auto band = load("  - {name: n, type: noise, params: {kind: band_limited, psd: 0.5, period: 0.04}}\n");
  std::vector<double> b;
  run(band, 100.0, 400.0, [&](const Simulation& s) { b.push_back(s.signal("n.y")); });
  b.pop_back();
  double bm = 0, bv = 0;
  std::size_t held = 0, samples = 0;
  for (std::size_t i = 0; i < b.size(); i += 4) {
    for (std::size_t j = 1; j < 4 && i + j < b.size(); ++j) held += b[i + j] == b[i];
    bm += b[i];
    ++samples;
  }
  bm /= static_cast<double>(samples);
  for (std::size_t i = 0; i < b.size(); i += 4) bv += (b[i] - bm) * (b[i] - bm);
  bv /= static_cast<double>(samples - 1);
  CHECK(held == 3 * samples);
  CHECK(std::fabs(bv - 12.5) < 4 * 12.5 * std::sqrt(2.0 / static_cast<double>(samples)));

  // The same seed: the same stream bit for bit, whatever the step; another seed: another.
  std::vector<double> a1, a2, a3;
  const auto d = load("  - {name: n, type: noise, params: {sigma: 1, period: 0.1}}\n");
  run(d, 10.0, 5.0, [&](const Simulation& s) { a1.push_back(s.signal("n.y")); }, 7);
  run(d, 40.0, 5.0, [&](const Simulation& s) { if (s.steps_taken() % 4 == 0) a2.push_back(s.signal("n.y")); }, 7);
  run(d, 10.0, 5.0, [&](const Simulation& s) { a3.push_back(s.signal("n.y")); }, 8);
  CHECK(a1 == a2);
  REQUIRE(a1.size() == a3.size());
  int same = 0;
  for (std::size_t i = 0; i < a1.size(); ++i) same += a1[i] == a3[i];
  CHECK(same == 0);
}
