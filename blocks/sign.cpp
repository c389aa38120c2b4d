// sign: y = +1 for u >= 0, -1 for u < 0 (FORTRAN SIGN(1.,U): sign(0) = +1).
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Sign final : public Block {
 public:
  explicit Sign(BlockSetup& s) : u_(s.input("u")), y_(s.output("y")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override { out(c, y_, in(c, u_) < 0.0 ? -1.0 : 1.0); }
 private:
  std::uint32_t u_, y_;
};
ARFDS_REGISTER_BLOCK(Sign, "sign", "y = sign(u), sign(0) = +1", (std::vector<ParamDoc>{}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
