// compare: y = (a op b) as a boolean.
#include <memory>

#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
namespace {
enum class CompareOp { Lt, Le, Gt, Ge, Eq, Ne };

// One class per operator, picked at load, so output() has no switch: the autopilot's
// mode tests run on every major pass.
template <CompareOp Op>
class CompareOf final : public Block {
 public:
  CompareOf(std::uint32_t a, std::uint32_t b, std::uint32_t y) : a_(a), b_(b), y_(y) {}
  void output(Context& c) const override {
    const double a = in(c, a_), b = in(c, b_);
    bool r;
    if constexpr (Op == CompareOp::Lt) r = a < b;
    else if constexpr (Op == CompareOp::Le) r = a <= b;
    else if constexpr (Op == CompareOp::Gt) r = a > b;
    else if constexpr (Op == CompareOp::Ge) r = a >= b;
    else if constexpr (Op == CompareOp::Eq) r = a == b;
    else r = a != b;
    out(c, y_, r ? 1.0 : 0.0);
  }
 private:
  std::uint32_t a_, b_, y_;
};

std::unique_ptr<Block> make_compare(BlockSetup& s) {
  const std::uint32_t a = s.input("a"), b = s.input("b");
  const std::uint32_t y = s.output("y", SigType::Bool);
  const std::string o = s.text("op");
  s.output_depends_on(OutputDependence::InputsOnly);
  if (o == "lt") return std::make_unique<CompareOf<CompareOp::Lt>>(a, b, y);
  if (o == "le") return std::make_unique<CompareOf<CompareOp::Le>>(a, b, y);
  if (o == "gt") return std::make_unique<CompareOf<CompareOp::Gt>>(a, b, y);
  if (o == "ge") return std::make_unique<CompareOf<CompareOp::Ge>>(a, b, y);
  if (o == "eq") return std::make_unique<CompareOf<CompareOp::Eq>>(a, b, y);
  if (o == "ne") return std::make_unique<CompareOf<CompareOp::Ne>>(a, b, y);
  s.fail("op must be lt, le, gt, ge, eq or ne, not '" + o + "'");
}
}  // namespace

ARFDS_REGISTER_BLOCK_FACTORY(Compare, "compare", "y = a op b (boolean)",
    (std::vector<ParamDoc>{{"op", "-", "lt|le|gt|ge|eq|ne", "required"}}),
    (std::vector<std::string>{"a", "b"}), (std::vector<std::string>{"y (bool)"}), make_compare)
}  // namespace arfds
