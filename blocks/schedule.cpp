// schedule: piecewise-linear y(u) through points [[x0,y0],[x1,y1],...], clamped at the ends
// (GKAL vs V_R 004033-004051, C16/C17 vs drag).
#include <memory>
#include "blocks/table_nd.hpp"
#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
class Schedule final : public Block {
 public:
  explicit Schedule(BlockSetup& s) : u_(s.input("u")), y_(s.output("y")) {
    s.output_depends_on(OutputDependence::InputsOnly);
    const YAML::Node pts = s.params_node()["points"];
    if (!pts || !pts.IsSequence() || pts.size() == 0) s.fail("points: [[x0, y0], [x1, y1], ...] required");
    std::vector<double> xs, ys;
    for (const auto& p : pts) {
      std::vector<double> xy;
      try {
        xy = p.as<std::vector<double>>();
      } catch (const YAML::Exception&) {
        s.fail(p, "each point must be [x, y]");
      }
      if (xy.size() != 2) s.fail(p, "each point must be [x, y]");
      xs.push_back(xy[0]);
      ys.push_back(xy[1]);
    }
    try {
      (void)TableND::from_grid({"u"}, {xs}, ys);  // validates the points (x increasing...)
    } catch (const std::invalid_argument& e) {
      s.fail(std::string("points: ") + e.what());
    }
    xs_ = std::move(xs);
    ys_ = std::move(ys);
    s.work<Work>();
  }
  void init(Context& c, double) const override { work<Work>(c) = Work{}; }
  void output(Context& c) const override {
    // TableND's 1-D lookup (locate, then eval_located's lerp; a one-point schedule is
    // constant), bit for bit, with the search started from the last segment: the
    // schedules' inputs (V_R, drag, Mach) move little between passes. The hint only
    // speeds the search up, so the output is still a function of the input alone.
    TableND::AxisPoint at;
    TableND::locate_hinted(xs_.data(), xs_.size(), in(c, u_), work<Work>(c).hint, at);
    const double* p = ys_.data() + at.index;
    out(c, y_, p[0] + at.frac * (p[xs_.size() > 1 ? 1 : 0] - p[0]));
  }
 private:
  struct Work {
    std::uint32_t hint;  // segment of the last lookup
  };
  std::uint32_t u_, y_;
  std::vector<double> xs_, ys_;  // breakpoints and values
};
ARFDS_REGISTER_BLOCK(Schedule, "schedule", "piecewise-linear y(u), clamped",
    (std::vector<ParamDoc>{{"points", "[units of u, units of y]", "[[x0,y0],[x1,y1],...], x increasing", "required"}}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
