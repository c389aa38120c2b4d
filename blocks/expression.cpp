// expression: y = f(named inputs), muparser syntax. The expression is compiled at load to
// report syntax errors and unknown variables with the block's location; since muparser
// binds variables by address, each run builds its own parser in init() (a per-run object,
// BlockSetup::per_run_object) over a per-run array of input values.
#include <muParser.h>
#include <memory>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
class Expression final : public Block {
 public:
  struct Compiled {
    mu::Parser parser;
    std::vector<double> vars;
  };
  explicit Expression(BlockSetup& s) : expr_(s.text("expr")) {
    s.output_depends_on(OutputDependence::InputsOnly);
    const YamlNode ins = s.node()["inputs"];
    if (ins && !ins.IsMap()) s.fail(ins, "expression inputs must be a map {variable: signal}");
    if (ins)
      for (const auto& kv : ins) names_.push_back(kv.first.as<std::string>());
    for (const auto& n : names_) u_.push_back(s.input(n));
    y_ = s.output("y");
    s.per_run_object<Compiled>();
    try {  // load-time check
      auto c = make(nullptr);
      c->parser.Eval();
    } catch (const mu::Parser::exception_type& e) {
      s.fail("expr '" + expr_ + "': " + e.GetMsg());
    }
  }
  void init(Context& c, double) const override {
    try {
      set_object(c, make(nullptr));
    } catch (const mu::Parser::exception_type& e) {
      throw RunError("block '" + path() + "': " + e.GetMsg());
    }
  }
  // The parser and its variables are set from the inputs at every pass (Simulation::snapshot).
  ObjectState object_state() const override { return ObjectState::Scratch; }
  void output(Context& c) const override {
    auto* comp = object<Compiled>(c);
    for (std::size_t i = 0; i < u_.size(); ++i) comp->vars[i] = in(c, u_[i]);
    double y;
    try {
      y = comp->parser.Eval();
    } catch (const mu::Parser::exception_type& e) {
      throw RunError("block '" + path() + "': " + e.GetMsg());
    }
    out(c, y_, y);
  }
 private:
  std::shared_ptr<Compiled> make(void*) const {
    auto c = std::make_shared<Compiled>();
    c->vars.assign(names_.size(), 1.0);
    for (std::size_t i = 0; i < names_.size(); ++i) c->parser.DefineVar(names_[i], &c->vars[i]);
    c->parser.SetExpr(expr_);
    return c;
  }
  std::string expr_;
  std::vector<std::string> names_;
  std::vector<std::uint32_t> u_;
  std::uint32_t y_ = 0;
};
ARFDS_REGISTER_BLOCK(Expression, "expression", "y = expr(inputs) (muparser)",
    (std::vector<ParamDoc>{pd::text("expr", "muparser expression over the input names")}),
    (std::vector<std::string>{"<var> (named inputs {var: signal}, any names)"}), (std::vector<std::string>{"y"}))
}  // namespace arfds
