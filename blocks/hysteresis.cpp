// hysteresis: appendix B sketch b, type 1 (constant level) or 2 (y = u), symmetric.
#include "blocks/nonlinear.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Hysteresis final : public Block {
 public:
  struct State {
    int state, pending;
  };
  explicit Hysteresis(BlockSetup& s)
      : u_(s.input("u")), y_(s.output("y")), type_(static_cast<int>(s.constant("type"))),
        on_(s.param("on")),
        off_(s.param("off")),
        level_(s.param("level")) {
    s.output_depends_on(OutputDependence::DiscreteState);
    if (type_ != 1 && type_ != 2) s.fail("type must be 1 (constant level) or 2 (y = u)");
    s.work<State>();
    s.uses_update();
  }
  void init(Context& c, double) const override {
    if (!(0.0 <= param(c, off_) && param(c, off_) <= param(c, on_)))
      throw RunError("block '" + path() + "': need 0 <= off <= on");
    work<State>(c) = {0, 0};
  }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    const auto r = nl::hysteresis(type_, param(c, on_), param(c, off_), param(c, level_), st.state, in(c, u_));
    if (c.major()) st.pending = r.state;
    out(c, y_, r.y);
  }
  void update(Context& c) const override { auto& st = work<State>(c); st.state = st.pending; }
 private:
  std::uint32_t u_, y_;
  int type_;
  std::uint32_t on_, off_, level_;
};
ARFDS_REGISTER_BLOCK(Hysteresis, "hysteresis", "hysteresis filter, appendix B sketch b",
    (std::vector<ParamDoc>{pd::integer("type", "-", "1: y = +-level, 2: y = u while engaged"),
                           pd::run("on", "units of u", "point b: |u| at which the output engages"),
                           pd::run("off", "units of u", "point a: |u| at which it releases"),
                           pd::run("level", "units of y", "type 1 output magnitude", 1.0)}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
