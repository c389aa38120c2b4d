#include "engine/kernel/simulation.hpp"

#include "engine/kernel/compiled_tapes.hpp"

#include <cstdint>
#include <cstring>
#include <typeindex>
#include <typeinfo>

#include <algorithm>
#include <map>
#include <set>
#include <cmath>
#include <sstream>
#include <string>
#include <unordered_map>

namespace arfds {

Simulation::Simulation(std::shared_ptr<const Diagram> diagram) : diagram_(std::move(diagram)) {
  ctx_.params = diagram_->params().defaults();
  ctx_.sig.assign(diagram_->signals().size(), 0.0);
}

void Simulation::set_param(std::uint32_t id, double value) {
  if (started_) throw RunError("parameters are set before the run starts (reset), not during it");
  ctx_.params.at(id) = value;
}

void Simulation::set_param(const std::string& name, double value) {
  auto id = diagram_->find_param(name);
  if (!id) throw RunError("unknown parameter '" + name + "'");
  set_param(*id, value);
}

double Simulation::signal(const std::string& name) const {
  auto id = diagram_->find_signal(name);
  if (!id) throw RunError("unknown signal '" + name + "'");
  return ctx_.sig[*id];
}

void Simulation::set_input(std::uint32_t id, double value) {
  if (diagram_->signals().at(id).producer >= 0)
    throw RunError("signal '" + diagram_->signals()[id].name +
                   "' is computed by a block; use override_signal to force it");
  ctx_.sig[id] = value;
}

void Simulation::override_signal(std::uint32_t id, double value) {
  const int producer = diagram_->signals().at(id).producer;
  ctx_.sig[id] = value;
  if (producer < 0) return;  // free inputs simply keep the value
  if (block_overridden_.empty()) {
    block_overridden_.assign(diagram_->blocks().size(), 0);
    signal_overridden_.assign(diagram_->signals().size(), 0);
  }
  if (signal_overridden_[id]) {
    for (std::size_t k = 0; k < override_sig_.size(); ++k)
      if (override_sig_[k] == id) override_val_[k] = value;
    if (started_ && (fixed_[producer] || cse_member_[producer])) replan_ = true;
    return;
  }
  signal_overridden_[id] = 1;
  override_sig_.push_back(id);
  override_val_.push_back(value);
  override_computed_.push_back(value);
  block_overridden_[producer] = 1;
  // A block fixed for the run is not evaluated per pass, and a common subexpression
  // stands for another: plan the passes again at the next major pass.
  if (started_ && (fixed_[producer] || cse_member_[producer])) replan_ = true;
}

void Simulation::release_signal(std::uint32_t id) {
  if (signal_overridden_.empty() || !signal_overridden_[id]) return;
  signal_overridden_[id] = 0;
  for (std::size_t k = 0; k < override_sig_.size(); ++k)
    if (override_sig_[k] == id) {
      override_sig_.erase(override_sig_.begin() + static_cast<long>(k));
      override_val_.erase(override_val_.begin() + static_cast<long>(k));
      override_computed_.erase(override_computed_.begin() + static_cast<long>(k));
      break;
    }
  const int producer = diagram_->signals()[id].producer;
  bool still = false;
  for (auto s : override_sig_) still |= diagram_->signals()[s].producer == producer;
  block_overridden_[producer] = still;
  if (started_ && (fixed_[producer] || cse_member_[producer])) replan_ = true;  // back to the computed value
}

void Simulation::apply_overrides(std::size_t block) {
  for (std::size_t k = 0; k < override_sig_.size(); ++k)
    if (diagram_->signals()[override_sig_[k]].producer == static_cast<int>(block)) {
      if (ctx_.pass == 0) override_computed_[k] = ctx_.sig[override_sig_[k]];
      ctx_.sig[override_sig_[k]] = override_val_[k];
    }
}

double Simulation::computed_value(std::uint32_t id) const {
  for (std::size_t k = 0; k < override_sig_.size(); ++k)
    if (override_sig_[k] == id) return override_computed_[k];
  return ctx_.sig.at(id);
}

Simulation::Snapshot Simulation::snapshot() const {
  Snapshot s;
  s.t = ctx_.t;
  s.step = ctx_.step;
  s.sig = ctx_.sig;
  s.params = ctx_.params;
  s.x = ctx_.x;
  s.xdot = ctx_.xdot;
  s.work = ctx_.work.storage;
  s.fhist = fhist_;
  s.nhist = nhist_;
  s.major_done = major_done_;
  const auto& blocks = diagram().blocks();
  s.objects.resize(blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Block& b = *blocks[i];
    if (!b.has_object()) continue;
    switch (b.object_state()) {
      case Block::ObjectState::Scratch: break;
      case Block::ObjectState::Copied: s.objects[i] = b.save_object(ctx_); break;
      case Block::ObjectState::Uncopied: s.uncopied.push_back(b.path()); break;
    }
  }
  return s;
}

void Simulation::restore(const Snapshot& s) {
  if (s.sig.size() != ctx_.sig.size() || s.x.size() != ctx_.x.size() ||
      s.work.size() != ctx_.work.storage.size() || s.params.size() != ctx_.params.size())
    throw RunError("restore: the snapshot is of another run");
  ctx_.t = s.t;
  ctx_.step = s.step;
  ctx_.pass = 0;
  std::copy(s.sig.begin(), s.sig.end(), ctx_.sig.begin());
  std::copy(s.params.begin(), s.params.end(), ctx_.params.begin());
  std::copy(s.x.begin(), s.x.end(), ctx_.x.begin());
  std::copy(s.xdot.begin(), s.xdot.end(), ctx_.xdot.begin());
  std::copy(s.work.begin(), s.work.end(), ctx_.work.storage.begin());
  std::copy(s.fhist.begin(), s.fhist.end(), fhist_.begin());
  nhist_ = s.nhist;
  major_done_ = s.major_done;
  const auto& blocks = diagram().blocks();
  for (std::size_t i = 0; i < blocks.size() && i < s.objects.size(); ++i)
    if (s.objects[i]) blocks[i]->restore_object(ctx_, s.objects[i].get());
}

int Simulation::passes_per_step() const {
  switch (opts_.scheme) {
    case Scheme::RK2: return 2;
    case Scheme::RK4: return 4;
    case Scheme::AM2:
    case Scheme::AM4: return opts_.predictor_only ? 1 : 2;
  }
  return 1;
}

void Simulation::resolve_rates() {
  const auto& blocks = diagram_->blocks();
  const auto& rates = diagram_->rates();
  const std::size_t n = blocks.size();
  stride_.assign(n, 1);
  deriv_ptrs_.clear();
  update_list_.clear();
  update_ptrs_.clear();
  sample_list_.clear();
  sample_ptrs_.clear();
  updates_every_step_ = true;
  hit_.assign(n, 1);  // blocks with stride 1 hit every step
  continuous_.assign(n, 0);
  for (std::size_t b = 0; b < n; ++b) {
    RateSpec r = rates[b];
    if (r.when_param && ctx_.params[*r.when_param] == 0.0) r.kind = RateKind::Continuous;
    if (r.kind == RateKind::Sampled) {
      const double T = r.period_param ? ctx_.params[*r.period_param] : r.period_s;
      const double ratio = T / ctx_.h;
      const double k = std::round(ratio);
      if (!(T > 0.0) || k < 1.0 || std::abs(ratio - k) > 1e-9 * std::max(1.0, ratio)) {
        std::ostringstream m;
        m << "block '" << blocks[b]->path() << "': sampling period " << T
          << " s is not a whole multiple of the integration step " << ctx_.h << " s";
        throw RunError(m.str());
      }
      // The stride is a 32-bit step count (the per-step modulo stays a 32-bit division):
      // a longer period would wrap the cast (to 0: a division by zero) instead of sampling.
      if (k > static_cast<double>(kMaxSampleStride)) {
        std::ostringstream m;
        m << "block '" << blocks[b]->path() << "': sampling period " << T << " s is " << k
          << " integration steps of " << ctx_.h << " s, more than the limit of "
          << kMaxSampleStride << " steps";
        throw RunError(m.str());
      }
      stride_[b] = static_cast<std::uint32_t>(k);
    }
    continuous_[b] = r.kind == RateKind::Continuous;
    if (blocks[b]->has_derivatives()) deriv_ptrs_.push_back(blocks[b].get());
    if (blocks[b]->has_update()) {
      update_list_.push_back(static_cast<std::uint32_t>(b));
      update_ptrs_.push_back(blocks[b].get());
      if (blocks[b]->has_sample()) {
        sample_list_.push_back(static_cast<std::uint32_t>(b));
        sample_ptrs_.push_back(blocks[b].get());
      }
      updates_every_step_ = updates_every_step_ && stride_[b] == 1;
    }
  }
}

// plan_passes, plan_stats, tape_ops: engine/kernel/pass_plan.cpp.

void Simulation::run_fixed() {
  const auto& blocks = diagram_->blocks();
  const bool any_override = !override_sig_.empty();
  for (auto b : fixed_list_) {
    blocks[b]->output(ctx_);
    if (any_override && block_overridden_[b]) apply_overrides(b);
  }
}

void Simulation::start() {
  if (!(opts_.steps_per_second > 0.0) || !std::isfinite(opts_.steps_per_second))
    throw RunError("steps per second must be > 0");
  if (opts_.steps_per_second > kMaxStepsPerSecond) {
    std::ostringstream m;
    m << "steps per second " << opts_.steps_per_second << " is above the limit of "
      << kMaxStepsPerSecond << " (an integration step shorter than 1 us)";
    throw RunError(m.str());
  }
  ctx_.h = 1.0 / opts_.steps_per_second;
  t0_ = opts_.t0_s;
  if (!std::isfinite(t0_)) throw RunError("t0 must be finite");
  {
    // t = t0 + n h must resolve the steps: at t0 = 1e300 it never moved (t0 + h == t0) and
    // a run to any later time spun for ever. Doubles there must be at most h/1024 apart.
    const double spacing = std::nextafter(std::fabs(t0_), INFINITY) - std::fabs(t0_);
    if (!(spacing <= ctx_.h / 1024.0)) {
      std::ostringstream m;
      m << "t0 = " << t0_ << " s is too large for steps of " << ctx_.h << " s: times there are " << spacing
        << " s apart, more than h/1024 (|t0| at most about " << ctx_.h * 0x1p42 << " s)";
      throw RunError(m.str());
    }
  }
  ctx_.t = t0_;
  ctx_.step = 0;
  ctx_.pass = 0;
  const std::size_t nx = diagram_->n_cstate();
  ctx_.x.assign(nx, 0.0);
  ctx_.xdot.assign(nx, 0.0);
  ctx_.work.resize(diagram_->work_bytes());
  ctx_.objects.assign(diagram_->n_objects(), nullptr);
  x0_.assign(nx, 0.0);
  k1_.assign(nx, 0.0);
  k2_.assign(nx, 0.0);
  k3_.assign(nx, 0.0);
  k4_.assign(nx, 0.0);
  fhist_.assign(3 * nx, 0.0);
  nhist_ = 0;
  resolve_rates();
  const auto& blocks = diagram_->blocks();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const RateSpec& r = diagram_->rates()[b];
    const bool sampled = r.kind == RateKind::Sampled && stride_[b] >= 1 &&
                         !(r.when_param && ctx_.params[*r.when_param] == 0.0);
    blocks[b]->init(ctx_, sampled ? ctx_.h * stride_[b] : ctx_.h);
  }
  plan_passes();  // after init(): the fixed blocks run here
  started_ = true;
  major_done_ = false;
}

