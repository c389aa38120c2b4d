// gain: y = k*u.
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Gain final : public Block {
 public:
  explicit Gain(BlockSetup& s) : u_(s.input("u")), y_(s.output("y")), k_(s.param("k")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override { out(c, y_, lowered::gain(param(c, k_), in(c, u_))); }
  bool lower(LoweredOp& op) const override {
    op = {.code = LoweredOp::Gain, .y = y_, .a = u_, .p0 = k_};
    return true;
  }
 private:
  std::uint32_t u_, y_, k_;
};
ARFDS_REGISTER_BLOCK(Gain, "gain", "y = k*u",
    (std::vector<ParamDoc>{pd::run("k", "-", "gain")}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
