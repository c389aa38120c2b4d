// compare: y = (a op b) as a boolean.
#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
class Compare final : public Block {
 public:
  enum class Op { Lt, Le, Gt, Ge, Eq, Ne };
  explicit Compare(BlockSetup& s)
      : a_(s.input("a")), b_(s.input("b")), y_(s.output("y", SigType::Bool)), op_(parse(s, s.text("op"))) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override {
    const double a = in(c, a_), b = in(c, b_);
    bool r = false;
    switch (op_) {
      case Op::Lt: r = a < b; break;
      case Op::Le: r = a <= b; break;
      case Op::Gt: r = a > b; break;
      case Op::Ge: r = a >= b; break;
      case Op::Eq: r = a == b; break;
      case Op::Ne: r = a != b; break;
    }
    out(c, y_, r ? 1.0 : 0.0);
  }
 private:
  static Op parse(BlockSetup& s, const std::string& o) {
    if (o == "lt") return Op::Lt;
    if (o == "le") return Op::Le;
    if (o == "gt") return Op::Gt;
    if (o == "ge") return Op::Ge;
    if (o == "eq") return Op::Eq;
    if (o == "ne") return Op::Ne;
    s.fail("op must be lt, le, gt, ge, eq or ne, not '" + o + "'");
  }
  std::uint32_t a_, b_, y_;
  Op op_;
};
ARFDS_REGISTER_BLOCK(Compare, "compare", "y = a op b (boolean)",
    (std::vector<ParamDoc>{{"op", "-", "lt|le|gt|ge|eq|ne", "required"}}),
    (std::vector<std::string>{"a", "b"}), (std::vector<std::string>{"y (bool)"}))
}  // namespace arfds
