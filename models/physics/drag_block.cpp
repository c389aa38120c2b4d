// Block `constant_drag`: a drag-only force of constant coefficient along the air-relative
// velocity, F = -CD qbar S v/|v|, in whatever axes the velocity is given (body axes for
// `rigid_body_6dof`, whose force inputs are body axes). This is the aerodynamics of the NESC
// sphere and brick check cases (NASA/TM-2015-218675; /work/shared/reference/nesc/CASES.md
// section 3: "CD constant, drag only (CL = CY = 0, no moments)").
#include <cmath>
#include <string>
#include <vector>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"

namespace arfds {
namespace {

class ConstantDrag final : public Block {
 public:
  explicit ConstantDrag(BlockSetup& s)
      : qbar_(s.input("qbar_lbf_ft2")),
        u_(s.input("u_ft_s")),
        v_(s.input("v_ft_s")),
        w_(s.input("w_ft_s")),
        fx_(s.output("Fx_lbf", SigType::Real, "lbf")),
        fy_(s.output("Fy_lbf", SigType::Real, "lbf")),
        fz_(s.output("Fz_lbf", SigType::Real, "lbf")),
        d_(s.output("D_lbf", SigType::Real, "lbf")),
        cd_(s.param("CD")),
        area_(s.param("S_ft2")) {}

  void output(Context& c) const override {
    const double u = in(c, u_), v = in(c, v_), w = in(c, w_);
    const double speed = std::sqrt(u * u + v * v + w * w);
    const double drag = param(c, cd_) * in(c, qbar_) * param(c, area_);
    // At rest there is no direction and (qbar = 0) no drag.
    const double k = speed > 0.0 ? drag / speed : 0.0;
    out(c, fx_, -k * u);
    out(c, fy_, -k * v);
    out(c, fz_, -k * w);
    out(c, d_, drag);
  }

 private:
  std::uint32_t qbar_, u_, v_, w_, fx_, fy_, fz_, d_, cd_, area_;
};

}  // namespace

ARFDS_REGISTER_BLOCK(ConstantDrag, "constant_drag",
    "drag only: D = CD qbar S, force -D v/|v| along the air-relative velocity (u, v, w) in the "
    "axes the velocity is given in (body axes for rigid_body_6dof); zero at rest",
    (std::vector<ParamDoc>{pd::run("CD", "-", "drag coefficient"),
                           pd::run("S_ft2", "ft^2", "reference area")}),
    (std::vector<std::string>{"qbar_lbf_ft2", "u_ft_s", "v_ft_s", "w_ft_s"}),
    (std::vector<std::string>{"Fx_lbf", "Fy_lbf", "Fz_lbf", "D_lbf"}))

}  // namespace arfds
