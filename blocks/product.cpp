// product: y = u1*u2*...*un.
#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
class Product final : public Block {
 public:
  explicit Product(BlockSetup& s) : u_(s.input_list(1)), y_(s.output("y")) {}
  void output(Context& c) const override {
    double acc = 1.0;
    for (auto u : u_) acc *= in(c, u);
    out(c, y_, acc);
  }
 private:
  std::vector<std::uint32_t> u_;
  std::uint32_t y_;
};
ARFDS_REGISTER_BLOCK(Product, "product", "y = product of the inputs",
    (std::vector<ParamDoc>{}), (std::vector<std::string>{"u1..un (list)"}),
    (std::vector<std::string>{"y"}))
}  // namespace arfds
