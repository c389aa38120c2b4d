// sample_period: y = the interval this block runs at, in s: the integration step h for a
// `continuous` or `step` block, T for `{sampled: T}`. Quantities the listing defines per
// control cycle from H (RATELIM = H*20., 000616) are then a rate times this, and follow the
// run's step instead of being tied to h = .04 s.
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class SamplePeriod final : public Block {
 public:
  explicit SamplePeriod(BlockSetup& s) : y_(s.output("y", SigType::Real, "s")) {
    s.output_depends_on(OutputDependence::DiscreteState);  // set by init(), then constant
    s.work<double>();
  }
  void init(Context& c, double period_s) const override { work<double>(c) = period_s; }
  void output(Context& c) const override { out(c, y_, work<double>(c)); }
 private:
  std::uint32_t y_;
};
ARFDS_REGISTER_BLOCK(SamplePeriod, "sample_period", "y = this block's sample interval (s): h, or T when sampled",
    (std::vector<ParamDoc>{}), (std::vector<std::string>{}), (std::vector<std::string>{"y (s)"}))
}  // namespace arfds
