// step: y = initial before `time`, final from `time` on.
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Step final : public Block {
 public:
  explicit Step(BlockSetup& s)
      : y_(s.output("y")),
        time_(s.param("time")),
        initial_(s.param("initial")),
        final_(s.param("final")) {}
  void output(Context& c) const override { out(c, y_, c.t >= param(c, time_) ? param(c, final_) : param(c, initial_)); }
 private:
  std::uint32_t y_, time_, initial_, final_;
};
ARFDS_REGISTER_BLOCK(Step, "step", "y = initial for t < time, final for t >= time",
    (std::vector<ParamDoc>{pd::run("time", "s", "step time"),
                           pd::run("initial", "-", "value before the step", 0.0),
                           pd::run("final", "-", "value from the step time on", 1.0)}),
    (std::vector<std::string>{}), (std::vector<std::string>{"y"}))
}  // namespace arfds
