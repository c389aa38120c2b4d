// max: y = max(u1..un).
#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
class Max final : public Block {
 public:
  explicit Max(BlockSetup& s) : u_(s.input_list(1)), y_(s.output("y")) { s.output_depends_on(OutputDependence::InputsOnly); }
  void output(Context& c) const override {
    double v = in(c, u_[0]);
    for (std::size_t i = 1; i < u_.size(); ++i) {
      const double w = in(c, u_[i]);
      if (w > v || w != w) v = w;  // NaN propagates
    }
    out(c, y_, v);
  }
 private:
  std::vector<std::uint32_t> u_;
  std::uint32_t y_;
};
ARFDS_REGISTER_BLOCK(Max, "max", "y = max of the inputs", (std::vector<ParamDoc>{}),
    (std::vector<std::string>{"u1..un (list)"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
