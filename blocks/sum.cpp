// sum: y = sum_i sign_i u_i, signs a string like "+-+" (default all +).
#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
class Sum final : public Block {
 public:
  explicit Sum(BlockSetup& s) : u_(s.input_list(1)), y_(s.output("y")) {
    const std::string signs = s.text("signs", std::string(u_.size(), '+'));
    if (signs.size() != u_.size())
      s.fail("signs '" + signs + "' has " + std::to_string(signs.size()) + " characters for " +
             std::to_string(u_.size()) + " inputs");
    for (char ch : signs) {
      if (ch != '+' && ch != '-') s.fail("signs may contain only '+' and '-', not '" + signs + "'");
      sign_.push_back(ch == '+' ? 1.0 : -1.0);
    }
  }
  void output(Context& c) const override {
    double acc = 0.0;
    for (std::size_t i = 0; i < u_.size(); ++i) acc += sign_[i] * in(c, u_[i]);
    out(c, y_, acc);
  }
 private:
  std::vector<std::uint32_t> u_;
  std::vector<double> sign_;
  std::uint32_t y_;
};
ARFDS_REGISTER_BLOCK(Sum, "sum", "y = sum of sign_i * u_i",
    (std::vector<ParamDoc>{{"signs", "-", "one + or - per input", "all +"}}),
    (std::vector<std::string>{"u1..un (list)"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
