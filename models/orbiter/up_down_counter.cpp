// up_down_counter: figure B4 / listing 004617-004706. Counts the yaw and roll jets that came
// on this step (a count that rose by more than 0.1 since the previous step), converts to
// an integer NUDCTR with FORTRAN truncation, and accumulates DELANUD += GNUD*NUDCTR,
// limited to |DELANUD| <= limit.
//
// Scan decisions (the lines are garbled): 830 reads "NUDCTR=YAWN-YAWN+.1" and 832
// "NUDCTR=YAWPL-YAWP-.1"; the rounding guard (+.1 for a positive value, -.1 for a negative
// one before truncation) is consistent only with 830 = YAWN-YAWNL+.1 and 832 as printed, so
// negative yaw jets count up and positive yaw jets count down, while roll (834, 836, legible)
// counts negative jets down and positive jets up. The signs are parameters (yaw_sign -1,
// roll_sign +1 reproduce that). 004076-004103 "YAWN=YAWN" are YAWNL=YAWN (previous counts).
// NUDCTR is an integer (implicit typing): the roll term is added in real arithmetic to the
// yaw count and truncated again (004645), which the code reproduces, quirks included.
#include <algorithm>
#include <cmath>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class UpDownCounter final : public Block {
 public:
  struct State {
    double prev[4];  // YAWNL, YAWPL, ROLNL, ROLPL
    double cur[4];
    double acc, pending_acc;
  };
  explicit UpDownCounter(BlockSetup& s)
      : yn_(s.input("yaw_neg")), yp_(s.input("yaw_pos")), rn_(s.input("roll_neg")),
        rp_(s.input("roll_pos")), gain_in_(s.optional_input("gain")),
        count_(s.output("count", SigType::Int)), y_(s.output("y")),
        gain_(s.param("gain")),
        limit_(s.param("limit")),
        ysign_(s.param("yaw_sign")),
        rsign_(s.param("roll_sign")),
        init_(s.param("initial")) {
    s.output_depends_on(OutputDependence::DiscreteState);
    s.work<State>();
    s.uses_update();
  }
  void init(Context& c, double) const override {
    if (!(param(c, limit_) >= 0.0)) throw RunError("block '" + path() + "': limit must be >= 0");
    auto& st = work<State>(c);
    st = State{};
    st.acc = st.pending_acc = param(c, init_);
  }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    const double yn = in(c, yn_), yp = in(c, yp_), rn = in(c, rn_), rp = in(c, rp_);
    const double ys = param(c, ysign_), rs = param(c, rsign_);
    int n = 0;  // NUDCTR
    if (yn - st.prev[0] - 0.1 > 0.0)                                     // 004620
      n = jets(-ys * (yn - st.prev[0]) + (-ys > 0 ? 0.1 : -0.1));  // 830
    else if (yp - st.prev[1] - 0.1 > 0.0)                                // 004631
      n = jets(ys * (yp - st.prev[1]) + (ys > 0 ? 0.1 : -0.1));    // 832
    if (rn - st.prev[2] - 0.1 > 0.0)                                     // 004641
      n = jets(n - rs * (rn - st.prev[2]) + (-rs > 0 ? 0.1 : -0.1));  // 834
    else if (rp - st.prev[3] - 0.1 > 0.0)                                // 004653
      n = jets(n + rs * (rp - st.prev[3]) + (rs > 0 ? 0.1 : -0.1));   // 836
    const double g = gain_in_ ? in(c, *gain_in_) : param(c, gain_);
    double acc = st.acc + g * n;                                         // 004674
    const double lim = param(c, limit_);
    if (std::fabs(acc) - lim > 0.0) acc = acc < 0.0 ? -lim : lim;       // 004700-004703
    if (c.major()) {
      st.cur[0] = yn; st.cur[1] = yp; st.cur[2] = rn; st.cur[3] = rp;
      st.pending_acc = acc;
    }
    out(c, count_, n);
    out(c, y_, acc);
  }
  void update(Context& c) const override {
    auto& st = work<State>(c);
    for (int i = 0; i < 4; ++i) st.prev[i] = st.cur[i];
    st.acc = st.pending_acc;
  }
 private:
  std::uint32_t yn_, yp_, rn_, rp_;
  std::optional<std::uint32_t> gain_in_;
  // FORTRAN's INT of a jet count: truncation. Clamped first: a count of 1e300 jets cast to
  // int is undefined (it gave -2147483648); no count is near 1e9.
  static int jets(double v) { return static_cast<int>(std::clamp(v, -1e9, 1e9)); }
  std::uint32_t count_, y_, gain_, limit_, ysign_, rsign_, init_;
};
ARFDS_REGISTER_BLOCK(UpDownCounter, "up_down_counter", "RCS jet up-down counter (fig. B4, 004617-004706)",
    (std::vector<ParamDoc>{pd::run("gain", "deg/count", "GNUD when no gain input (0.1 for VR <= 10000 ft/s)", 0.1),
                           pd::run("limit", "deg", "|DELANUD| limit", 5.0),
                           pd::run("yaw_sign", "-", "sign of a yaw jet count (see the scan decision)", -1.0),
                           pd::run("roll_sign", "-", "sign of a roll jet count", 1.0),
                           pd::run("initial", "deg", "DELANUD at t0", 0.0)}),
    (std::vector<std::string>{"yaw_neg", "yaw_pos", "roll_neg", "roll_pos", "gain (optional)"}),
    (std::vector<std::string>{"count (int)", "y (deg)"}))
}  // namespace arfds
