// abs: y = |u|.
#include <cmath>
#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
class Abs final : public Block {
 public:
  explicit Abs(BlockSetup& s) : u_(s.input("u")), y_(s.output("y")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override { out(c, y_, std::fabs(in(c, u_))); }
 private:
  std::uint32_t u_, y_;
};
ARFDS_REGISTER_BLOCK(Abs, "abs", "y = |u|", (std::vector<ParamDoc>{}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
