// variable_limiter: |y| <= limit (a signal): the f(delta_e) aileron limit, 005211-005236.
#include "blocks/nonlinear.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class VariableLimiter final : public Block {
 public:
  explicit VariableLimiter(BlockSetup& s) : u_(s.input("u")), lim_(s.input("limit")), y_(s.output("y")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override { out(c, y_, nl::variable_limit(in(c, u_), in(c, lim_))); }
  bool lower(LoweredOp& op) const override {
    op = {.code = LoweredOp::VariableLimit, .y = y_, .a = u_, .b = lim_};
    return true;
  }
 private:
  std::uint32_t u_, lim_, y_;
};
ARFDS_REGISTER_BLOCK(VariableLimiter, "variable_limiter", "y = clamp(u, -|limit|, |limit|) (limit < 0 -> 0)",
    (std::vector<ParamDoc>{}), (std::vector<std::string>{"u", "limit"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
