// Simulation::snapshot()/restore() carry the state blocks keep in per-run objects
// (Context::objects), so perturbed runs of linear analysis start from the same state; a
// block whose object a snapshot cannot copy is refused by name. Two test block types: a
// running sum y(k+1) = y(k) + u(k) kept in a per-run object, with and without the copy.
#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
#include "linear/linearize.hpp"

using namespace arfds;
using namespace arfds::linear;

namespace {

struct Acc {
  double sum = 0, pending = 0;
};
class ObjectSum : public Block {
 public:
  explicit ObjectSum(BlockSetup& s) : u_(s.input("u", SigType::Real, false)), y_(s.output("y")) {
    s.per_run_object<Acc>();
    s.output_depends_on(OutputDependence::DiscreteState);
    s.uses_sample();
  }
  void init(Context& c, double) const override { set_object(c, std::make_shared<Acc>()); }
  void output(Context& c) const override { out(c, y_, object<Acc>(c)->sum); }
  void sample(Context& c) const override { object<Acc>(c)->pending = in(c, u_); }
  void update(Context& c) const override { object<Acc>(c)->sum += object<Acc>(c)->pending; }

 private:
  std::uint32_t u_, y_;
};
class CopiedSum final : public ObjectSum {
 public:
  using ObjectSum::ObjectSum;
  ObjectState object_state() const override { return ObjectState::Copied; }
  std::shared_ptr<void> save_object(const Context& c) const override { return std::make_shared<Acc>(*object<Acc>(c)); }
  void restore_object(Context& c, const void* saved) const override { *object<Acc>(c) = *static_cast<const Acc*>(saved); }
};
// A negative control: says Copied but puts nothing back.
class ForgetfulSum final : public ObjectSum {
 public:
  using ObjectSum::ObjectSum;
  ObjectState object_state() const override { return ObjectState::Copied; }
  std::shared_ptr<void> save_object(const Context& c) const override { return std::make_shared<Acc>(*object<Acc>(c)); }
};
ARFDS_REGISTER_BLOCK(ForgetfulSum, "test_object_sum_forgetful", "running sum in a per-run object (never restored)",
                     (std::vector<ParamDoc>{}), (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
ARFDS_REGISTER_BLOCK(CopiedSum, "test_object_sum_copied", "running sum in a per-run object (copied by snapshots)",
                     (std::vector<ParamDoc>{}), (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))
ARFDS_REGISTER_BLOCK(ObjectSum, "test_object_sum", "running sum in a per-run object (not copied)",
                     (std::vector<ParamDoc>{}), (std::vector<std::string>{"u"}), (std::vector<std::string>{"y"}))

std::shared_ptr<const Diagram> sum_diagram(const std::string& type) {
  return Diagram::load_string("diagram: object_sum\ninputs: [u]\nblocks:\n  - {name: acc, type: " + type +
                              ", inputs: {u: u}}\n  - {name: lag, type: unit_delay, inputs: {u: acc.y}}\n", "object_sum.yaml");
}

}  // namespace

TEST_CASE("snapshots carry state kept in per-run objects", "[linear][snapshot]") {
  Simulation sim(sum_diagram("test_object_sum_copied"));
  const auto u = *sim.diagram().find_signal("u");
  const auto y = *sim.diagram().find_signal("acc.y");
  sim.start();
  sim.set_input(u, 1.0);
  for (int k = 0; k < 5; ++k) {
    sim.evaluate();
    sim.step();
  }
  sim.evaluate();
  const double y5 = sim.signal(y);
  CHECK(y5 == 5.0);  // 1 per step
  const auto snap = sim.snapshot();
  for (int round = 0; round < 3; ++round) {
    sim.restore(snap);
    sim.reevaluate();
    CHECK(sim.signal(y) == y5);
    for (int k = 0; k < 4; ++k) {
      sim.step();
      sim.evaluate();
    }
    CHECK(sim.signal(y) == y5 + 4.0);  // the same from every restore
  }
  // Linearising: each perturbed run steps once, adding its u to the sum. acc.y is read
  // before the step, so it does not depend on u (D = 0) -- unless a run started from the
  // sum the previous run left (then D = (0 - delta) / (2 delta) = -0.5).
  OperatingPointSpec spec;
  spec.at_s = 0.2;
  OperatingPoint op(sum_diagram("test_object_sum_copied"), spec);
  const LinearModel m = linearize_discrete(op, {"u"}, {"acc.y"});
  REQUIRE(m.D.size() == 1);
  CHECK(m.D(0, 0) == 0.0);
  CHECK(m.y0[0] == 0.0);
  // The control: the same block whose object is never restored carries the sum over.
  OperatingPoint bad(sum_diagram("test_object_sum_forgetful"), spec);
  CHECK(linearize_discrete(bad, {"u"}, {"acc.y"}).D(0, 0) == Approx(-0.5));
}

TEST_CASE("a block whose per-run object a snapshot cannot copy is refused", "[linear][snapshot][errors]") {
  OperatingPointSpec spec;
  spec.at_s = 0.2;
  CHECK_THROWS_WITH(OperatingPoint(sum_diagram("test_object_sum"), spec),
                    Catch::Contains("block 'acc' keeps state in a per-run object that a snapshot cannot copy"));
}
