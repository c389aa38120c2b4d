// deadband: 0 for |u| <= width, else u - sign(u)*width (like ERPHLM = ABPHI - 3, 004315).
#include "blocks/nonlinear.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Deadband final : public Block {
 public:
  explicit Deadband(BlockSetup& s)
      : u_(s.input("u")), y_(s.output("y")), w_(s.param("width")) { s.output_depends_on(OutputDependence::InputsOnly); }
  // A negative width gave a jump and a bias, not a dead zone (run start and live changes).
  void init(Context& c, double) const override {
    if (!(param(c, w_) >= 0.0)) throw RunError("block '" + path() + "': width must be >= 0");
  }
  void output(Context& c) const override { out(c, y_, nl::deadband(in(c, u_), param(c, w_))); }
  bool lower(LoweredOp& op) const override {
    op = {.code = LoweredOp::Deadband, .y = y_, .a = u_, .p0 = w_};
    return true;
  }
 private:
  std::uint32_t u_, y_, w_;
};
ARFDS_REGISTER_BLOCK(Deadband, "deadband", "y = 0 inside +-width, u -+ width outside",
    (std::vector<ParamDoc>{pd::run("width", "units of u", "half-width of the dead zone")}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
