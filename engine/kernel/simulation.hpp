// One run of a loaded Diagram: the scheduler and the integrators.
//
// A step of length h, as the listing's IGRATE1 with its pass flag INT:
//   pass 0 (major): every block whose rate hits evaluates output() at the
//            completed state (t_n, x_n); then derivatives(); observers record.
//   passes 1..k-1 (minor): Continuous-rate blocks only, at the scheme's
//            intermediate states; Step and Sampled blocks hold their outputs.
//   then x_{n+1} is formed, and update() runs for blocks that had a hit at
//   pass 0 (the listing's CONVOL and MODLAG calls, 006166-006226).
// Schemes (listing ISKEM): 1 RK2 (Heun), 2 RK4, 3 Adams-Moulton 2nd order
// (AB2 predictor, trapezoidal corrector), 4 Adams-Moulton 4th order (AB4 /
// AM4), the AM schemes self-starting with RK steps of their order;
// predictor_only (function switch 2) drops the corrector pass.
// What each pass evaluates is planned per run (plan_passes in pass_plan.cpp, from
// each block's OutputDependence): fixed blocks, minor-pass skips, common subexpressions.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/kernel/context.hpp"
#include "engine/kernel/diagram.hpp"

namespace arfds {

namespace detail {
template <class F, std::size_t... I>
inline bool call_sites(const Block* const* p, std::size_t n, F& f, std::index_sequence<I...>) {
  return ((I < n ? (f(p[I]), true) : false) && ...);
}
}  // namespace detail

// f(b) for each block b of a list that is the same on every pass or step, from one call site
// per position: the first kSites entries through an unrolled sequence, the rest in a loop.
// Each of those sites then always calls the same block, and the CPU predicts its indirect
// call; from one shared site the target changes on every call and is mostly mispredicted
// (docs/architecture.md, "One call site per position"). Each f (a lambda: its own type) gets
// its own copy of the sites.
template <std::size_t kSites, class F>
inline void call_each(const std::vector<const Block*>& list, F&& f) {
  const Block* const* p = list.data();
  const std::size_t n = list.size();
  if (!detail::call_sites(p, n, f, std::make_index_sequence<kSites>{})) return;
  for (std::size_t i = kSites; i < n; ++i) f(p[i]);
}

// A sampled block's period is at most this many integration steps (a 32-bit count).
inline constexpr std::uint32_t kMaxSampleStride = 0xFFFFFFFFu;
// The integration rate is at most this (h >= 1 us): a faster rate is a typo (1e300), and
// would spend any time or output budget without the simulated time moving.
inline constexpr double kMaxStepsPerSecond = 1e6;

enum class Scheme : int { RK2 = 1, RK4 = 2, AM2 = 3, AM4 = 4 };

struct RunOptions {
  double steps_per_second = 25.0;  // IDELT: h = 1/IDELT s
  Scheme scheme = Scheme::RK2;     // ISKEM
  bool predictor_only = false;     // function switch 2 (Adams-Moulton only)
  bool check_finite = true;        // stop with the producing block on NaN/Inf
  // Skip work that cannot change a value (plan_passes): blocks fixed for the run run
  // once, minor passes run only blocks whose output can move, and a repeated block
  // copies its twin. false evaluates every block on every pass as drawn; the results
  // are the same bit for bit (tests/engine/test_pass_plan.cpp).
  bool plan_passes = true;
  // With plan_passes: runs of lowered blocks (engine/kernel/lowered.hpp) use their compiled code
  // when the program has it for exactly those operations (`arfds codegen`); false
  // interprets every tape. The same bits either way (tests/orbiter/test_pass_plan_orbiter.cpp).
  bool compiled_tapes = true;
  double t0_s = 0.0;               // TIC
};

class Simulation {
 public:
  explicit Simulation(std::shared_ptr<const Diagram> diagram);

  const Diagram& diagram() const { return *diagram_; }

  // ---- before start() ------------------------------------------------------
  RunOptions& options() { return opts_; }
  void set_param(std::uint32_t id, double value);
  void set_param(const std::string& name, double value);  // throws RunError for unknown names
  double param(std::uint32_t id) const { return ctx_.params[id]; }
  // ---- between steps: a parameter changed live (engine/kernel/live_param.cpp) -------
  // Sets the parameter from the next pass on, re-deriving what each block that reads it
  // computed from it at reset (its init() run again on copies of the run, with the old and
  // the new value: the words that differ take the new value, the rest of the block's state
  // is kept), then plans the passes again. Throws RunError, the run unchanged, when the
  // parameter cannot change live: it sets a block's rate, a continuous state's initial
  // value or discrete state that has moved since reset, a block's per-run object, or is
  // read by no block (a run option such as IDELT). Before start(): set_param().
  void set_param_live(std::uint32_t id, double value);

  // ---- reset: allocate, resolve rates, init blocks (initial conditions) ----
  void start();
  bool started() const { return started_; }

  // ---- hold: evaluate the major pass at the current state, no integration --
  void evaluate();
  // ---- operate -------------------------------------------------------------
  void step();
  void run_until(double t_end_s);

  // ---- signals --------------------------------------------------------------
  double time() const { return t0_ + static_cast<double>(ctx_.step) * ctx_.h; }
  double signal(std::uint32_t id) const { return ctx_.sig[id]; }
  double signal(const std::string& name) const;
  // A free input (a signal no block produces) keeps the value set here.
  void set_input(std::uint32_t id, double value);
  // Force a signal to a value from now on, whatever its block computes, until
  // released (step commands in place of guidance).
  void override_signal(std::uint32_t id, double value);
  void release_signal(std::uint32_t id);

