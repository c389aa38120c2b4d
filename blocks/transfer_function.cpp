// transfer_function: num(s)/den(s) (descending powers) split at load by partial fractions
// into first- and second-order sections run in parallel by convolution (appendix D:
// "break them down by partial fractions ... solve the resulting systems by parallel
// programming"). Timing and input reconstruction as convolution_first_order.
// Direct feedthrough only when the output at a pass reads that pass's input: a proper,
// not strictly proper, num/den (deg num = deg den: a direct term) or reconstruction b or
// c. A strictly proper one with case a outputs its states alone, so it breaks an
// algebraic loop as convolution_first_order's K/(s+W) does; its input is read in sample().
// A zero leading denominator coefficient is refused (it silently lowered the order).
#include "blocks/convolution.hpp"
#include "blocks/partial_fractions.hpp"
#include "blocks/taylor_input.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/load_warnings.hpp"
#include "engine/kernel/format_double.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class TransferFunction final : public Block {
 public:
  static constexpr std::size_t kMax1 = 16, kMax2 = 8;
  struct State {
    conv::FirstOrderPQ pq1[kMax1];
    conv::SecondOrderPQ pq2[kMax2];
    double x1_base[kMax1], x1[kMax1];
    conv::Vec2 x2_base[kMax2], x2[kMax2];
    conv::TaylorInput in;
    double inv_h;
  };
  explicit TransferFunction(BlockSetup& s) : nterm_(static_cast<int>(s.constant("nterm"))) {
    s.output_depends_on(OutputDependence::DiscreteState);
    try {
      const std::vector<double> den = s.reals("den"), num = s.reals("num");
      if (!den.empty() && den.front() == 0.0)
        s.fail("den's leading coefficient is 0: give the denominator from its highest nonzero power "
               "(a leading 0 would silently lower the order)");
      // Before the roots are found (an O(n^3) eigenvalue problem): 1,000 coefficients took
      // minutes under the sanitizers, 10^5 asked for 80 GB.
      if (den.size() > 1 + kMax1 + 2 * kMax2)
        s.fail("den has degree " + std::to_string(den.size() - 1) + "; at most " + std::to_string(kMax1 + 2 * kMax2) +
               " (16 real roots and 8 complex pairs)");
      if (num.empty()) s.fail("num is empty: give [0] for a zero transfer function");
      pf_ = conv::split_transfer_function(num, den);
      rec_ = conv::parse_reconstruction(s.text("reconstruction"));
    } catch (const std::invalid_argument& e) {
      s.fail(e.what());
    }
    // A root of den with a positive real part: K/(s+W) with W < 0; (s^2 + D s + E) with
    // D < 0 (a pair, or two real roots summing > 0) or E < 0 (real roots of both signs).
    for (const auto& f : pf_.first)
      if (f.W < 0.0) load_warning("unstable: den has the root " + format_double(-f.W) + " (positive real part)");
    for (const auto& q : pf_.second)
      if (q.D < 0.0 || q.E < 0.0)
        load_warning("unstable: den has roots of s^2 + " + format_double(q.D) + " s + " + format_double(q.E) +
               " with a positive real part");
    feedthrough_ = pf_.direct != 0.0 || rec_ != conv::Reconstruction::Start;
    u_ = s.input("u", SigType::Real, feedthrough_);
    y_ = s.output("y");
    if (pf_.first.size() > kMax1 || pf_.second.size() > kMax2)
      s.fail("too many sections (at most 16 real roots and 8 complex pairs)");
    if (nterm_ < 1 || nterm_ > 3) s.fail("nterm must be 1, 2 or 3");
    if (rec_ != conv::Reconstruction::Start && nterm_ != 1)
      s.fail("reconstructions b and c are defined with u' = u'' = 0 (appendix D): use nterm 1");
    s.work<State>();
    s.uses_update();
    s.uses_sample();
  }
  void init(Context& c, double period_s) const override {
    auto& st = work<State>(c);
    st = State{};
    try {
      for (std::size_t i = 0; i < pf_.first.size(); ++i) st.pq1[i] = conv::pq1(pf_.first[i].W, period_s);
      for (std::size_t i = 0; i < pf_.second.size(); ++i)
        st.pq2[i] = conv::pq2(pf_.second[i].D, pf_.second[i].E, period_s);
    } catch (const std::invalid_argument& e) {
      throw RunError("block '" + path() + "': " + e.what());
    }
    st.inv_h = 1.0 / period_s;
  }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    // Only read when the block feeds through (otherwise the value may be stale).
    const double u = feedthrough_ ? in(c, u_) : 0.0;
    const std::size_t n1 = pf_.first.size(), n2 = pf_.second.size();
    if (c.major() && st.in.n_hist > 0) {
      const double ur = conv::reconstructed_input(rec_, st.in.u_base, u);
      for (std::size_t i = 0; i < n1; ++i)
        st.x1[i] = conv::convo1(st.pq1[i], nterm_, st.x1_base[i], ur, st.in.ud_base, st.in.udd_base);
      for (std::size_t i = 0; i < n2; ++i)
        st.x2[i] = conv::convo2(st.pq2[i], nterm_, st.x2_base[i], ur, st.in.ud_base, st.in.udd_base);
    }
    double y = pf_.direct * u;
    for (std::size_t i = 0; i < n1; ++i) y += pf_.first[i].K * st.x1[i];
    for (std::size_t i = 0; i < n2; ++i) y += pf_.second[i].b1 * st.x2[i].x2 + pf_.second[i].b0 * st.x2[i].x1;
    out(c, y_, y);
  }
  // The input for the next step, after every output() of the major pass (as before, when
  // output() sampled it: the same value, since the producer ran first).
  void sample(Context& c) const override {
    auto& st = work<State>(c);
    st.in.sample(in(c, u_), nullptr, nullptr, st.inv_h);
  }
  void update(Context& c) const override {
    auto& st = work<State>(c);
    for (std::size_t i = 0; i < pf_.first.size(); ++i) st.x1_base[i] = st.x1[i];
    for (std::size_t i = 0; i < pf_.second.size(); ++i) st.x2_base[i] = st.x2[i];
    st.in.commit();
  }
 private:
  bool feedthrough_ = true;
  std::uint32_t u_ = 0, y_ = 0;
  int nterm_;
  conv::PartialFractions pf_;  // load-time realisation, immutable
  conv::Reconstruction rec_ = conv::Reconstruction::Start;
};
ARFDS_REGISTER_BLOCK(TransferFunction, "transfer_function",
    "num(s)/den(s) by partial fractions into convolution sections",
    (std::vector<ParamDoc>{pd::reals("num", "-", "numerator, descending powers of s"),
                           pd::reals("den", "-", "denominator, descending powers of s"),
                           pd::integer("nterm", "-", "Taylor terms 1|2|3", 1),
                           pd::text("reconstruction", "a | b | c", "a")}),
    (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