void Simulation::eval_major() {
  ctx_.pass = 0;
  ctx_.t = time();
  if (replan_) plan_passes();
  const std::size_t n = major_ptrs_.size();
  const Block* const* ptrs = major_ptrs_.data();
  Context& ctx = ctx_;
  if (!strided_ && override_sig_.empty()) {
    // The common case: every block hits, nothing forced. One call site per block or tape.
    call_each<256>(major_fast_, [&ctx](const Block* b) { b->output(ctx); });
  } else {
    const std::uint32_t* ids = major_list_.data();
    const bool any_override = !override_sig_.empty();
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t b = ids[k];
      if (stride_[b] != 1) {  // only sampled blocks pay for the modulo
        const bool h = (ctx.step % stride_[b]) == 0;
        hit_[b] = h;
        if (!h) continue;
      }
      ptrs[k]->output(ctx);
      if (any_override && block_overridden_[b]) apply_overrides(b);
    }
  }
  for_each_hit(sample_list_, sample_ptrs_, [&ctx](const Block* p) { p->sample(ctx); });
  derivatives();
}

void Simulation::eval_minor(double t, const double* x) {
  ctx_.t = t;
  std::copy(x, x + ctx_.x.size(), ctx_.x.begin());
  const std::size_t n = minor_ptrs_.size();
  const Block* const* ptrs = minor_ptrs_.data();
  Context& ctx = ctx_;
  if (override_sig_.empty()) {
    call_each<128>(minor_fast_, [&ctx](const Block* b) { b->output(ctx); });
  } else {
    const std::uint32_t* ids = minor_list_.data();
    for (std::size_t k = 0; k < n; ++k) {
      ptrs[k]->output(ctx);
      if (block_overridden_[ids[k]]) apply_overrides(ids[k]);
    }
  }
  derivatives();
}

