// pulse: a pulse train. y = amplitude while (t - delay) mod period < width (t >= delay),
// else 0 (edges at 1e-9 of a period, for the rounding of t). Checked at run start: period > 0, 0 <= width <= period.
#include <cmath>
#include <string>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Pulse final : public Block {
 public:
  explicit Pulse(BlockSetup& s)
      : y_(s.output("y")),
        amp_(s.param("amplitude")),
        period_(s.param("period")),
        width_(s.param("width")),
        delay_(s.param("delay")) {}
  void init(Context& c, double) const override {
    const double p = param(c, period_), w = param(c, width_);
    if (!(p > 0.0) || !std::isfinite(p) || !(w >= 0.0) || !(w <= p))
      throw RunError("block '" + path() + "': pulse needs period > 0 and 0 <= width <= period (period " +
                     std::to_string(p) + " s, width " + std::to_string(w) + " s)");
  }
  void output(Context& c) const override {
    // A time within 1e-9 periods of an edge counts as on the edge (t = n*h is rounded: the
    // pulse of period 0.2 s from 0.1 s then starts at the step t = 0.3 s whatever its bits).
    const double p = param(c, period_), eps = 1e-9 * p;
    const double tau = c.t - param(c, delay_) + eps;
    const double phase = tau - p * std::floor(tau / p);  // in [0, p)
    out(c, y_, tau >= 0.0 && phase < param(c, width_) ? param(c, amp_) : 0.0);
  }
 private:
  std::uint32_t y_, amp_, period_, width_, delay_;
};
ARFDS_REGISTER_BLOCK(Pulse, "pulse", "y = amplitude while (t - delay) mod period < width, t >= delay; else 0",
    (std::vector<ParamDoc>{pd::run("amplitude", "-", "pulse height (units of y)", 1.0),
                           pd::run("period", "s", "time from one pulse's start to the next"),
                           pd::run("width", "s", "duration of each pulse"),
                           pd::run("delay", "s", "start of the first pulse", 0.0)}),
    (std::vector<std::string>{}), (std::vector<std::string>{"y"}))
}  // namespace arfds
