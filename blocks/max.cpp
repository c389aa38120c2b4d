// max: y = max(u1..un).
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Max final : public Block {
 public:
  explicit Max(BlockSetup& s) : u_(s.input_list(1)), y_(s.output("y")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override {
    // lowered::max2 folded over the inputs in order (lowered::max3 for three).
    double v = in(c, u_[0]);
    for (std::size_t i = 1; i < u_.size(); ++i) v = lowered::max2(v, in(c, u_[i]));
    out(c, y_, v);
  }
  bool lower(LoweredOp& op) const override {
    if (u_.size() == 2) op = {.code = LoweredOp::Max2, .y = y_, .a = u_[0], .b = u_[1]};
    else if (u_.size() == 3) op = {.code = LoweredOp::Max3, .y = y_, .a = u_[0], .b = u_[1], .c = u_[2]};
    else return false;
    return true;
  }
 private:
  std::vector<std::uint32_t> u_;
  std::uint32_t y_;
};
ARFDS_REGISTER_BLOCK(Max, "max", "y = max of the inputs", (std::vector<ParamDoc>{}),
    (std::vector<std::string>{"u1..un (list)"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
