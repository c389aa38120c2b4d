// expression: y = f(named inputs), for the algebra the report's figures write
// inline. Parsed with muparser (Debian libmuparser-dev): checked once at load,
// and compiled per run in init() with its variables bound to that run's signal
// slots, so the per-step path is one bytecode evaluation, never a re-parse.
#include <muParser.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/block.hpp"
#include "engine/block_setup.hpp"
#include "engine/registry.hpp"

namespace arfds {
namespace {

class Expression final : public Block {
 public:
  explicit Expression(BlockSetup& s) : expr_(s.text("expr")), y_(s.output("y")) {
    const YAML::Node ins = s.node()["inputs"];
    if (ins && !ins.IsMap()) s.fail(ins, "expression inputs must be a map {variable: signal}");
    if (ins)
      for (auto it = ins.begin(); it != ins.end(); ++it) {
        const std::string var = it->first.Scalar();
        vars_.emplace_back(var, s.input(var));
      }
    // Check the expression now, so a mistake is a load error with a location.
    try {
      mu::Parser p;
      std::vector<double> dummy(vars_.size(), 1.0);
      for (std::size_t i = 0; i < vars_.size(); ++i) p.DefineVar(vars_[i].first, &dummy[i]);
      p.SetExpr(expr_);
      p.Eval();
    } catch (const mu::Parser::exception_type& e) {
      s.fail(s.node()["params"]["expr"], "expression '" + expr_ + "': " + e.GetMsg());
    }
    s.per_run_object();
  }

  void init(Context& c, double) const override {
    auto p = std::make_shared<mu::Parser>();
    for (const auto& [var, sig] : vars_) p->DefineVar(var, &c.sig[sig]);
    p->SetExpr(expr_);
    set_object(c, std::move(p));
  }

  void output(Context& c) const override { out(c, y_, object<mu::Parser>(c)->Eval()); }

 private:
  std::string expr_;
  std::vector<std::pair<std::string, std::uint32_t>> vars_;
  std::uint32_t y_;
};

}  // namespace

ARFDS_REGISTER_BLOCK(Expression, "expression",
                     "y = expr(inputs): muparser syntax (sin, cos, sqrt, abs, min, max, ?:, _pi), "
                     "variables named by the input map; compiled once per run",
                     (std::vector<ParamDoc>{{"expr", "-", "the expression, e.g. \"k*sin(a*_pi/180)\"", "required"}}),
                     (std::vector<std::string>{"<variable>: signal (map form)"}),
                     (std::vector<std::string>{"y"}))

}  // namespace arfds
