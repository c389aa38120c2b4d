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
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/context.hpp"
#include "engine/diagram.hpp"

namespace arfds {

enum class Scheme : int { RK2 = 1, RK4 = 2, AM2 = 3, AM4 = 4 };

struct RunOptions {
  double steps_per_second = 25.0;  // IDELT: h = 1/IDELT s
  Scheme scheme = Scheme::RK2;     // ISKEM
  bool predictor_only = false;     // function switch 2 (Adams-Moulton only)
  bool check_finite = true;        // stop with the producing block on NaN/Inf
  double t0_s = 0.0;               // TIC
};

class Simulation {
 public:
  explicit Simulation(std::shared_ptr<const Diagram> diagram);

  const Diagram& diagram() const { return *diagram_; }
  const std::shared_ptr<const Diagram>& diagram_ptr() const { return diagram_; }

  // ---- before start() ------------------------------------------------------
  RunOptions& options() { return opts_; }
  void set_param(std::uint32_t id, double value);
  void set_param(const std::string& name, double value);  // throws RunError for unknown names
  double param(std::uint32_t id) const { return ctx_.params[id]; }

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

  const Context& context() const { return ctx_; }
  Context& context() { return ctx_; }
  std::int64_t steps_taken() const { return ctx_.step; }
  int passes_per_step() const;

 private:
  void resolve_rates();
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

  // Per-run schedule, built at start().
  std::vector<std::uint32_t> stride_;       // per block: hit every stride steps
  std::vector<std::uint32_t> minor_list_;   // Continuous-rate blocks, in order
  std::vector<const Block*> all_ptrs_, minor_ptrs_;  // the same, as pointers (no indirection per pass)
  std::vector<std::uint32_t> deriv_list_;   // blocks with continuous state
  std::vector<std::uint32_t> update_list_;  // blocks with update()
  std::vector<unsigned char> hit_;          // per block, at this step's major pass

  // Overrides: per block, a range into override_sig_/override_val_.
  std::vector<unsigned char> block_overridden_;
  std::vector<std::uint32_t> override_sig_;
  std::vector<double> override_val_;
  std::vector<unsigned char> signal_overridden_;

  // Integrator buffers.
  std::vector<double> x0_, k1_, k2_, k3_, k4_;
  std::vector<double> fhist_;  // Adams history f_{n-1}, f_{n-2}, f_{n-3}
  int nhist_ = 0;

  std::function<void(const Simulation&)> observer_;
};

}  // namespace arfds
