// Block `rcs_moments`: RCS moments with aerodynamic interference and propellant
// used (rcs_interference.hpp; listing 003650-003725, 004706-004762). In the listing
// this code runs at the major pass only (004104 IF(INT-1)540,540,580), so the
// block is meant for `rate: step`. FUELUSE integrates jets x h once per step.
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
#include "models/physics/aero_block_util.hpp"
#include "models/physics/rcs_interference.hpp"

namespace arfds {

class RcsMomentsBlock final : public Block {
 public:
  struct State {
    double jet_seconds;  // TROLN+TROLP+TPITN+TPITP+TYAWN+TYAWP, committed steps
    double pending;      // this step's jets x h, set at the major pass
    double period_s;     // the block's update interval: h, or the control sample time
  };

  explicit RcsMomentsBlock(BlockSetup& s) {
    const std::string file = aero_vehicle_path(s);
    rcs_ = aero_load_for_block(
        s, [&] { return *s.shared<RcsInterference>(file, [&] { return RcsInterference::from_node(s.yaml_file(file), file); }); });
    static constexpr const char* kJets[6] = {"ROLP", "ROLN", "PITP", "PITN", "YAWP", "YAWN"};
    for (int i = 0; i < 6; ++i) jets_[i] = s.input(kJets[i]);
    qbar_ = s.input("qbar_psf");
    mach_ = s.input("mach");
    emx_ = s.output("EMX", SigType::Real, "ft-lbf");
    emy_ = s.output("EMY", SigType::Real, "ft-lbf");
    emz_ = s.output("EMZ", SigType::Real, "ft-lbf");
    fuel_ = s.output("FUELUSE", SigType::Real, "lb");
    s.work<State>();
    s.uses_update();
  }

  void init(Context& ctx, double period_s) const override { work<State>(ctx) = State{0.0, 0.0, period_s}; }

  void output(Context& ctx) const override {
    RcsJetCounts n{in(ctx, jets_[0]), in(ctx, jets_[1]), in(ctx, jets_[2]),
                   in(ctx, jets_[3]), in(ctx, jets_[4]), in(ctx, jets_[5])};
    const RcsMoments m = rcs_.moments(n, rcs_.factors(in(ctx, qbar_), in(ctx, mach_)));
    out(ctx, emx_, m.emx_ftlbf);
    out(ctx, emy_, m.emy_ftlbf);
    out(ctx, emz_, m.emz_ftlbf);
    State& st = work<State>(ctx);
    // 004742-004762: T*** += jets*H at the major pass; FUELUSE includes this step. The jets
    // stay on for the block's whole update interval (h, or the control sample time).
    if (ctx.major()) st.pending = n.total() * st.period_s;
    out(ctx, fuel_, rcs_.fuel_per_jet_second_lbps() * (st.jet_seconds + st.pending));
  }

  void update(Context& ctx) const override {
    State& st = work<State>(ctx);
    st.jet_seconds += st.pending;
    st.pending = 0.0;
  }

 private:
  RcsInterference rcs_;
  std::uint32_t jets_[6] = {};
  std::uint32_t qbar_ = 0, mach_ = 0, emx_ = 0, emy_ = 0, emz_ = 0, fuel_ = 0;
};

ARFDS_REGISTER_BLOCK(RcsMomentsBlock, "rcs_moments",
    "RCS moments EMX, EMY, EMZ [ft-lbf] from jet counts with the table BI aerodynamic-"
    "interference factors (vs qbar 0..20 psf, vs Mach above 20 psf), and FUELUSE [lb] at "
    "TISPH lb per jet-second; use rate: step",
    (std::vector<ParamDoc>{pd::path("vehicle", "vehicle YAML file (rcs: section), relative to the diagram")}),
    (std::vector<std::string>{"ROLP", "ROLN", "PITP", "PITN", "YAWP", "YAWN", "qbar_psf", "mach"}),
    (std::vector<std::string>{"EMX [ft-lbf]", "EMY [ft-lbf]", "EMZ [ft-lbf]", "FUELUSE [lb]"}))

}  // namespace arfds
