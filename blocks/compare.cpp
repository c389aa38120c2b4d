// compare: y = (a op b) as a boolean.
#include <memory>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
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
    double y;
    if constexpr (Op == CompareOp::Lt) y = lowered::lt(a, b);
    else if constexpr (Op == CompareOp::Le) y = lowered::le(a, b);
    else if constexpr (Op == CompareOp::Gt) y = lowered::gt(a, b);
    else if constexpr (Op == CompareOp::Ge) y = lowered::ge(a, b);
    else if constexpr (Op == CompareOp::Eq) y = lowered::eq(a, b);
    else y = lowered::ne(a, b);
    out(c, y_, y);
  }
  bool lower(LoweredOp& op) const override {
    constexpr LoweredOp::Code code = Op == CompareOp::Lt   ? LoweredOp::Lt
                                     : Op == CompareOp::Le ? LoweredOp::Le
                                     : Op == CompareOp::Gt ? LoweredOp::Gt
                                     : Op == CompareOp::Ge ? LoweredOp::Ge
                                     : Op == CompareOp::Eq ? LoweredOp::Eq
                                                           : LoweredOp::Ne;
    op = {.code = code, .y = y_, .a = a_, .b = b_};
    return true;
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
    (std::vector<ParamDoc>{pd::text("op", "a op b: lt|le|gt|ge|eq|ne").one_of({"lt", "le", "gt", "ge", "eq", "ne"})}),
    (std::vector<std::string>{"a", "b"}), (std::vector<std::string>{"y (bool)"}), make_compare)
}  // namespace arfds
