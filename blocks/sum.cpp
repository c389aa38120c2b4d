// sum: a summing junction, y = bias + sum_i sign_i * gain_i * u_i. Signs a string
// like "+-+" (default all +); gains a list of constants (default all 1), so a
// weighted junction such as the listing's DELAC2 = EA2 + .1*EA2I (005020) is one block.
#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
class Sum final : public Block {
 public:
  explicit Sum(BlockSetup& s) : u_(s.input_list(1)), y_(s.output("y")) {
    s.output_depends_on(OutputDependence::InputsOnly);
    const std::string signs = s.text("signs", std::string(u_.size(), '+'));
    if (signs.size() != u_.size())
      s.fail("signs '" + signs + "' has " + std::to_string(signs.size()) + " characters for " +
             std::to_string(u_.size()) + " inputs");
    const std::vector<double> gains = s.reals("gains", std::vector<double>(u_.size(), 1.0));
    if (gains.size() != u_.size())
      s.fail("gains has " + std::to_string(gains.size()) + " values for " +
             std::to_string(u_.size()) + " inputs");
    for (std::size_t i = 0; i < signs.size(); ++i) {
      const char ch = signs[i];
      if (ch != '+' && ch != '-') s.fail("signs may contain only '+' and '-', not '" + signs + "'");
      coef_.push_back(ch == '+' ? gains[i] : -gains[i]);
    }
    bias_ = s.constant("bias", "-", 0.0);
  }
  void output(Context& c) const override {
    double acc = bias_;
    for (std::size_t i = 0; i < u_.size(); ++i) acc += coef_[i] * in(c, u_[i]);
    out(c, y_, acc);
  }
 private:
  std::vector<std::uint32_t> u_;
  std::vector<double> coef_;  // sign_i * gain_i
  double bias_ = 0.0;
  std::uint32_t y_;
};
ARFDS_REGISTER_BLOCK(Sum, "sum", "y = bias + sum of sign_i * gain_i * u_i",
    (std::vector<ParamDoc>{{"signs", "-", "one + or - per input", "all +"},
                           {"gains", "-", "one constant per input (list)", "all 1"},
                           {"bias", "units of y", "constant added", "0"}}),
    (std::vector<std::string>{"u1..un (list)"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
