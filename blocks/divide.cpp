// divide: y = a/b; |b| < eps is replaced by sign(b)*eps (sign(0) = +1) so no Inf appears.
#include <cmath>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Divide final : public Block {
 public:
  explicit Divide(BlockSetup& s)
      : a_(s.input("a")), b_(s.input("b")), y_(s.output("y")),
        eps_(s.param("eps")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override { out(c, y_, lowered::divide(in(c, a_), in(c, b_), param(c, eps_))); }
  bool lower(LoweredOp& op) const override {
    op = {.code = LoweredOp::Divide, .y = y_, .a = a_, .b = b_, .p0 = eps_};
    return true;
  }
 private:
  std::uint32_t a_, b_, y_, eps_;
};
ARFDS_REGISTER_BLOCK(Divide, "divide", "y = a/b, |b| floored at eps",
    (std::vector<ParamDoc>{pd::run("eps", "-", "smallest |b| used", 1e-12)}),
    (std::vector<std::string>{"a", "b"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
