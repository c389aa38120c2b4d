// logic: boolean and / or / xor over a list, not of one input.
#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"
namespace arfds {
class Logic final : public Block {
 public:
  enum class Op { And, Or, Not, Xor };
  explicit Logic(BlockSetup& s) : op_(parse(s, s.text("op"))) {
    s.output_depends_on(OutputDependence::InputsOnly);
    u_ = s.input_list(1, SigType::Bool);
    if (op_ == Op::Not && u_.size() != 1) s.fail("op 'not' takes exactly one input");
    y_ = s.output("y", SigType::Bool);
  }
  void output(Context& c) const override {
    bool r = false;
    switch (op_) {
      case Op::And:
        r = true;
        for (auto u : u_) r = r && in(c, u) != 0.0;
        break;
      case Op::Or:
        for (auto u : u_) r = r || in(c, u) != 0.0;
        break;
      case Op::Not: r = in(c, u_[0]) == 0.0; break;
      case Op::Xor:
        for (auto u : u_) r = r != (in(c, u) != 0.0);
        break;
    }
    out(c, y_, r ? 1.0 : 0.0);
  }
 private:
  static Op parse(BlockSetup& s, const std::string& o) {
    if (o == "and") return Op::And;
    if (o == "or") return Op::Or;
    if (o == "not") return Op::Not;
    if (o == "xor") return Op::Xor;
    s.fail("op must be and, or, not or xor, not '" + o + "'");
  }
  Op op_;
  std::vector<std::uint32_t> u_;
  std::uint32_t y_ = 0;
};
ARFDS_REGISTER_BLOCK(Logic, "logic", "boolean and|or|xor of the inputs, or not",
    (std::vector<ParamDoc>{{"op", "-", "and|or|not|xor", "required"}}),
    (std::vector<std::string>{"u1..un (bool, list)"}), (std::vector<std::string>{"y (bool)"}))
}  // namespace arfds
