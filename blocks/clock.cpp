// clock: y = t, the simulation time of the pass (s).
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Clock final : public Block {
 public:
  explicit Clock(BlockSetup& s) : y_(s.output("y", SigType::Real, "s")) {}
  void output(Context& c) const override { out(c, y_, c.t); }
 private:
  std::uint32_t y_;
};
ARFDS_REGISTER_BLOCK(Clock, "clock", "y = t, simulation time (s)", (std::vector<ParamDoc>{}),
    (std::vector<std::string>{}), (std::vector<std::string>{"y (s)"}))
}  // namespace arfds
