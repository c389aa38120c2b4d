// integrator: y = initial + integral of k*u, integrated by the run's scheme (continuous state).
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Integrator final : public Block {
 public:
  explicit Integrator(BlockSetup& s)
      : u_(s.input("u", SigType::Real, false)), y_(s.output("y")),
        k_(s.param("k")), init_(s.param("initial")) {
    s.continuous_states(1);
  }
  void init(Context& c, double) const override { x(c)[0] = param(c, init_); }
  void output(Context& c) const override { out(c, y_, x(c)[0]); }
  void derivatives(Context& c) const override { xdot(c)[0] = param(c, k_) * in(c, u_); }
 private:
  std::uint32_t u_, y_, k_, init_;
};
ARFDS_REGISTER_BLOCK(Integrator, "integrator", "y' = k*u (continuous state)",
    (std::vector<ParamDoc>{pd::run("k", "1/s", "gain", 1.0),
                           pd::run("initial", "-", "y at t0", 0.0)}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
