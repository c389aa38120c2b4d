// math_function: y = fn(u) for the elementary functions the listing's control laws use
// besides trigonometry, e.g. the hinge-moment rate limit DEMXR = 32.*SQRT(1.-HMER/1.17E6)
// (005311). NaN in, NaN out; sqrt and log of a negative number give NaN, which the run's
// finite check reports with this block's name.
#include <cmath>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class MathFunction final : public Block {
 public:
  enum class Fn { Sqrt, Exp, Log, Log10 };
  explicit MathFunction(BlockSetup& s)
      : fn_(parse(s, s.text("fn"))), u_(s.input("u")), y_(s.output("y")) {
    s.output_depends_on(OutputDependence::InputsOnly);
  }
  void output(Context& c) const override {
    const double u = in(c, u_);
    double y = 0.0;
    switch (fn_) {
      case Fn::Sqrt: y = lowered::sqrt(u); break;
      case Fn::Exp: y = lowered::exp(u); break;
      case Fn::Log: y = lowered::log(u); break;
      case Fn::Log10: y = lowered::log10(u); break;
    }
    out(c, y_, y);
  }
  bool lower(LoweredOp& op) const override {
    // In Fn's order.
    constexpr LoweredOp::Code codes[] = {LoweredOp::Sqrt, LoweredOp::Exp, LoweredOp::Log, LoweredOp::Log10};
    op = {.code = codes[static_cast<int>(fn_)], .y = y_, .a = u_};
    return true;
  }
 private:
  static Fn parse(BlockSetup& s, const std::string& f) {
    if (f == "sqrt") return Fn::Sqrt;
    if (f == "exp") return Fn::Exp;
    if (f == "log") return Fn::Log;
    if (f == "log10") return Fn::Log10;
    s.fail("fn must be sqrt, exp, log or log10, not '" + f + "'");
  }
  Fn fn_;
  std::uint32_t u_, y_;
};
ARFDS_REGISTER_BLOCK(MathFunction, "math_function", "y = fn(u): sqrt, exp, natural log or log10",
    (std::vector<ParamDoc>{pd::text("fn", "sqrt|exp|log|log10").one_of({"sqrt", "exp", "log", "log10"})}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
