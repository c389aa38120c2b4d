// A run parameter changed between steps (Simulation::set_param_live): the console's
// parameter changes in HOLD and OPERATE, and a scenario's run:set(param) during a run.
//
// Blocks read their parameters from the run's Context on every pass, but init() may also
// have derived per-run constants from them (a gain folded into coefficients) or set state
// from them (an initial condition, a latch's initial value). Which it did is found by
// running the block's init() on two copies of the run, one with the old value and one
// with the new: a word of the work area that comes out the same both times does not
// depend on the parameter and keeps its live value; a word that differs is derived from
// it. Such a word still holding its value from reset is a constant (or state that has not
// moved) and takes the new value; one that has moved since reset is state set from the
// parameter, which a live change cannot rewrite without inventing a history, so the
// change is refused. A continuous state that depends on the parameter is an initial
// condition: refused. Everything is decided from the values, so a replay that makes the
// same change at the same step gets the same bits.
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "engine/kernel/error.hpp"
#include "engine/kernel/format_double.hpp"
#include "engine/kernel/simulation.hpp"

namespace arfds {

namespace {

std::uint64_t word(const AlignedBytes& a, std::size_t k) {
  std::uint64_t w;
  std::memcpy(&w, a.data() + 8 * k, 8);
  return w;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

void Simulation::set_param_live(std::uint32_t id, double value) {
  if (!started_) {
    set_param(id, value);
    return;
  }
  const Diagram& d = *diagram_;
  if (id >= ctx_.params.size()) throw RunError("unknown parameter id " + std::to_string(id));
  const std::string& name = d.params().info(id).name;
  if (!std::isfinite(value)) throw RunError("parameter '" + name + "' must be finite");
  const double old = ctx_.params[id];
  if (same_bits(old, value)) return;
  const auto& blocks = d.blocks();

  std::vector<std::size_t> users;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const RateSpec& r = d.rates()[b];
    if ((r.period_param && *r.period_param == id) || (r.when_param && *r.when_param == id))
      throw RunError("parameter '" + name + "' sets the rate of block '" + blocks[b]->path() +
                     "', fixed when the run resets: change it in RESET");
    for (auto p : d.block_params(b))
      if (p == id) {
        users.push_back(b);
        break;
      }
  }
  if (users.empty())
    throw RunError("parameter '" + name +
                   "' is read only when the run resets (no block reads it during the run): change it in RESET");

  // The work-area words to rewrite, found before anything is changed.
  std::vector<std::pair<std::size_t, std::uint64_t>> patch;
  const std::size_t nwords = ctx_.work.size() / 8;
  for (const std::size_t b : users) {
    const Block& blk = *blocks[b];
    const RateSpec& r = d.rates()[b];
    const bool sampled = r.kind == RateKind::Sampled && stride_[b] >= 1 &&
                         !(r.when_param && ctx_.params[*r.when_param] == 0.0);
    const double period = sampled ? ctx_.h * stride_[b] : ctx_.h;
    Context with_old = ctx_, with_new = ctx_;
    with_new.params[id] = value;
    blk.init(with_old, period);
    try {
      blk.init(with_new, period);
    } catch (const RunError& e) {
      throw RunError("parameter '" + name + "' = " + format_double(value) + ": " + e.what());
    }
    for (std::size_t k = 0; k < ctx_.objects.size(); ++k)
      if (with_old.objects[k] != ctx_.objects[k] || with_new.objects[k] != ctx_.objects[k])
        throw RunError("parameter '" + name + "' is read by block '" + blk.path() +
                       "', which builds a per-run object from it at reset: change it in RESET");
    for (std::size_t i = blk.cstate_offset(); i < blk.cstate_offset() + blk.n_cstate(); ++i)
      if (!same_bits(with_old.x[i], with_new.x[i]))
        throw RunError("parameter '" + name + "' is an initial condition of block '" + blk.path() +
                       "' (it sets the block's state at reset): change it in RESET");
    for (std::size_t k = 0; k < nwords; ++k) {
      const std::uint64_t a = word(with_old.work, k), n = word(with_new.work, k);
      if (a == n) continue;
      if (word(ctx_.work, k) != a)
        throw RunError("parameter '" + name + "' sets state of block '" + blk.path() +
                       "' that has changed since reset: change it in RESET");
      patch.emplace_back(k, n);
    }
  }
  ctx_.params[id] = value;
  for (const auto& [k, w] : patch) std::memcpy(ctx_.work.data() + 8 * k, &w, 8);
  // Fixed blocks, common subexpressions and tapes were planned with the old value.
  plan_passes();
}

}  // namespace arfds