void Simulation::derivatives() {
  call_each<32>(deriv_ptrs_, [this](const Block* p) { p->derivatives(ctx_); });
}

namespace {
// Bit 63 of the result is set when any of v[0..n) is NaN or infinite (see check_finite).
// Integer AND/ADD/OR only, so the AVX-512 and AVX2 clones (picked at load time where the
// CPU has them) give the same answer as the SSE2 one, eight or four doubles at a time.
// Not under ThreadSanitizer: the clones' resolver runs during relocation, before the TSan
// runtime is up, and its instrumented code crashes there.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
std::uint64_t exponent_carry(const double* v, std::size_t n) {
  constexpr std::uint64_t kExp = 0x7ff0000000000000ull, kOne = 1ull << 52;
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t u;
    std::memcpy(&u, v + i, sizeof u);
    carry |= (u & kExp) + kOne;
  }
  return carry;
}
}  // namespace

void Simulation::check_finite() const {
  // Fast path on the bits: a double is NaN or infinite exactly when its exponent
  // field is all ones; adding 1 to that field then carries into bit 63. AND, ADD and
  // OR on 64-bit integers vectorise without reassociating floating point, so one
  // pass over the store tells whether anything is wrong; only then look for what.
  const std::uint64_t carry = exponent_carry(ctx_.sig.data(), ctx_.sig.size()) |
                              exponent_carry(ctx_.x.data(), ctx_.x.size());
  if ((carry >> 63) == 0) return;
  const auto& sigs = diagram_->signals();
  for (std::size_t i = 0; i < ctx_.sig.size(); ++i) {
    if (std::isfinite(ctx_.sig[i])) continue;
    std::ostringstream m;
    m << "t = " << ctx_.t << " s: signal '" << sigs[i].name << "' is " << ctx_.sig[i];
    if (sigs[i].producer >= 0)
      m << ", produced by block '" << diagram_->blocks()[sigs[i].producer]->path() << "' ("
        << diagram_->blocks()[sigs[i].producer]->type() << ")";
    throw NumericalFault(m.str());
  }
  for (std::size_t i = 0; i < ctx_.x.size(); ++i) {
    if (std::isfinite(ctx_.x[i])) continue;
    std::ostringstream m;
    m << "t = " << ctx_.t << " s: continuous state " << i << " is " << ctx_.x[i];
    for (const auto& b : diagram_->blocks())
      if (b->has_derivatives() && i >= b->cstate_offset() && i < b->cstate_offset() + b->n_cstate())
        m << " (state " << i - b->cstate_offset() << " of block '" << b->path() << "')";
    throw NumericalFault(m.str());
  }
}

