// angular_acceleration: pdot, qdot, rdot from the body moments about the CG and
// the body rates (listing 005676-005752), as signals. The rigid body integrates
// the same quantities internally; the autopilot's pitch-rate filter needs QDOT
// as an input derivative (past-value storage CON1(4,2) = QDOT*RTD, 005770), and
// taking it from the rigid body's outputs would make the moments feed through
// the body (an algebraic loop).
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
#include "models/physics/mass_params.hpp"
#include "models/physics/eom.hpp"

namespace arfds {
namespace {

class AngularAcceleration final : public Block {
 public:
  explicit AngularAcceleration(BlockSetup& s)
      : p_(s.input_unit("p_rad_s", "rad/s")),
        q_(s.input_unit("q_rad_s", "rad/s")),
        r_(s.input_unit("r_rad_s", "rad/s")),
        l_(s.input("L_ftlbf")),
        m_(s.input("M_ftlbf")),
        n_(s.input("N_ftlbf")),
        mass_(declare_mass_params(s)),
        pdot_(s.output("p_dot_rad_s2", SigType::Real, "rad/s^2")),
        qdot_(s.output("q_dot_rad_s2", SigType::Real, "rad/s^2")),
        rdot_(s.output("r_dot_rad_s2", SigType::Real, "rad/s^2")) {
    s.work<physics::MassProperties>();
  }
  void init(Context& c, double) const override {
    try {
      work<physics::MassProperties>(c) = mass_properties(c, mass_);
    } catch (const std::exception& e) {
      throw RunError(path() + ": " + e.what());
    }
  }
  void output(Context& c) const override {
    const physics::BodyLoads f{0, 0, 0, in(c, l_), in(c, m_), in(c, n_)};
    const auto w = physics::angular_acceleration(work<physics::MassProperties>(c), in(c, p_), in(c, q_),
                                                 in(c, r_), f);
    out(c, pdot_, w.x);
    out(c, qdot_, w.y);
    out(c, rdot_, w.z);
  }

 private:
  std::uint32_t p_, q_, r_, l_, m_, n_;
  MassParamIds mass_;
  std::uint32_t pdot_, qdot_, rdot_;
};

}  // namespace

ARFDS_REGISTER_BLOCK(AngularAcceleration, "angular_acceleration",
                     "pdot, qdot, rdot = [I]^-1 (M - w x [I] w) (listing 005676-005752)",
                     mass_param_docs(),
                     (std::vector<std::string>{"p_rad_s", "q_rad_s", "r_rad_s", "L_ftlbf", "M_ftlbf", "N_ftlbf"}),
                     (std::vector<std::string>{"p_dot_rad_s2", "q_dot_rad_s2", "r_dot_rad_s2"}))

}  // namespace arfds
