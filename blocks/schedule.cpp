// schedule: piecewise-linear y(u) through points [[x0,y0],[x1,y1],...], clamped at the ends
// (GKAL vs V_R 004033-004051, C16/C17 vs drag).
#include <memory>
#include "blocks/table_nd.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Schedule final : public Block {
 public:
  explicit Schedule(BlockSetup& s) : u_(s.input("u")), y_(s.output("y")) {
    s.output_depends_on(OutputDependence::InputsOnly);
    const YamlNode pts = s.structured("points");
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
      table_ = std::make_shared<const TableND>(TableND::from_grid({"u"}, {xs}, ys));
    } catch (const std::invalid_argument& e) {
      s.fail(std::string("points: ") + e.what());
    }
    s.work<Work>();
  }
  void init(Context& c, double) const override { work<Work>(c) = Work{}; }
  void output(Context& c) const override {
    // TableND::eval with the search started from the last segment (locate_hinted gives
    // locate's result bit for bit): the schedules' inputs (V_R, drag, Mach) move little
    // between passes. The hint only speeds the search up, so the output is still a
    // function of the input alone.
    const std::vector<double>& bp = table_->breakpoints(0);
    TableND::AxisPoint at;
    TableND::locate_hinted(bp.data(), bp.size(), in(c, u_), work<Work>(c).hint, at);
    out(c, y_, table_->eval_located(&at));
  }
 private:
  struct Work {
    std::uint32_t hint;  // segment of the last lookup
  };
  std::uint32_t u_, y_;
  std::shared_ptr<const TableND> table_;
};
ARFDS_REGISTER_BLOCK(Schedule, "schedule", "piecewise-linear y(u), clamped",
    (std::vector<ParamDoc>{pd::structured("points", "[[x0,y0],[x1,y1],...], x increasing (units of u, units of y)")
                               .json_schema(R"({"type": "array", "minItems": 1, "items": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}})")}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
