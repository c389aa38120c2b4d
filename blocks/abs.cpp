// abs: y = |u|.
#include <cmath>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Abs final : public Block {
 public:
  explicit Abs(BlockSetup& s) : u_(s.input("u")), y_(s.output("y")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override { out(c, y_, lowered::abs(in(c, u_))); }
  bool lower(LoweredOp& op) const override {
    op = {.code = LoweredOp::Abs, .y = y_, .a = u_};
    return true;
  }
 private:
  std::uint32_t u_, y_;
};
ARFDS_REGISTER_BLOCK(Abs, "abs", "y = |u|", (std::vector<ParamDoc>{}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
