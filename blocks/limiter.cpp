// limiter: y = u clamped to [min, max] (appendix B sketch a; listing LIMIT, e.g. 005211).
#include "blocks/nonlinear.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Limiter final : public Block {
 public:
  explicit Limiter(BlockSetup& s)
      : u_(s.input("u")), y_(s.output("y")), lo_(s.param("min")),
        hi_(s.param("max")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void init(Context& c, double) const override {
    if (!(param(c, lo_) <= param(c, hi_)))
      throw RunError("block '" + path() + "': min " + std::to_string(param(c, lo_)) +
                     " > max " + std::to_string(param(c, hi_)));
  }
  void output(Context& c) const override { out(c, y_, lowered::limit(in(c, u_), param(c, lo_), param(c, hi_))); }
  bool lower(LoweredOp& op) const override {
    op = {.code = LoweredOp::Limit, .y = y_, .a = u_, .p0 = lo_, .p1 = hi_};
    return true;
  }
 private:
  std::uint32_t u_, y_, lo_, hi_;
};
ARFDS_REGISTER_BLOCK(Limiter, "limiter", "y = clamp(u, min, max)",
    (std::vector<ParamDoc>{pd::run("min", "units of u", "lower limit"),
                           pd::run("max", "units of u", "upper limit")}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
