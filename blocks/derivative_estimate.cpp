// derivative_estimate: y = (u - u_past)/h, u_past = u at the previous major pass (listing
// 005772: CON1(4,6) = (AY - CON1(3,6))*HI). 0 on the first step (no past value).
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class DerivativeEstimate final : public Block {
 public:
  struct State {
    double past, pending, inv_h;
    int have_past;
  };
  explicit DerivativeEstimate(BlockSetup& s) : u_(s.input("u")), y_(s.output("y")) {
    s.output_depends_on(OutputDependence::DiscreteState);
    s.work<State>();
    s.uses_update();
  }
  void init(Context& c, double period_s) const override {
    work<State>(c) = {0.0, 0.0, 1.0 / period_s, 0};
  }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    const double u = in(c, u_);
    if (c.major()) st.pending = u;
    out(c, y_, st.have_past ? (u - st.past) * st.inv_h : 0.0);
  }
  void update(Context& c) const override {
    auto& st = work<State>(c);
    st.past = st.pending;
    st.have_past = 1;
  }
 private:
  std::uint32_t u_, y_;
};
ARFDS_REGISTER_BLOCK(DerivativeEstimate, "derivative_estimate", "y = (u - u_past)/h",
    (std::vector<ParamDoc>{}), (std::vector<std::string>{"u"}), (std::vector<std::string>{"y (units/s)"}))
}  // namespace arfds
