// constant: y = value (a run parameter, so a scenario can set it).
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Constant final : public Block {
 public:
  explicit Constant(BlockSetup& s) : y_(s.output("y")), v_(s.param("value")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override { out(c, y_, param(c, v_)); }
 private:
  std::uint32_t y_, v_;
};
ARFDS_REGISTER_BLOCK(Constant, "constant", "y = value",
    (std::vector<ParamDoc>{pd::run("value", "-", "output value")}),
    (std::vector<std::string>{}), (std::vector<std::string>{"y"}))
}  // namespace arfds
