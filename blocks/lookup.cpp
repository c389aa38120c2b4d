// lookup: N-D multilinear table, clamped (blocks/table_nd.hpp). Inline
//   params: {breakpoints: [[...], [...]], values: [...]}   (row-major, last axis fastest)
// or params: {file: CL.csv} (long CSV format of reference/orbiter-aero/README.md).
// Output out_of_range counts the major-pass lookups that were clamped.
#include <memory>
#include "blocks/table_nd.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Lookup final : public Block {
 public:
  struct State {
    double clamped;  // major-pass lookups clamped
    double first_t;  // time of the first
    double below[TableND::kMaxDims], above[TableND::kMaxDims];  // largest excess per axis
  };
  explicit Lookup(BlockSetup& s) {
    s.output_depends_on(OutputDependence::DiscreteState);
    if (s.has("file")) {
      const auto file = s.resolve_path(s.text("file"));
      table_ = std::make_shared<const TableND>(TableND::load_csv(file.string()));
    } else {
      const YamlNode bp = s.structured("breakpoints");
      if (!bp || !bp.IsSequence() || bp.size() == 0)
        s.fail("give either file: <csv> or breakpoints: [[...], ...] and values: [...]");
      std::vector<std::vector<double>> axes;
      try {
        for (const auto& a : bp) axes.push_back(a.as<std::vector<double>>());
      } catch (const YAML::Exception&) {
        s.fail(bp, "breakpoints must be a list of lists of numbers");
      }
      if (!s.has("values")) s.fail("give either file: <csv> or breakpoints: [[...], ...] and values: [...]");
      const auto values = s.reals("values");
      try {
        table_ = std::make_shared<const TableND>(TableND::from_grid({}, axes, values));
      } catch (const std::invalid_argument& e) {
        s.fail(e.what());
      }
    }
    u_ = s.input_list(table_->dims());
    if (u_.size() != table_->dims())
      s.fail("table has " + std::to_string(table_->dims()) + " axes but " +
             std::to_string(u_.size()) + " inputs are connected");
    y_ = s.output("y");
    n_out_ = s.output("out_of_range", SigType::Int);
    s.work<State>();
  }
  void init(Context& c, double) const override { work<State>(c) = State{}; }
  void output(Context& c) const override {
    double xv[TableND::kMaxDims];
    for (std::size_t i = 0; i < u_.size(); ++i) xv[i] = in(c, u_[i]);
    auto& st = work<State>(c);
    double y;
    if (c.major()) {
      std::uint64_t n = 0;
      y = table_->eval_counted_excess(xv, n, st.below, st.above);
      if (n && st.clamped == 0.0) st.first_t = c.t;
      st.clamped += static_cast<double>(n);
    } else {
      y = table_->eval(xv);
    }
    out(c, y_, y);
    out(c, n_out_, st.clamped);
  }
  void summarize(const Context& c, std::vector<Finding>& out) const override {
    const auto& st = work<State>(c);
    if (st.clamped == 0.0) return;
    Finding f;
    f.block = path();
    f.what = "table";
    if (!table_->name().empty()) f.what += " '" + table_->name() + "'";
    f.what += table_->source_file().empty() ? std::string(" (inline)") : " (" + table_->source_file() + ")";
    f.count = static_cast<std::int64_t>(st.clamped);
    f.first_t_s = st.first_t;
    for (std::size_t k = 0; k < u_.size(); ++k) {
      Finding::Axis a;
      a.name = k < table_->axis_names().size() && !table_->axis_names()[k].empty() ? table_->axis_names()[k]
                                                                                 : "x" + std::to_string(k + 1);
      a.signal = u_[k];
      a.min = table_->breakpoints(k).front();
      a.max = table_->breakpoints(k).back();
      a.below = st.below[k];
      a.above = st.above[k];
      f.axes.push_back(std::move(a));
    }
    out.push_back(std::move(f));
  }
 private:
  std::shared_ptr<const TableND> table_;  // immutable, shared by all runs
  std::vector<std::uint32_t> u_;
  std::uint32_t y_ = 0, n_out_ = 0;
};
ARFDS_REGISTER_BLOCK(Lookup, "lookup", "N-D multilinear table, clamped",
    (std::vector<ParamDoc>{pd::path("file", "long-format CSV (relative to the diagram)").computed_default("none: breakpoints and values"),
                           pd::structured("breakpoints", "one increasing list per input (units of inputs)")
                               .computed_default("none: file")
                               .json_schema(R"({"type": "array", "minItems": 1, "items": {"type": "array", "items": {"type": "number"}}})"),
                           pd::reals("values", "units of y", "grid values, last axis fastest").computed_default("none: file")}),
    (std::vector<std::string>{"x1..xn (list, in table axis order)"}),
    (std::vector<std::string>{"y", "out_of_range (int)"}))
}  // namespace arfds
