// product: y = k*u1*u2*...*un, k a constant factor (default 1), e.g. the hinge moment
// 19047*QB*GCHE*CHEL of listing 006154 is one block.
#include <array>
#include <memory>

#include "blocks/by_arity.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
namespace {
// Any number of inputs.
class Product final : public Block {
 public:
  Product(std::vector<std::uint32_t> u, std::uint32_t y, double k) : u_(std::move(u)), y_(y), k_(k) {}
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

// N inputs, unrolled (as SumOf in sum.cpp): the same products in the same order.
template <std::size_t N>
class ProductOf final : public Block {
 public:
  ProductOf(const std::vector<std::uint32_t>& u, std::uint32_t y, double k) : k_(k), y_(y) {
    for (std::size_t i = 0; i < N; ++i) u_[i] = u[i];
  }
  void output(Context& c) const override {
    const double* sig = c.sig.data();
    if constexpr (N == 1) {
      c.sig[y_] = lowered::prod1(k_, sig[u_[0]]);
    } else if constexpr (N == 2) {
      c.sig[y_] = lowered::prod2(k_, sig[u_[0]], sig[u_[1]]);
    } else if constexpr (N == 3) {
      c.sig[y_] = lowered::prod3(k_, sig[u_[0]], sig[u_[1]], sig[u_[2]]);
    } else {
      double acc = k_;
      for (std::size_t i = 0; i < N; ++i) acc *= sig[u_[i]];
      c.sig[y_] = acc;
    }
  }
  bool lower(LoweredOp& op) const override {
    if constexpr (N > 3) {
      return false;
    } else {
      if constexpr (N == 1) op = {.code = LoweredOp::Prod1, .y = y_, .a = u_[0], .k = {k_}};
      else if constexpr (N == 2) op = {.code = LoweredOp::Prod2, .y = y_, .a = u_[0], .b = u_[1], .k = {k_}};
      else op = {.code = LoweredOp::Prod3, .y = y_, .a = u_[0], .b = u_[1], .c = u_[2], .k = {k_}};
      return true;
    }
  }
 private:
  double k_;
  std::array<std::uint32_t, N> u_;
  std::uint32_t y_;
};

std::unique_ptr<Block> make_product(BlockSetup& s) {
  std::vector<std::uint32_t> u = s.input_list(1);
  const std::uint32_t y = s.output("y");
  const double k = s.constant("k");
  s.output_depends_on(OutputDependence::InputsOnly);
  const std::size_t n = u.size();
  return make_by_arity<ProductOf, 4, Product>(n, std::move(u), y, k);
}
}  // namespace

ARFDS_REGISTER_BLOCK_FACTORY(Product, "product", "y = k * product of the inputs",
    (std::vector<ParamDoc>{pd::real("k", "-", "constant factor", 1.0)}),
    (std::vector<std::string>{"u1..un (list)"}), (std::vector<std::string>{"y"}), make_product)
}  // namespace arfds
