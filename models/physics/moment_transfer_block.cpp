// moment_transfer: forces and moments given about a reference point (an aerodynamic data
// base's moment reference centre) moved to the centre of gravity:
//   M_cg = M_ref + r x F,  r = (reference point) - (CG) = -(dx, dy, dz)
// with (dx, dy, dz) the CG's position relative to the reference point in body axes (+x
// forward, +y right, +z down), as DAVE-ML inertia models give it (bodyPositionOfCmWrtMrc,
// DXCG..DZCG). The offset is vehicle data: parameters, or inputs when the CG moves (a
// propellant-dependent inertia model). Forces pass through unchanged.
#include <optional>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
namespace {
class MomentTransfer final : public Block {
 public:
  explicit MomentTransfer(BlockSetup& s) {
    const char* f[] = {"Fx", "Fy", "Fz"};
    const char* m[] = {"L", "M", "N"};
    const char* d[] = {"dx", "dy", "dz"};
    for (int i = 0; i < 3; ++i) {
      f_[i] = s.input(std::string(f[i]) + "_lbf");
      m_[i] = s.input(std::string(m[i]) + "_ftlbf");
      d_in_[i] = s.optional_input(std::string(d[i]) + "_ft");
      d_[i] = s.param(std::string(d[i]) + "_ft");
    }
    for (int i = 0; i < 3; ++i) yf_[i] = s.output(std::string(f[i]) + "_lbf", SigType::Real, "lbf");
    for (int i = 0; i < 3; ++i) ym_[i] = s.output(std::string(m[i]) + "_ftlbf", SigType::Real, "ft-lbf");
    s.output_depends_on(OutputDependence::InputsOnly);
  }
  void output(Context& c) const override {
    double F[3], r[3];
    for (int i = 0; i < 3; ++i) {
      F[i] = in(c, f_[i]);
      r[i] = -(d_in_[i] ? in(c, *d_in_[i]) : param(c, d_[i]));
    }
    const double x[3] = {r[1] * F[2] - r[2] * F[1], r[2] * F[0] - r[0] * F[2], r[0] * F[1] - r[1] * F[0]};
    for (int i = 0; i < 3; ++i) {
      out(c, yf_[i], F[i]);
      out(c, ym_[i], in(c, m_[i]) + x[i]);
    }
  }
 private:
  std::uint32_t f_[3] = {}, m_[3] = {}, d_[3] = {}, yf_[3] = {}, ym_[3] = {};
  std::optional<std::uint32_t> d_in_[3];
};
}  // namespace
ARFDS_REGISTER_BLOCK(MomentTransfer, "moment_transfer",
    "forces and moments about a reference point moved to the CG: M_cg = M_ref + (ref - cg) x F",
    (std::vector<ParamDoc>{pd::run("dx_ft", "ft", "CG x relative to the reference point (body axes), when not an input", 0.0),
                           pd::run("dy_ft", "ft", "CG y relative to the reference point (body axes), when not an input", 0.0),
                           pd::run("dz_ft", "ft", "CG z relative to the reference point (body axes), when not an input", 0.0)}),
    (std::vector<std::string>{"Fx_lbf", "Fy_lbf", "Fz_lbf", "L_ftlbf (about the reference point)",
                              "M_ftlbf (about the reference point)", "N_ftlbf (about the reference point)",
                              "dx_ft (optional)", "dy_ft (optional)", "dz_ft (optional)"}),
    (std::vector<std::string>{"Fx_lbf, Fy_lbf, Fz_lbf", "L_ftlbf, M_ftlbf, N_ftlbf (about the CG)"}))
}  // namespace arfds
