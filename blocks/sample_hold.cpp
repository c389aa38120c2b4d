// sample_hold: y = u while trigger is true, else the value held when it was last true.
#include "engine/kernel/block.hpp"
#include "engine/kernel/discrete_state.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class SampleHold final : public Block {
 public:
  struct State {
    double held, pending;
  };
  explicit SampleHold(BlockSetup& s)
      : u_(s.input("u")), trig_(s.input("trigger", SigType::Bool)), y_(s.output("y")),
        init_(s.param("initial")) {
    s.output_depends_on(OutputDependence::DiscreteState);
    s.work<State>();
    s.uses_update();
  }
  void init(Context& c, double) const override { work<State>(c) = {param(c, init_), param(c, init_)}; }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    const double y = in(c, trig_) != 0.0 ? in(c, u_) : st.held;
    if (c.major()) st.pending = y;
    out(c, y_, y);
  }
  void update(Context& c) const override { auto& st = work<State>(c); st.held = st.pending; }
  // Its discrete state for linear analysis (engine/kernel/discrete_state.hpp).
  static std::size_t discrete_state(const Block& b, Context& c, double** out, std::size_t max) {
    if (max > 0) out[0] = &static_cast<const SampleHold&>(b).work<State>(c).held;
    return 1;
  }
 private:
  std::uint32_t u_, trig_, y_, init_;
};
const DiscreteStateRegistrar sample_hold_discrete_state{"sample_hold", &SampleHold::discrete_state};
ARFDS_REGISTER_BLOCK(SampleHold, "sample_hold", "y = u while trigger, else held",
    (std::vector<ParamDoc>{pd::run("initial", "-", "output before the first trigger", 0.0)}),
    (std::vector<std::string>{"u", "trigger (bool)"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
