// convolution_first_order: a table-DI transfer function integrated by convolution
// (appendix D; PQ1 at init, CONVO1 per step as at 006166). The state x1(t_k) is formed at
// the major pass of step k from x1(t_{k-1}) and the reconstructed input over
// [t_{k-1}, t_k]: case a uses u(t_{k-1}) with NTERM Taylor terms (the listing), b uses
// u(t_k), c the mean (b and c: NTERM 1, as appendix D defines them). The output equation
// uses the input of the current pass.
// Direct feedthrough: only the forms with numerator dynamics (Ks/(s+W), K(As+B)/(s+W)),
// reconstructions b and c, and the optional xdot output read the current input; the
// 1/(s+W) and K/(s+W) forms with case a output the state alone and so break algebraic
// loops (the listing's 1/(s+2) a_y filter, CON1(2,6), closes such a loop through the RCS).
// The input terms for the next state are read in sample(), after every output().
#include "blocks/convolution.hpp"
#include "blocks/taylor_input.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/discrete_state.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
namespace {
// Whether the output at a pass reads that pass's input (see the file comment).
bool first_order_feedthrough(BlockSetup& s) {
  if (s.flag("derivative_output")) return true;
  try {
    const auto f = conv::parse_first_order_form(s.text("form"));
    const auto r = conv::parse_reconstruction(s.text("reconstruction"));
    return f == conv::FirstOrderForm::GainS || f == conv::FirstOrderForm::GainLead ||
           r != conv::Reconstruction::Start;
  } catch (const std::invalid_argument&) {
    return true;  // reported by the constructor
  }
}
}  // namespace

class ConvolutionFirstOrder final : public Block {
 public:
  struct State {
    conv::FirstOrderPQ pq;
    conv::TaylorInput in;
    double x_base, x1, inv_h;
  };
  explicit ConvolutionFirstOrder(BlockSetup& s)
      : feedthrough_(first_order_feedthrough(s)),
        u_(s.input("u", SigType::Real, feedthrough_)),
        ud_(s.optional_input("udot", SigType::Real, false)),
        udd_(s.optional_input("uddot", SigType::Real, false)),
        y_(s.output("y")), x_(s.output("x")),
        W_(s.param("W")),
        K_(s.param("K")), A_(s.param("A")),
        B_(s.param("B")),
        x0_(s.param("initial")),
        nterm_(static_cast<int>(s.constant("nterm"))) {
    s.output_depends_on(OutputDependence::DiscreteState);
    try {
      form_ = conv::parse_first_order_form(s.text("form"));
      rec_ = conv::parse_reconstruction(s.text("reconstruction"));
    } catch (const std::invalid_argument& e) {
      s.fail(e.what());
    }
    if (nterm_ < 1 || nterm_ > 3) s.fail("nterm must be 1, 2 or 3");
    if (rec_ != conv::Reconstruction::Start && nterm_ != 1)
      s.fail("reconstructions b and c are defined with u' = u'' = 0 (appendix D): use nterm 1");
    if (s.flag("derivative_output")) xdot_ = s.output("xdot");
    s.work<State>();
    s.uses_sample();
  }
  void init(Context& c, double period_s) const override {
    auto& st = work<State>(c);
    st = State{};
    try {
      st.pq = conv::pq1(param(c, W_), period_s);
    } catch (const std::invalid_argument& e) {
      throw RunError("block '" + path() + "': " + e.what());
    }
    st.inv_h = 1.0 / period_s;
    st.x1 = st.x_base = param(c, x0_);
  }
  void output(Context& c) const override {
    auto& st = work<State>(c);
    // Only read when the block feeds through (otherwise the value may be stale).
    const double u = feedthrough_ ? in(c, u_) : 0.0;
    if (c.major() && st.in.n_hist > 0)
      st.x1 = conv::convo1(st.pq, nterm_, st.x_base, conv::reconstructed_input(rec_, st.in.u_base, u),
                           st.in.ud_base, st.in.udd_base);
    const double W = st.pq.W;
    out(c, y_, conv::first_order_output(form_, {param(c, K_), param(c, A_), param(c, B_)}, W, st.x1, u));
    out(c, x_, st.x1);
    if (xdot_) out(c, *xdot_, conv::first_order_xdot(W, st.x1, u));
  }
  void sample(Context& c) const override {
    double ud = 0, udd = 0;
    if (ud_) ud = in(c, *ud_);
    if (udd_) udd = in(c, *udd_);
    work<State>(c).in.sample(in(c, u_), ud_ ? &ud : nullptr, udd_ ? &udd : nullptr, work<State>(c).inv_h);
  }
  void update(Context& c) const override {
    auto& st = work<State>(c);
    st.x_base = st.x1;
    st.in.commit();
  }
  // x(t_k) and the input terms kept from the last major pass (u, u', u'' and the past
  // values the backward differences use), for linear analysis (engine/kernel/discrete_state.hpp).
  static std::size_t discrete_state(const Block& b, Context& c, double** out, std::size_t max) {
    auto& st = static_cast<const ConvolutionFirstOrder&>(b).work<State>(c);
    double* p[] = {&st.x_base, &st.in.u_base, &st.in.ud_base, &st.in.udd_base, &st.in.u1, &st.in.u2};
    for (std::size_t i = 0; i < 6 && i < max; ++i) out[i] = p[i];
    return 6;
  }
 private:
  bool feedthrough_;
  std::uint32_t u_;
  std::optional<std::uint32_t> ud_, udd_;
  std::uint32_t y_, x_;
  std::optional<std::uint32_t> xdot_;
  std::uint32_t W_, K_, A_, B_, x0_;
  int nterm_;
  conv::FirstOrderForm form_ = conv::FirstOrderForm::Gain;
  conv::Reconstruction rec_ = conv::Reconstruction::Start;
};
const DiscreteStateRegistrar convolution_first_order_discrete_state{"convolution_first_order", &ConvolutionFirstOrder::discrete_state};
ARFDS_REGISTER_BLOCK(ConvolutionFirstOrder, "convolution_first_order",
    "first-order transfer function by convolution (appendix D, table DI)",
    (std::vector<ParamDoc>{pd::text("form", "1/(s+W) | K/(s+W) | Ks/(s+W) | K(As+B)/(s+W)", "K/(s+W)"),
                           pd::run("W", "1/s", "negative of the root"),
                           pd::run("K", "-", "gain", 1.0),
                           pd::run("A", "s", "lead coefficient", 0.0),
                           pd::run("B", "-", "constant numerator coefficient", 1.0),
                           pd::integer("nterm", "-", "Taylor terms 1|2|3", 1),
                           pd::text("reconstruction", "a (u(t_k)) | b (u(t_k+h)) | c (average)", "a"),
                           pd::run("initial", "-", "state x1 at t0", 0.0),
                           pd::boolean("derivative_output", "1 adds the output xdot = u - W x (then u feeds through)", false)}),
    (std::vector<std::string>{"u", "udot (optional)", "uddot (optional)"}),
    (std::vector<std::string>{"y", "x", "xdot (derivative_output: 1)"}))
}  // namespace arfds
