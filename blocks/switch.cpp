// switch: y = cond ? a : b.
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Switch final : public Block {
 public:
  explicit Switch(BlockSetup& s)
      : cond_(s.input("cond", SigType::Bool)), a_(s.input("a")), b_(s.input("b")), y_(s.output("y")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override { out(c, y_, lowered::select(in(c, cond_), in(c, a_), in(c, b_))); }
  bool lower(LoweredOp& op) const override {
    op = {.code = LoweredOp::Select, .y = y_, .a = a_, .b = b_, .c = cond_};
    return true;
  }
 private:
  std::uint32_t cond_, a_, b_, y_;
};
ARFDS_REGISTER_BLOCK(Switch, "switch", "y = cond ? a : b", (std::vector<ParamDoc>{}),
    (std::vector<std::string>{"cond (bool)", "a", "b"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
