// daveml: a DAVE-ML model (daveml/model.hpp) as one block.
//   {name: aero, type: daveml, params: {file: F16_aero.dml}, inputs: {vt: airspeed, alpha: aoa}}
// Input ports are the file's isInput variables and constants, output ports its isOutput
// variables, both by varID, with the file's units on the outputs. An input left
// unconnected holds the file's initialValue. The model is parsed once per diagram load and shared by all runs;
// each run owns a scratch array (variables + expression stack) made in init().
#include <memory>
#include <optional>
#include <vector>

#include "daveml/model.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"

namespace arfds {
namespace {

class DavemlBlock final : public Block {
 public:
  explicit DavemlBlock(BlockSetup& s) {
    s.output_depends_on(OutputDependence::InputsOnly);
    const auto file = s.resolve_path(s.text("file"));
    model_ = s.shared<daveml::Model>(file.string(), [&] { return daveml::Model::load(file.string()); });
    // Ports: every variable the file does not compute -- its isInput variables and its
    // constants, which some files use as inputs without flagging them (twostage_inertia.dml's
    // stagedFlag and fuel used). Unconnected, each holds its initialValue.
    const auto& vars = model_->variables();
    for (std::uint32_t v = 0; v < vars.size(); ++v) {
      if (vars[v].computed) continue;
      if (auto id = s.optional_input(vars[v].id)) ins_.push_back({*id, v});
    }
    for (const auto v : model_->outputs()) {
      const auto& var = model_->variables()[v];
      outs_.push_back({s.output(var.id, SigType::Real, var.units), v});
    }
    s.per_run_object<std::vector<double>>();
  }
  void init(Context& c, double) const override {
    auto scratch = std::make_shared<std::vector<double>>(model_->scratch_size(), 0.0);
    model_->reset(scratch->data());
    set_object(c, scratch);
  }
  // The scratch holds the function's variables, set from the inputs and computed again at
  // every pass: nothing carries from one pass to the next (Simulation::snapshot).
  ObjectState object_state() const override { return ObjectState::Scratch; }
  void output(Context& c) const override {
    double* v = object<std::vector<double>>(c)->data();
    for (const auto& p : ins_) v[p.var] = in(c, p.sig);
    model_->evaluate(v);
    for (const auto& p : outs_) out(c, p.sig, v[p.var]);
  }

 private:
  struct Port {
    std::uint32_t sig, var;
  };
  std::shared_ptr<const daveml::Model> model_;
  std::vector<Port> ins_, outs_;
};

}  // namespace

ARFDS_REGISTER_BLOCK(DavemlBlock, "daveml", "a DAVE-ML (AIAA S-119) model: tables and MathML calculations from a .dml file",
    (std::vector<ParamDoc>{pd::path("file", ".dml file (relative to the diagram)")}),
    (std::vector<std::string>{"varID.. (the file's isInput variables and constants by varID; unconnected: initialValue)"}),
    (std::vector<std::string>{"varID.. (the file's isOutput variables by varID, in the file's units)"}))

}  // namespace arfds
