// sine: y = bias + amplitude * sin(2 pi frequency t + phase).
#include <cmath>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Sine final : public Block {
 public:
  explicit Sine(BlockSetup& s)
      : y_(s.output("y")),
        amp_(s.param("amplitude")),
        f_(s.param("frequency")),
        phase_(s.param("phase")),
        bias_(s.param("bias")) {}
  void output(Context& c) const override {
    out(c, y_, param(c, bias_) + param(c, amp_) * std::sin(2.0 * M_PI * param(c, f_) * c.t + param(c, phase_)));
  }
 private:
  std::uint32_t y_, amp_, f_, phase_, bias_;
};
ARFDS_REGISTER_BLOCK(Sine, "sine", "y = bias + amplitude*sin(2*pi*frequency*t + phase)",
    (std::vector<ParamDoc>{pd::run("amplitude", "-", "amplitude (units of y)"),
                           pd::run("frequency", "Hz", "frequency"),
                           pd::run("phase", "rad", "phase at t = 0", 0.0),
                           pd::run("bias", "-", "offset (units of y)", 0.0)}),
    (std::vector<std::string>{}), (std::vector<std::string>{"y"}))
}  // namespace arfds