void Simulation::evaluate() {
  if (!started_) start();
  if (major_done_) return;
  eval_major();
  if (opts_.check_finite) check_finite();
  major_done_ = true;
  if (observer_) observer_(*this);
}

void Simulation::step() {
  if (!started_) start();
  evaluate();  // pass 0 at (t_n, x_n) unless already done
  const std::size_t nx = ctx_.x.size();
  const double h = ctx_.h;
  const double tn = time();
  std::copy(ctx_.x.begin(), ctx_.x.end(), x0_.begin());
  std::copy(ctx_.xdot.begin(), ctx_.xdot.end(), k1_.begin());
  double* x = ctx_.x.data();
  std::vector<double>& xs = k4_;  // stage-state scratch (RK4 reads its k4 from ctx.xdot)
  auto run_pass = [&](int pass, double t, const std::vector<double>& xstage, std::vector<double>& kout) {
    ctx_.pass = pass;
    eval_minor(t, xstage.data());
    std::copy(ctx_.xdot.begin(), ctx_.xdot.end(), kout.begin());
  };

  Scheme scheme = opts_.scheme;
  // Adams-Moulton starts with Runge-Kutta steps of its order.
  if (scheme == Scheme::AM2 && nhist_ < 1) scheme = Scheme::RK2;
  if (scheme == Scheme::AM4 && nhist_ < 3) scheme = Scheme::RK4;

  switch (scheme) {
    case Scheme::RK2: {
      for (std::size_t i = 0; i < nx; ++i) xs[i] = x0_[i] + h * k1_[i];
      run_pass(1, tn + h, xs, k2_);
      for (std::size_t i = 0; i < nx; ++i) x[i] = x0_[i] + 0.5 * h * (k1_[i] + k2_[i]);
      break;
    }
    case Scheme::RK4: {
      std::vector<double>& xt = xs;
      for (std::size_t i = 0; i < nx; ++i) xt[i] = x0_[i] + 0.5 * h * k1_[i];
      run_pass(1, tn + 0.5 * h, xt, k2_);
      for (std::size_t i = 0; i < nx; ++i) xt[i] = x0_[i] + 0.5 * h * k2_[i];
      run_pass(2, tn + 0.5 * h, xt, k3_);
      for (std::size_t i = 0; i < nx; ++i) xt[i] = x0_[i] + h * k3_[i];
      ctx_.pass = 3;
      eval_minor(tn + h, xt.data());
      for (std::size_t i = 0; i < nx; ++i)
        x[i] = x0_[i] + h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + ctx_.xdot[i]);
      break;
    }
    case Scheme::AM2: {
      const double* f1 = fhist_.data();  // f_{n-1}
      for (std::size_t i = 0; i < nx; ++i) xs[i] = x0_[i] + 0.5 * h * (3.0 * k1_[i] - f1[i]);
      if (opts_.predictor_only) {
        std::copy(xs.begin(), xs.end(), ctx_.x.begin());
      } else {
        run_pass(1, tn + h, xs, k2_);
        for (std::size_t i = 0; i < nx; ++i) x[i] = x0_[i] + 0.5 * h * (k1_[i] + k2_[i]);
      }
      break;
    }
    case Scheme::AM4: {
      const double* f1 = fhist_.data();
      const double* f2 = f1 + nx;
      const double* f3 = f2 + nx;
      for (std::size_t i = 0; i < nx; ++i)
        xs[i] = x0_[i] + h / 24.0 * (55.0 * k1_[i] - 59.0 * f1[i] + 37.0 * f2[i] - 9.0 * f3[i]);
      if (opts_.predictor_only) {
        std::copy(xs.begin(), xs.end(), ctx_.x.begin());
      } else {
        run_pass(1, tn + h, xs, k2_);
        for (std::size_t i = 0; i < nx; ++i)
          x[i] = x0_[i] + h / 24.0 * (9.0 * k2_[i] + 19.0 * k1_[i] - 5.0 * f1[i] + f2[i]);
      }
      break;
    }
  }
  // Adams history: shift f_{n-1..n-3} and push f_n.
  if (opts_.scheme == Scheme::AM2 || opts_.scheme == Scheme::AM4) {
    std::copy_backward(fhist_.begin(), fhist_.begin() + static_cast<long>(2 * nx), fhist_.end());
    std::copy(k1_.begin(), k1_.end(), fhist_.begin());
    nhist_ = std::min(nhist_ + 1, 3);
  }
  combine_and_update();
}

void Simulation::combine_and_update() {
  // Discrete updates of the blocks that had their sample hit at pass 0.
  ctx_.t = time();
  for_each_hit(update_list_, update_ptrs_, [this](const Block* p) { p->update(ctx_); });
  ++ctx_.step;
  ctx_.t = time();
  ctx_.pass = 0;
  major_done_ = false;
}

void Simulation::run_until(double t_end_s) {
  if (!started_) start();
  // Steps are counted, not accumulated, so t = t0 + n h exactly.
  const double n_end = std::floor((t_end_s - t0_) / ctx_.h + 1e-9);
  while (static_cast<double>(ctx_.step) < n_end) step();
  evaluate();
}

}  // namespace arfds
