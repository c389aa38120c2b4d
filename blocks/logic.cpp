// logic: boolean and / or / xor over a list, not of one input.
#include <array>
#include <memory>

#include "blocks/by_arity.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
namespace {
enum class LogicOp { And, Or, Not, Xor };

// The fold of `op` over the inputs' truth values (inputs are read, never evaluated, so
// there is nothing to short-circuit).
template <LogicOp Op>
bool fold(bool r, bool v) {
  if constexpr (Op == LogicOp::And) return r && v;
  else if constexpr (Op == LogicOp::Or) return r || v;
  else return r != v;  // Xor
}

// Any number of inputs.
template <LogicOp Op>
class Logic final : public Block {
 public:
  Logic(std::vector<std::uint32_t> u, std::uint32_t y) : u_(std::move(u)), y_(y) {}
  void output(Context& c) const override {
    bool r = Op == LogicOp::And;
    for (auto u : u_) r = fold<Op>(r, in(c, u) != 0.0);
    out(c, y_, r ? 1.0 : 0.0);
  }
 private:
  std::vector<std::uint32_t> u_;
  std::uint32_t y_;
};

// N inputs, unrolled, one class per operator (picked at load): no switch, no loop.
template <LogicOp Op, std::size_t N>
class LogicOf final : public Block {
 public:
  LogicOf(const std::vector<std::uint32_t>& u, std::uint32_t y) : y_(y) {
    for (std::size_t i = 0; i < N; ++i) u_[i] = u[i];
  }
  void output(Context& c) const override {
    const double* sig = c.sig.data();
    if constexpr (Op == LogicOp::Not) {
      c.sig[y_] = lowered::not1(sig[u_[0]]);
    } else if constexpr (N == 2) {
      // The kernels of the lowered operations (engine/kernel/lowered.hpp): the fold below, unrolled.
      const double a = sig[u_[0]], b = sig[u_[1]];
      if constexpr (Op == LogicOp::And) c.sig[y_] = lowered::and2(a, b);
      else if constexpr (Op == LogicOp::Or) c.sig[y_] = lowered::or2(a, b);
      else c.sig[y_] = lowered::xor2(a, b);
    } else if constexpr (N == 3) {
      const double a = sig[u_[0]], b = sig[u_[1]], d = sig[u_[2]];
      if constexpr (Op == LogicOp::And) c.sig[y_] = lowered::and3(a, b, d);
      else if constexpr (Op == LogicOp::Or) c.sig[y_] = lowered::or3(a, b, d);
      else c.sig[y_] = lowered::xor3(a, b, d);
    } else {
      bool r = Op == LogicOp::And;
      for (std::size_t i = 0; i < N; ++i) r = fold<Op>(r, sig[u_[i]] != 0.0);
      c.sig[y_] = lowered::truth(r);
    }
  }
  bool lower(LoweredOp& op) const override {
    if constexpr (Op == LogicOp::Not) {
      op = {.code = LoweredOp::Not, .y = y_, .a = u_[0]};
      return true;
    } else if constexpr (N == 2 || N == 3) {
      constexpr LoweredOp::Code code =
          Op == LogicOp::And ? (N == 2 ? LoweredOp::And2 : LoweredOp::And3)
          : Op == LogicOp::Or ? (N == 2 ? LoweredOp::Or2 : LoweredOp::Or3)
                              : (N == 2 ? LoweredOp::Xor2 : LoweredOp::Xor3);
      op = {.code = code, .y = y_, .a = u_[0], .b = u_[1], .c = u_[N - 1]};  // c = b for N = 2, unread
      return true;
    } else {
      return false;
    }
  }
 private:
  std::array<std::uint32_t, N> u_;
  std::uint32_t y_;
};

template <LogicOp Op>
struct LogicFamily {
  template <std::size_t N>
  using Fixed = LogicOf<Op, N>;
};

template <LogicOp Op>
std::unique_ptr<Block> make_logic_of(std::vector<std::uint32_t> u, std::uint32_t y) {
  const std::size_t n = u.size();
  return make_by_arity<LogicFamily<Op>::template Fixed, 3, Logic<Op>>(n, std::move(u), y);
}

std::unique_ptr<Block> make_logic(BlockSetup& s) {
  const std::string o = s.text("op");
  s.output_depends_on(OutputDependence::InputsOnly);
  if (o != "and" && o != "or" && o != "not" && o != "xor")
    s.fail("op must be and, or, not or xor, not '" + o + "'");
  std::vector<std::uint32_t> u = s.input_list(1, SigType::Bool);
  if (o == "not" && u.size() != 1) s.fail("op 'not' takes exactly one input");
  const std::uint32_t y = s.output("y", SigType::Bool);
  if (o == "and") return make_logic_of<LogicOp::And>(std::move(u), y);
  if (o == "or") return make_logic_of<LogicOp::Or>(std::move(u), y);
  if (o == "xor") return make_logic_of<LogicOp::Xor>(std::move(u), y);
  return std::make_unique<LogicOf<LogicOp::Not, 1>>(u, y);
}
}  // namespace

ARFDS_REGISTER_BLOCK_FACTORY(Logic, "logic", "boolean and|or|xor of the inputs, or not",
    (std::vector<ParamDoc>{pd::text("op", "and|or|not|xor (not: one input)").one_of({"and", "or", "not", "xor"})}),
    (std::vector<std::string>{"u1..un (bool, list)"}), (std::vector<std::string>{"y (bool)"}), make_logic)
}  // namespace arfds
