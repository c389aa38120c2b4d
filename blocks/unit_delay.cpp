// unit_delay: y(t_n) = u(t_{n-1}) (the major-pass value of the previous step); initial at t_0.
// u is not feedthrough, so the block breaks algebraic loops.
#include "engine/kernel/block.hpp"
#include "engine/kernel/discrete_state.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class UnitDelay final : public Block {
 public:
  struct State {
    double y, pending;
  };
  explicit UnitDelay(BlockSetup& s)
      : u_(s.input("u", SigType::Real, false)), y_(s.output("y")),
        init_(s.param("initial")) {
    s.output_depends_on(OutputDependence::DiscreteState);
    s.work<State>();
    s.uses_sample();
  }
  void init(Context& c, double) const override { work<State>(c) = {param(c, init_), param(c, init_)}; }
  void output(Context& c) const override { out(c, y_, work<State>(c).y); }
  void sample(Context& c) const override { work<State>(c).pending = in(c, u_); }
  void update(Context& c) const override { auto& st = work<State>(c); st.y = st.pending; }
  // Its discrete state for linear analysis (engine/kernel/discrete_state.hpp).
  static std::size_t discrete_state(const Block& b, Context& c, double** out, std::size_t max) {
    if (max > 0) out[0] = &static_cast<const UnitDelay&>(b).work<State>(c).y;
    return 1;
  }
 private:
  std::uint32_t u_, y_, init_;
};
const DiscreteStateRegistrar unit_delay_discrete_state{"unit_delay", &UnitDelay::discrete_state};
ARFDS_REGISTER_BLOCK(UnitDelay, "unit_delay", "y = u of the previous step",
    (std::vector<ParamDoc>{pd::run("initial", "-", "output during the first step", 0.0)}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
