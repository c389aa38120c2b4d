// noise: seeded Gaussian noise, held for `period` seconds per sample (a zero-order hold).
//   kind: white         each sample N(mean, sigma^2)
//   kind: band_limited  white noise of power spectral density `psd` (units^2/Hz) band-limited
//                       by the hold: samples N(mean, psd/period), as Simulink's block does
// Sample k (t in [k period, (k+1) period)) is a pure function of (seed, block path, k):
// SplitMix64 of a counter (engine/kernel/random.hpp), Box-Muller to a normal. So the
// stream is the same on every run with the same seed, whatever the integration step or
// the passes, and a Monte Carlo case gets its own by setting or dispersing `<block>.seed`.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/random.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Noise final : public Block {
 public:
  struct State {
    std::uint64_t key;
    double scale;  // standard deviation of a sample
  };
  explicit Noise(BlockSetup& s) {
    const std::string kind = s.text("kind");
    if (kind != "white" && kind != "band_limited") s.fail("noise kind '" + kind + "': white or band_limited");
    band_ = kind == "band_limited";
    y_ = s.output("y");
    mean_ = s.param("mean");
    if (band_) level_ = s.param("psd");
    else level_ = s.param("sigma");
    period_ = s.param("period");
    seed_ = s.param("seed");
    s.work<State>();
  }
  void init(Context& c, double) const override {
    const double p = param(c, period_), l = param(c, level_);
    if (!(p > 0.0) || !std::isfinite(p) || !(l >= 0.0) || !std::isfinite(l))
      throw RunError("block '" + path() + "': noise needs period > 0 and " + (band_ ? "psd" : "sigma") + " >= 0");
    double seed = param(c, seed_);
    if (seed == 0.0) seed = 0.0;  // -0 and +0 are one seed
    std::uint64_t bits;
    std::memcpy(&bits, &seed, sizeof bits);
    State& st = work<State>(c);
    st.key = mc::splitmix64(mc::splitmix64(bits) ^ mc::fnv1a64(path()));
    st.scale = band_ ? std::sqrt(l / p) : l;
  }
  void output(Context& c) const override {
    const State& st = work<State>(c);
    const double k = std::floor(c.t / param(c, period_) + 1e-9);  // sample index (t on a sample time: that sample)
    const auto n = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::fmin(std::fmax(k, -4e18), 4e18)));
    out(c, y_, param(c, mean_) + st.scale * normal(st.key, n));
  }
  // One N(0, 1) from counter n: Box-Muller on two 53-bit uniforms in (0, 1).
  static double normal(std::uint64_t key, std::uint64_t n) {
    const std::uint64_t a = mc::splitmix64(key + 0x9E3779B97F4A7C15ull * (2 * n + 1));
    const std::uint64_t b = mc::splitmix64(key + 0x9E3779B97F4A7C15ull * (2 * n + 2));
    const double u1 = (static_cast<double>(a >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = (static_cast<double>(b >> 11) + 0.5) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
 private:
  bool band_ = false;
  std::uint32_t y_ = 0, mean_ = 0, level_ = 0, period_ = 0, seed_ = 0;
};
ARFDS_REGISTER_BLOCK(Noise, "noise", "seeded Gaussian noise held per sample: white (sigma) or band_limited (psd)",
    (std::vector<ParamDoc>{pd::text("kind", "white (sigma) or band_limited (psd)", "white").one_of({"white", "band_limited"}),
                           pd::run("mean", "-", "mean (units of y)", 0.0),
                           pd::run("psd", "-", "band_limited only: power spectral density (units of y squared per Hz)"),
                           pd::run("sigma", "-", "white only: standard deviation of a sample (units of y)"),
                           pd::run("period", "s", "sample (hold) time"),
                           pd::run("seed", "-", "stream seed (any number; each value gives its own stream)", 1.0)}),
    (std::vector<std::string>{}), (std::vector<std::string>{"y"}))
}  // namespace arfds
