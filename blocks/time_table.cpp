// time_table: a time series from a CSV file, linearly interpolated in time and held at its
// first and last values outside it. The file is the long format of blocks/table_nd.hpp
// with one axis: '#' comments, a header `time_s,value`, then one row per time, times
// strictly increasing. The search starts from the last segment (time moves forward).
#include <memory>
#include "blocks/table_nd.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class TimeTable final : public Block {
 public:
  struct State {
    std::uint32_t hint;
  };
  explicit TimeTable(BlockSetup& s) {
    const auto file = s.resolve_path(s.text("file"));
    table_ = s.shared<TableND>(file.string(), [&] { return TableND::load_csv(file.string()); });
    if (table_->dims() != 1)
      s.fail("time_table: " + file.string() + " has " + std::to_string(table_->dims()) +
             " columns before 'value'; a time series has one (time)");
    y_ = s.output("y", SigType::Real, table_->units());
    s.work<State>();
  }
  void init(Context& c, double) const override { work<State>(c).hint = 0; }
  void output(Context& c) const override {
    const auto& b = table_->breakpoints(0);
    TableND::AxisPoint at;
    TableND::locate_hinted(b.data(), b.size(), c.t, work<State>(c).hint, at);
    out(c, y_, table_->eval_located(&at));
  }
 private:
  std::shared_ptr<const TableND> table_;
  std::uint32_t y_ = 0;
};
ARFDS_REGISTER_BLOCK(TimeTable, "time_table", "y(t) from a CSV time series, linear in t, held outside it",
    (std::vector<ParamDoc>{pd::path("file", "CSV `time_s,value` (relative to the diagram)")}),
    (std::vector<std::string>{}), (std::vector<std::string>{"y (the file's # units:)"}))
}  // namespace arfds
