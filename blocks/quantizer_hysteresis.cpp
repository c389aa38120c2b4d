// quantizer_hysteresis: multi-level sign-symmetric quantiser with latch memory, the RCS jet
// logic (roll 004112-004216, pitch 004222-004264, yaw 004354-004590); see nl::quantize_latched.
// Optional enable (bool): false forces 0 and releases the latch, as the listing's q-bar
// tests do (004107: QB > 10 goes to 601).
#include <cmath>
#include "blocks/nonlinear.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class QuantizerHysteresis final : public Block {
 public:
  static constexpr std::size_t kMaxLevels = 8;
  struct State {
    int latch, pending;
  };
  explicit QuantizerHysteresis(BlockSetup& s)
      : u_(s.input("u")), enable_(s.optional_input("enable", SigType::Bool)),
        y_(s.output("y")), latch_out_(s.output("latch", SigType::Int)) {
    s.output_depends_on(OutputDependence::DiscreteState);
    const auto t = s.reals("thresholds");
    const auto l = s.reals("levels");
    if (l.empty() || l.size() > kMaxLevels)
      s.fail("levels: give 1 to " + std::to_string(kMaxLevels) + " output levels");
    if (t.size() != l.size() + 1)
      s.fail("thresholds: need levels+1 = " + std::to_string(l.size() + 1) +
             " values (release, engage, then one per further level), got " + std::to_string(t.size()));
    for (std::size_t i = 0; i < t.size(); ++i)
      if (!(t[i] >= 0.0) || (i > 0 && !(t[i] > t[i - 1])))
        s.fail("thresholds must be >= 0 and strictly increasing");
    for (std::size_t i = 0; i < l.size(); ++i) levels_[i] = l[i];
    for (std::size_t i = 0; i < t.size(); ++i) t_[i] = t[i];
    n_ = l.size();
    s.work<State>();
    s.uses_update();
  }
  void init(Context& c, double) const override { work<State>(c) = {0, 0}; }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    nl::QuantizerResult r{0.0, 0};
    if (!enable_ || in(c, *enable_) != 0.0) r = nl::quantize_latched(t_, levels_, n_, st.latch, in(c, u_));
    if (c.major()) st.pending = r.latch;
    out(c, y_, r.y);
    out(c, latch_out_, r.latch);
  }
  void update(Context& c) const override { auto& st = work<State>(c); st.latch = st.pending; }
 private:
  std::uint32_t u_;
  std::optional<std::uint32_t> enable_;
  std::uint32_t y_, latch_out_;
  double t_[kMaxLevels + 1] = {};
  double levels_[kMaxLevels] = {};
  std::size_t n_ = 0;
};
ARFDS_REGISTER_BLOCK(QuantizerHysteresis, "quantizer_hysteresis",
    "signed multi-level quantiser with latch (RCS jet counts)",
    (std::vector<ParamDoc>{pd::reals("thresholds", "units of u", "[release, engage, level-2 up, ...] e.g. roll [0.05, 0.2, 1.0]"),
                           pd::reals("levels", "jets", "output magnitudes e.g. roll [2, 4]")}),
    (std::vector<std::string>{"u", "enable (bool, optional)"}), (std::vector<std::string>{"y", "latch (int)"}))
}  // namespace arfds
