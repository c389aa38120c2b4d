// rate_limiter: y moves towards u by at most rate*period per step; y = u on the first step.
#include "blocks/nonlinear.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class RateLimiter final : public Block {
 public:
  struct State {
    double y_prev, pending, h;
    int started;
  };
  explicit RateLimiter(BlockSetup& s)
      : u_(s.input("u")), y_(s.output("y")), rate_(s.param("rate")) {
    s.output_depends_on(OutputDependence::DiscreteState);
    s.work<State>();
    s.uses_update();
  }
  void init(Context& c, double period_s) const override {
    if (!(param(c, rate_) >= 0.0)) throw RunError("block '" + path() + "': rate must be >= 0");
    work<State>(c) = {0.0, 0.0, period_s, 0};
  }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    const double u = in(c, u_);
    const double y = st.started ? nl::rate_limit(st.y_prev, u, param(c, rate_), st.h) : u;
    if (c.major()) st.pending = y;
    out(c, y_, y);
  }
  void update(Context& c) const override {
    auto& st = work<State>(c);
    st.y_prev = st.pending;
    st.started = 1;
  }
 private:
  std::uint32_t u_, y_, rate_;
};
ARFDS_REGISTER_BLOCK(RateLimiter, "rate_limiter", "y follows u with |dy/dt| <= rate",
    (std::vector<ParamDoc>{pd::run("rate", "units/s", "largest |dy/dt|")}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