  // Called after every major pass (recording, stop conditions, progress).
  void set_observer(std::function<void(const Simulation&)> f) { observer_ = std::move(f); }

  // Linear analysis (linear/): the values of a run between steps, to come back to after
  // trying a perturbed step. restore() keeps the buffers' addresses (per-run objects are bound
  // to them) and the overrides in force; the run must be the one the snapshot came from.
  struct Snapshot {
    double t = 0.0;
    std::int64_t step = 0;
    std::vector<double> sig, params, x, xdot, fhist;
    std::vector<std::max_align_t> work;
    int nhist = 0;
    bool major_done = false;
    // Per-run objects: copies from Block::save_object (by block, empty where none), and
    // the paths of blocks whose objects keep state a snapshot cannot carry.
    std::vector<std::shared_ptr<void>> objects;
    std::vector<std::string> uncopied;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s);
  // Evaluate the major pass again at the current state (after the state was changed by hand).
  void reevaluate() { major_done_ = false; evaluate(); }
  // The value the producing block computed for a forced signal at the last major pass,
  // before the override replaced it (the return of a loop broken there); the signal's own
  // value when it is not forced.
  double computed_value(std::uint32_t id) const;
  const Context& context() const { return ctx_; }
  Context& context() { return ctx_; }
  std::int64_t steps_taken() const { return ctx_.step; }
  int passes_per_step() const;
  // What the pass plan decided for this run (after start()): blocks fixed for the run,
  // blocks that copy a twin, blocks evaluated on a major and on a minor pass.
  struct PlanStats {
    std::size_t fixed = 0, copies = 0, major = 0, minor = 0;
    // Runs of consecutive entries of one class in the major / minor list: the times the
    // pass's indirect call changes target.
    std::size_t major_runs = 0, minor_runs = 0;
    // Tapes: runs of lowered blocks evaluated as one entry; how many blocks they hold, and
    // how many tapes run compiled code.
    std::size_t tapes = 0, tape_ops = 0, compiled_tapes = 0;
  };
  PlanStats plan_stats() const;
  // The operations of each tape of the plan, major pass first (`arfds codegen`).
  std::vector<std::vector<LoweredOp>> tape_ops() const;

 private:
  void resolve_rates();
  void plan_passes();
  void run_fixed();
  void eval_major();
  void eval_minor(double t, const double* x);
  void derivatives();
  void apply_overrides(std::size_t block);
  void check_finite() const;
  void combine_and_update();

  std::shared_ptr<const Diagram> diagram_;
  RunOptions opts_;
  Context ctx_;
  double t0_ = 0.0;
  bool started_ = false;
  bool major_done_ = false;

  // Per-run schedule, built at start() (plan_passes).
  std::vector<std::uint32_t> stride_;       // per block: hit every stride steps
  std::vector<unsigned char> fixed_;        // per block: output fixed for the run
  std::vector<std::uint32_t> fixed_list_;   // those blocks, in order (run once, run_fixed)
  std::vector<std::uint32_t> major_list_;   // the other blocks, in order
  std::vector<std::uint32_t> minor_list_;   // Continuous-rate blocks whose output may move
  std::vector<const Block*> major_ptrs_, minor_ptrs_;  // the same, as pointers (no indirection per pass)
  // The pointer lists with each run of two or more lowered blocks replaced by one tape: what
  // the passes call when no block is sampled and nothing is forced (major_ptrs_ and
  // minor_ptrs_ serve the other case, block by block).
  std::vector<const Block*> major_fast_, minor_fast_;
  std::vector<std::unique_ptr<Block>> tapes_;
  std::vector<unsigned char> continuous_;   // per block: Continuous rate in this run
  std::vector<unsigned char> cse_member_;   // per block: copies, or is copied by, another
  std::vector<std::unique_ptr<Block>> copies_;  // CopyOutput(s) standing in for copies
  std::size_t copied_blocks_ = 0;           // blocks that copy a twin on the major pass
  bool strided_ = false;                    // some block of major_list_ is sampled
  bool replan_ = false;                     // plan_passes() before the next major pass
  std::vector<const Block*> deriv_ptrs_;    // blocks with continuous state
  std::vector<std::uint32_t> update_list_;  // blocks with update()
  std::vector<const Block*> update_ptrs_;   // the same, as pointers
  std::vector<std::uint32_t> sample_list_;  // the blocks of update_list_ with sample()
  std::vector<const Block*> sample_ptrs_;   // the same, as pointers
  bool updates_every_step_ = true;          // no block of update_list_ is sampled (stride 1)
  // f(block) for each block of update_list_ (or of sample_list_) that had its sample hit at
  // this step's major pass.
  template <class F>
  void for_each_hit(const std::vector<std::uint32_t>& ids, const std::vector<const Block*>& ptrs,
                    F&& f) const {
    if (updates_every_step_) {
      call_each<64>(ptrs, f);
      return;
    }
    for (std::size_t k = 0; k < ids.size(); ++k)
      if (hit_[ids[k]]) f(ptrs[k]);
  }
  std::vector<unsigned char> hit_;          // per block, at this step's major pass

  // Overrides: per block, a range into override_sig_/override_val_.
  std::vector<unsigned char> block_overridden_;
  std::vector<std::uint32_t> override_sig_;
  std::vector<double> override_val_;
  std::vector<double> override_computed_;  // per override: the block's value at the last major pass
  std::vector<unsigned char> signal_overridden_;

  // Integrator buffers.
  std::vector<double> x0_, k1_, k2_, k3_, k4_;
  std::vector<double> fhist_;  // Adams history f_{n-1}, f_{n-2}, f_{n-3}
  int nhist_ = 0;

  std::function<void(const Simulation&)> observer_;
};

}  // namespace arfds
