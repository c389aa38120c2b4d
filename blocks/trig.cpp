// trig: y = fn(u), or atan2(a, b). The angle (the input of sin, cos, tan; the
// output of the inverses) is in radians, or in degrees with angle_unit: deg, so
// SINALP = SIN(ALPDG*DTR) of the autopilot (003770) is one block.
#include <numbers>
#include <cmath>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Trig final : public Block {
 public:
  enum class Fn { Sin, Cos, Tan, Asin, Acos, Atan, Atan2 };
  explicit Trig(BlockSetup& s) : fn_(parse(s, s.text("fn"))) {
    s.output_depends_on(OutputDependence::InputsOnly);
    const std::string unit = s.text("angle_unit");
    if (unit != "rad" && unit != "deg") s.fail("angle_unit must be rad or deg, not '" + unit + "'");
    const bool deg = unit == "deg";
    const bool forward = fn_ == Fn::Sin || fn_ == Fn::Cos || fn_ == Fn::Tan;
    in_scale_ = deg && forward ? std::numbers::pi / 180.0 : 1.0;
    out_scale_ = deg && !forward ? 180.0 / std::numbers::pi : 1.0;
    if (fn_ == Fn::Atan2) {
      a_ = s.input("a");
      b_ = s.input("b");
    } else {
      a_ = s.input("u");
    }
    y_ = s.output("y");
  }
  void output(Context& c) const override {
    const double u = in(c, a_), si = in_scale_, so = out_scale_;
    double y = 0.0;
    switch (fn_) {
      case Fn::Sin: y = lowered::sin(u, si, so); break;
      case Fn::Cos: y = lowered::cos(u, si, so); break;
      case Fn::Tan: y = lowered::tan(u, si, so); break;
      case Fn::Asin: y = lowered::asin(u, si, so); break;
      case Fn::Acos: y = lowered::acos(u, si, so); break;
      case Fn::Atan: y = lowered::atan(u, si, so); break;
      case Fn::Atan2: y = lowered::atan2(u, in(c, b_), si, so); break;
    }
    out(c, y_, y);
  }
  bool lower(LoweredOp& op) const override {
    // In Fn's order.
    constexpr LoweredOp::Code codes[] = {LoweredOp::Sin,  LoweredOp::Cos,  LoweredOp::Tan,  LoweredOp::Asin,
                                         LoweredOp::Acos, LoweredOp::Atan, LoweredOp::Atan2};
    op = {.code = codes[static_cast<int>(fn_)], .y = y_, .a = a_, .b = b_, .k = {in_scale_, out_scale_}};
    return true;
  }
 private:
  static Fn parse(BlockSetup& s, const std::string& f) {
    if (f == "sin") return Fn::Sin;
    if (f == "cos") return Fn::Cos;
    if (f == "tan") return Fn::Tan;
    if (f == "asin") return Fn::Asin;
    if (f == "acos") return Fn::Acos;
    if (f == "atan") return Fn::Atan;
    if (f == "atan2") return Fn::Atan2;
    s.fail("fn must be sin, cos, tan, asin, acos, atan or atan2, not '" + f + "'");
  }
  Fn fn_;
  double in_scale_ = 1.0, out_scale_ = 1.0;
  std::uint32_t a_ = 0, b_ = 0, y_ = 0;
};
ARFDS_REGISTER_BLOCK(Trig, "trig", "y = fn(u) or atan2(a, b); angles in radians or degrees",
    (std::vector<ParamDoc>{pd::text("fn", "sin|cos|tan|asin|acos|atan|atan2").one_of({"sin", "cos", "tan", "asin", "acos", "atan", "atan2"}),
                           pd::text("angle_unit", "rad|deg: unit of the input of sin/cos/tan, of the output of the inverses", "rad").one_of({"rad", "deg"})}),
    (std::vector<std::string>{"u (not atan2)", "a (atan2: y)", "b (atan2: x)"}), (std::vector<std::string>{"y (angle_unit for inverses)"}))
}  // namespace arfds
