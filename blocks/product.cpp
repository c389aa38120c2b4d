// product: y = k*u1*u2*...*un, k a constant factor (default 1), e.g. the hinge moment
// 19047*QB*GCHE*CHEL of listing 006154 is one block.
#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
class Product final : public Block {
 public:
  explicit Product(BlockSetup& s) : u_(s.input_list(1)), y_(s.output("y")), k_(s.constant("k", "-", 1.0)) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override {
    double acc = k_;
    for (auto u : u_) acc *= in(c, u);
    out(c, y_, acc);
  }
 private:
  std::vector<std::uint32_t> u_;
  std::uint32_t y_;
  double k_;
};
ARFDS_REGISTER_BLOCK(Product, "product", "y = k * product of the inputs",
    (std::vector<ParamDoc>{{"k", "-", "constant factor", "1"}}),
    (std::vector<std::string>{"u1..un (list)"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
