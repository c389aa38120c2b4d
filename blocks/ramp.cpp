// ramp: y = initial + slope * max(0, t - start).
#include <algorithm>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Ramp final : public Block {
 public:
  explicit Ramp(BlockSetup& s)
      : y_(s.output("y")),
        slope_(s.param("slope")),
        start_(s.param("start")),
        initial_(s.param("initial")) {}
  void output(Context& c) const override {
    out(c, y_, param(c, initial_) + param(c, slope_) * std::max(0.0, c.t - param(c, start_)));
  }
 private:
  std::uint32_t y_, slope_, start_, initial_;
};
ARFDS_REGISTER_BLOCK(Ramp, "ramp", "y = initial + slope*max(0, t - start)",
    (std::vector<ParamDoc>{pd::run("slope", "1/s", "rate of change (units of y per second)"),
                           pd::run("start", "s", "time the ramp starts", 0.0),
                           pd::run("initial", "-", "value until the start", 0.0)}),
    (std::vector<std::string>{}), (std::vector<std::string>{"y"}))
}  // namespace arfds
