// convolution_second_order: a table-DII transfer function integrated by convolution
// (appendix D, second-order P and Q for complex, equal and unequal roots). Timing as
// convolution_first_order.
#include "blocks/convolution.hpp"
#include "blocks/taylor_input.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/discrete_state.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
namespace {
// The output at a pass reads that pass's input only for Ks^2 and K(As^2+Bs+C) forms,
// reconstructions b and c, and the optional x3 output; otherwise the block outputs its
// state and breaks algebraic loops. Next-state input terms are read in sample().
bool second_order_feedthrough(BlockSetup& s) {
  if (s.flag("derivative_output")) return true;
  try {
    const auto f = conv::parse_second_order_form(s.text("form"));
    const auto r = conv::parse_reconstruction(s.text("reconstruction"));
    return f == conv::SecondOrderForm::GainS2 || f == conv::SecondOrderForm::GainQuadratic ||
           r != conv::Reconstruction::Start;
  } catch (const std::invalid_argument&) {
    return true;
  }
}
}  // namespace

class ConvolutionSecondOrder final : public Block {
 public:
  struct State {
    conv::SecondOrderPQ pq;
    conv::TaylorInput in;
    conv::Vec2 x_base, x;
    double inv_h;
  };
  explicit ConvolutionSecondOrder(BlockSetup& s)
      : feedthrough_(second_order_feedthrough(s)),
        u_(s.input("u", SigType::Real, feedthrough_)),
        ud_(s.optional_input("udot", SigType::Real, false)),
        udd_(s.optional_input("uddot", SigType::Real, false)),
        y_(s.output("y")), x1_(s.output("x1")), x2_(s.output("x2")),
        D_(s.param("D")),
        E_(s.param("E")),
        K_(s.param("K")), A_(s.param("A")),
        B_(s.param("B")),
        C_(s.param("C")),
        nterm_(static_cast<int>(s.constant("nterm"))) {
    s.output_depends_on(OutputDependence::DiscreteState);
    try {
      form_ = conv::parse_second_order_form(s.text("form"));
      rec_ = conv::parse_reconstruction(s.text("reconstruction"));
    } catch (const std::invalid_argument& e) {
      s.fail(e.what());
    }
    if (nterm_ < 1 || nterm_ > 3) s.fail("nterm must be 1, 2 or 3");
    if (rec_ != conv::Reconstruction::Start && nterm_ != 1)
      s.fail("reconstructions b and c are defined with u' = u'' = 0 (appendix D): use nterm 1");
    if (s.flag("derivative_output")) x3_ = s.output("x3");
    s.work<State>();
    s.uses_sample();
  }
  void init(Context& c, double period_s) const override {
    auto& st = work<State>(c);
    st = State{};
    try {
      st.pq = conv::pq2(param(c, D_), param(c, E_), period_s);
    } catch (const std::invalid_argument& e) {
      throw RunError("block '" + path() + "': " + e.what());
    }
    st.inv_h = 1.0 / period_s;
  }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    const double u = feedthrough_ ? in(c, u_) : 0.0;  // stale unless it feeds through
    if (c.major() && st.in.n_hist > 0)
      st.x = conv::convo2(st.pq, nterm_, st.x_base, conv::reconstructed_input(rec_, st.in.u_base, u),
                          st.in.ud_base, st.in.udd_base);
    const double D = st.pq.D, E = st.pq.E;
    out(c, y_, conv::second_order_output(form_, {param(c, K_), param(c, A_), param(c, B_), param(c, C_)},
                                         D, E, st.x, u));
    out(c, x1_, st.x.x1);
    out(c, x2_, st.x.x2);
    if (x3_) out(c, *x3_, conv::second_order_x3(D, E, st.x, u));
  }
  void sample(Context& c) const override {
    double ud = 0, udd = 0;
    if (ud_) ud = in(c, *ud_);
    if (udd_) udd = in(c, *udd_);
    work<State>(c).in.sample(in(c, u_), ud_ ? &ud : nullptr, udd_ ? &udd : nullptr, work<State>(c).inv_h);
  }
  void update(Context& c) const override {
    auto& st = work<State>(c);
    st.x_base = st.x;
    st.in.commit();
  }
  // x(t_k) = (x1, x2) and the input terms kept from the last major pass (u, u', u'' and the
  // past values the backward differences use), for linear analysis (engine/kernel/discrete_state.hpp).
  static std::size_t discrete_state(const Block& b, Context& c, double** out, std::size_t max) {
    auto& st = static_cast<const ConvolutionSecondOrder&>(b).work<State>(c);
    double* p[] = {&st.x_base.x1, &st.x_base.x2, &st.in.u_base, &st.in.ud_base, &st.in.udd_base, &st.in.u1, &st.in.u2};
    for (std::size_t i = 0; i < 7 && i < max; ++i) out[i] = p[i];
    return 7;
  }
 private:
  bool feedthrough_;
  std::uint32_t u_;
  std::optional<std::uint32_t> ud_, udd_;
  std::uint32_t y_, x1_, x2_;
  std::optional<std::uint32_t> x3_;
  std::uint32_t D_, E_, K_, A_, B_, C_;
  int nterm_;
  conv::SecondOrderForm form_ = conv::SecondOrderForm::Gain;
  conv::Reconstruction rec_ = conv::Reconstruction::Start;
};
const DiscreteStateRegistrar convolution_second_order_discrete_state{"convolution_second_order", &ConvolutionSecondOrder::discrete_state};
ARFDS_REGISTER_BLOCK(ConvolutionSecondOrder, "convolution_second_order",
    "second-order transfer function by convolution (appendix D, table DII)",
    (std::vector<ParamDoc>{pd::text("form", "1/(s2+Ds+E) | K/(s2+Ds+E) | Ks/(s2+Ds+E) | Ks2/(s2+Ds+E) | K(s+A)/(s2+Ds+E) | K(As2+Bs+C)/(s2+Ds+E)", "K/(s2+Ds+E)"),
                           pd::run("D", "1/s", "coefficient of x' (s^2 + D s + E)"),
                           pd::run("E", "1/s^2", "constant of the denominator"),
                           pd::run("K", "-", "gain", 1.0),
                           pd::run("A", "-", "numerator coefficient A", 0.0),
                           pd::run("B", "-", "numerator coefficient B", 0.0),
                           pd::run("C", "-", "numerator coefficient C", 0.0),
                           pd::integer("nterm", "-", "Taylor terms 1|2|3", 1),
                           pd::text("reconstruction", "a | b | c", "a"),
                           pd::boolean("derivative_output", "1 adds the output x3 = u - D x2 - E x1 (then u feeds through)", false)}),
    (std::vector<std::string>{"u", "udot (optional)", "uddot (optional)"}),
    (std::vector<std::string>{"y", "x1", "x2", "x3 (derivative_output: 1)"}))
}  // namespace arfds
