// sum: a summing junction, y = bias + sum_i sign_i * gain_i * u_i. Signs a string
// like "+-+" (default all +); gains a list of constants (default all 1), so a
// weighted junction such as the listing's DELAC2 = EA2 + .1*EA2I (005020) is one block.
#include <array>
#include <memory>

#include "blocks/by_arity.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
namespace {
struct SumConfig {
  std::vector<std::uint32_t> u;
  std::vector<double> coef;  // sign_i * gain_i
  double bias = 0.0;
  std::uint32_t y = 0;
};

SumConfig read_sum(BlockSetup& s) {
  SumConfig c;
  c.u = s.input_list(1);
  c.y = s.output("y");
  s.output_depends_on(OutputDependence::InputsOnly);
  const std::string signs = s.has("signs") ? s.text("signs") : std::string(c.u.size(), '+');
  if (signs.size() != c.u.size())
    s.fail("signs '" + signs + "' has " + std::to_string(signs.size()) + " characters for " +
           std::to_string(c.u.size()) + " inputs");
  const std::vector<double> gains = s.has("gains") ? s.reals("gains") : std::vector<double>(c.u.size(), 1.0);
  if (gains.size() != c.u.size())
    s.fail("gains has " + std::to_string(gains.size()) + " values for " +
           std::to_string(c.u.size()) + " inputs");
  for (std::size_t i = 0; i < signs.size(); ++i) {
    const char ch = signs[i];
    if (ch != '+' && ch != '-') s.fail("signs may contain only '+' and '-', not '" + signs + "'");
    c.coef.push_back(ch == '+' ? gains[i] : -gains[i]);
  }
  c.bias = s.constant("bias");
  return c;
}

// Any number of inputs.
class Sum final : public Block {
 public:
  explicit Sum(SumConfig c) : u_(std::move(c.u)), coef_(std::move(c.coef)), bias_(c.bias), y_(c.y) {}
  void output(Context& c) const override {
    double acc = bias_;
    for (std::size_t i = 0; i < u_.size(); ++i) acc += coef_[i] * in(c, u_[i]);
    out(c, y_, acc);
  }
 private:
  std::vector<std::uint32_t> u_;
  std::vector<double> coef_;
  double bias_;
  std::uint32_t y_;
};

// N inputs, unrolled, indices and coefficients inside the object: the autopilot's
// junctions have 1 to 4 inputs, and this is the block the major pass runs most often.
// The same operations in the same order as Sum (bias, then each term), so the same bits.
template <std::size_t N>
class SumOf final : public Block {
 public:
  explicit SumOf(const SumConfig& c) : bias_(c.bias), y_(c.y) {
    for (std::size_t i = 0; i < N; ++i) u_[i] = c.u[i], coef_[i] = c.coef[i];
  }
  void output(Context& c) const override {
    const double* sig = c.sig.data();
    if constexpr (N == 1) {
      c.sig[y_] = lowered::affine1(bias_, coef_[0], sig[u_[0]]);
    } else if constexpr (N == 2) {
      c.sig[y_] = lowered::affine2(bias_, coef_[0], sig[u_[0]], coef_[1], sig[u_[1]]);
    } else if constexpr (N == 3) {
      c.sig[y_] = lowered::affine3(bias_, coef_[0], sig[u_[0]], coef_[1], sig[u_[1]], coef_[2], sig[u_[2]]);
    } else {
      double acc = bias_;
      for (std::size_t i = 0; i < N; ++i) acc += coef_[i] * sig[u_[i]];
      c.sig[y_] = acc;
    }
  }
  bool lower(LoweredOp& op) const override {
    if constexpr (N > 3) {
      return false;
    } else {
      op = {.code = N == 1 ? LoweredOp::Affine1 : (N == 2 ? LoweredOp::Affine2 : LoweredOp::Affine3),
            .y = y_};
      std::uint32_t* in[3] = {&op.a, &op.b, &op.c};
      for (std::size_t i = 0; i < N; ++i) *in[i] = u_[i], op.k[i] = coef_[i];
      op.k[3] = bias_;
      return true;
    }
  }
 private:
  std::array<double, N> coef_;
  double bias_;
  std::array<std::uint32_t, N> u_;
  std::uint32_t y_;
};

std::unique_ptr<Block> make_sum(BlockSetup& s) {
  SumConfig c = read_sum(s);
  const std::size_t n = c.u.size();
  return make_by_arity<SumOf, 4, Sum>(n, std::move(c));
}
}  // namespace

ARFDS_REGISTER_BLOCK_FACTORY(Sum, "sum", "y = bias + sum of sign_i * gain_i * u_i",
    (std::vector<ParamDoc>{pd::text("signs", "one + or - per input, e.g. +-+").computed_default("all +"),
                           pd::reals("gains", "-", "one constant per input").computed_default("all 1"),
                           pd::real("bias", "units of y", "constant added", 0.0)}),
    (std::vector<std::string>{"u1..un (list)"}), (std::vector<std::string>{"y"}), make_sum)
}  // namespace arfds
