// The pass planner (Simulation::plan_passes, docs/architecture.md "The pass plan"): which
// blocks a run evaluates on which pass, fixed blocks, common subexpressions, the grouping of
// a pass list by class, and the runs of lowered blocks executed as tapes.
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

namespace {
// Stands in for a block whose outputs equal an earlier block's on every pass (a common
// subexpression, Simulation::plan_passes): copies that block's outputs into its own.
class CopyOutputs final : public Block {
 public:
  CopyOutputs(std::vector<std::uint32_t> from, std::vector<std::uint32_t> to)
      : from_(std::move(from)), to_(std::move(to)) {}
  void output(Context& c) const override {
    for (std::size_t i = 0; i < to_.size(); ++i) c.sig[to_[i]] = c.sig[from_[i]];
  }
 private:
  std::vector<std::uint32_t> from_, to_;
};
// The usual twin (a trig, compare or logic block) has one output: no loop.
class CopyOutput final : public Block {
 public:
  CopyOutput(std::uint32_t from, std::uint32_t to) : from_(from), to_(to) {}
  void output(Context& c) const override { c.sig[to_] = c.sig[from_]; }
  bool lower(LoweredOp& op) const override {
    op = {.code = LoweredOp::Copy, .y = to_, .a = from_};
    return true;
  }
 private:
  std::uint32_t from_, to_;
};

// A run of lowered blocks as one entry of a pass list: its compiled code when the program
// has it for exactly these operations, else run_ops. Measured on the nominal entry: the
// interpreted tape saves about 2 % against one call per block; compiled, the first six block
// types saved 10-12 % and the rest 8-10 % more (docs/architecture.md, "Compiled pass plans: tapes").
class Tape final : public Block {
 public:
  Tape(std::vector<LoweredOp> ops, CompiledTapeFn fn) : ops_(std::move(ops)), fn_(fn) {}
  void output(Context& c) const override {
    if (fn_) fn_(c.sig.data(), c.params.data());
    else run_ops(ops_.data(), ops_.size(), c.sig.data(), c.params.data());
  }
  const std::vector<LoweredOp>& ops() const { return ops_; }
  bool compiled() const { return fn_ != nullptr; }
 private:
  std::vector<LoweredOp> ops_;
  CompiledTapeFn fn_;
};

bool lowerable(const Block* b) {
  LoweredOp op;
  return b->lower(op);
}
}  // namespace

namespace {
// Reorders one pass list (block ids and the pointers called) so that entries of one class run
// back to back: the pass's indirect call then mostly repeats its last target, which the
// branch predictor gets right (4-7 % of the nominal entry's time, docs/architecture.md).
// Kahn's algorithm over the list's own entries, placing a class at a time: first a class all
// of whose remaining entries are ready (its run is then its last), else the class with the
// largest ready share of its remaining entries; ties to the class holding the earliest entry.
// Its ready entries go in list order, then those its run made ready. An entry still comes
// after every entry it reads (its feedthrough producers and the block it copies); entries
// that are ready together read none of each other's outputs, so no value changes.
// Deterministic. On the nominal entry: 183 -> 88 runs in the major pass (44 classes); with
// the lowered blocks grouped as one class (tapes) the block list counts 139.
void group_by_class(std::vector<std::uint32_t>& ids, std::vector<const Block*>& ptrs,
                    const std::vector<std::vector<std::uint32_t>>& producers,
                    const std::vector<int>& copy_of) {
  const std::size_t m = ids.size();
  std::vector<int> pos(producers.size(), -1);
  for (std::size_t k = 0; k < m; ++k) pos[ids[k]] = static_cast<int>(k);
  std::vector<std::vector<std::size_t>> succ(m);
  std::vector<int> indeg(m, 0);
  for (std::size_t k = 0; k < m; ++k) {
    auto after = [&](std::int64_t from) {
      const int j = from >= 0 ? pos[static_cast<std::size_t>(from)] : -1;
      if (j < 0 || static_cast<std::size_t>(j) == k) return;
      succ[static_cast<std::size_t>(j)].push_back(k);
      ++indeg[k];
    };
    for (auto p : producers[ids[k]]) after(p);
    after(copy_of[ids[k]]);
  }
  std::vector<std::size_t> cls(m);  // class number, by first appearance in the list
  std::vector<std::type_index> seen;
  for (std::size_t k = 0; k < m; ++k) {
    // Lowered blocks count as one class: they run as one tape.
    const std::type_index t(lowerable(ptrs[k]) ? typeid(LoweredOp) : typeid(*ptrs[k]));
    const auto it = std::find(seen.begin(), seen.end(), t);
    cls[k] = static_cast<std::size_t>(it - seen.begin());
    if (it == seen.end()) seen.push_back(t);
  }
  std::vector<std::size_t> remaining(seen.size(), 0);
  for (std::size_t k = 0; k < m; ++k) ++remaining[cls[k]];
  std::map<std::size_t, std::set<std::size_t>> ready;  // class -> its ready entries
  for (std::size_t k = 0; k < m; ++k)
    if (indeg[k] == 0) ready[cls[k]].insert(k);
  std::vector<std::size_t> order;
  order.reserve(m);
  // a's ready entries are a larger share of its remaining ones than b's (complete first).
  auto better = [&](const auto& a, const auto& b) {
    const std::size_t ra = a.second.size(), rb = b.second.size();
    const std::size_t ta = remaining[a.first], tb = remaining[b.first];
    if ((ra == ta) != (rb == tb)) return ra == ta;
    if (ra * tb != rb * ta) return ra * tb > rb * ta;
    return *a.second.begin() < *b.second.begin();
  };
  while (!ready.empty()) {
    auto pick = ready.begin();
    for (auto it = std::next(ready.begin()); it != ready.end(); ++it)
      if (better(*it, *pick)) pick = it;
    const std::size_t c = pick->first;
    while (pick != ready.end()) {  // this class's ready entries, then the ones they free
      const std::set<std::size_t> batch = std::move(pick->second);
      ready.erase(pick);
      for (const std::size_t k : batch) {
        order.push_back(k);
        --remaining[c];
        for (const std::size_t s : succ[k])
          if (--indeg[s] == 0) ready[cls[s]].insert(s);
      }
      pick = ready.find(c);
    }
  }
  // The list was in a valid order, so every entry is placed.
  std::vector<std::uint32_t> new_ids(m);
  std::vector<const Block*> new_ptrs(m);
  for (std::size_t k = 0; k < m; ++k) {
    new_ids[k] = ids[order[k]];
    new_ptrs[k] = ptrs[order[k]];
  }
  ids = std::move(new_ids);
  ptrs = std::move(new_ptrs);
}
}  // namespace

void Simulation::plan_passes() {
  // Which outputs can change when. Blocks are in evaluation order, so every
  // feedthrough producer of a block comes before it: one forward sweep decides.
  //  fixed_:  an InputsOnly block whose feedthrough inputs are all fixed (a constant,
  //           a gain on a constant...): its output is the same for the whole run, so
  //           it runs once here (and again when an override touches it).
  //  moves:   a Continuous-rate block whose output may differ on a minor pass: it
  //           reads time, stage state or its own changing state (Anything), or a
  //           feedthrough input that moves. Only these run on minor passes; the others
  //           hold their major-pass values, which is what they would compute again.
  //  copy_of: a later InputsOnly block of the same type and configuration as an earlier
  //           one, with the same inputs (the same signals, or fixed signals of equal
  //           value) and parameter values, computes the same outputs: it copies them
  //           (the figures' own SIN(ALPHA), q-bar >= 2 psf tests...).
  const auto& blocks = diagram_->blocks();
  const std::size_t n = blocks.size();
  // producers: feedthrough inputs (what output() reads). deriv_producers: every input of a
  // block with continuous state (derivatives() reads inputs output() may not).
  std::vector<std::vector<std::uint32_t>> producers(n), deriv_producers(n);
  for (const auto& e : diagram_->edges()) {
    if (e.feedthrough) producers[e.to].push_back(static_cast<std::uint32_t>(e.from));
    if (blocks[e.to]->has_derivatives()) deriv_producers[e.to].push_back(static_cast<std::uint32_t>(e.from));
  }
  fixed_.assign(n, 0);
  std::vector<unsigned char> moves(n, 0);
  for (std::size_t b = 0; b < n; ++b) {
    const OutputDependence dep = blocks[b]->output_dependence();
    bool all_fixed = dep == OutputDependence::InputsOnly && !diagram_->reads_free_input(b);
    bool moved = dep == OutputDependence::Anything;
    for (auto p : producers[b]) {
      all_fixed = all_fixed && fixed_[p];
      moved = moved || moves[p];
    }
    if (!opts_.plan_passes) all_fixed = false, moved = true;  // evaluate as drawn
    fixed_[b] = all_fixed;
    moves[b] = !all_fixed && continuous_[b] && moved;
  }
  fixed_list_.clear();
  for (std::size_t b = 0; b < n; ++b)
    if (fixed_[b]) fixed_list_.push_back(static_cast<std::uint32_t>(b));
  run_fixed();  // the values the common-subexpression keys below compare

  auto forced = [&](std::size_t b) { return !block_overridden_.empty() && block_overridden_[b]; };
  // copy_major[b] / copy_minor[b]: the block b copies on the major / minor passes (-1: none).
  // On the major pass any earlier match that ran at this step will do (a hits whenever b
  // hits); on minor passes only a match that runs on them too (Continuous rate).
  std::vector<int> copy_major(n, -1), copy_minor(n, -1);
  cse_member_.assign(n, 0);
  std::unordered_map<std::string, std::vector<std::uint32_t>> seen;
  for (std::size_t b = 0; b < n; ++b) {
    if (!opts_.plan_passes || fixed_[b] || diagram_->config_key(b).empty() || forced(b)) continue;
    std::string key = diagram_->config_key(b);
    for (auto sig : diagram_->block_inputs(b)) {
      const int p = diagram_->signals()[sig].producer;
      std::uint64_t bits;
      std::memcpy(&bits, &ctx_.sig[sig], sizeof bits);
      key += p >= 0 && fixed_[p] ? " v" + std::to_string(bits) : " s" + std::to_string(sig);
    }
    auto& candidates = seen[key];
    const auto& pb = diagram_->block_params(b);
    for (auto a : candidates) {
      if (stride_[b] % stride_[a] != 0) continue;
      const auto& pa = diagram_->block_params(a);
      bool same = pa.size() == pb.size();
      for (std::size_t i = 0; same && i < pa.size(); ++i)
        same = std::memcmp(&ctx_.params[pa[i]], &ctx_.params[pb[i]], sizeof(double)) == 0;
      if (!same) continue;
      if (copy_major[b] < 0) copy_major[b] = static_cast<int>(a);
      if (!moves[b] || continuous_[a]) {
        copy_major[b] = copy_minor[b] = static_cast<int>(a);
        break;
      }
    }
    if (copy_major[b] >= 0) cse_member_[b] = cse_member_[copy_major[b]] = 1;
    if (copy_minor[b] >= 0) cse_member_[copy_minor[b]] = 1;
    // Not a full copy: b computes on some pass and may serve later matches.
    if (copy_minor[b] < 0 || copy_major[b] < 0) candidates.push_back(static_cast<std::uint32_t>(b));
  }

  // needed: what a minor pass must compute. A minor pass exists only to give the
  // integrator its stage derivatives, and a DiscreteState or InputsOnly block changes
  // nothing but its outputs there (its pending state is set on the major pass only).
  // So a moving block runs on minor passes only when a derivatives() call reads its
  // output through some chain, or when it is an Anything block (whose output() may
  // advance its own state on every pass, like the guidance's): the rest of the
  // autopilot, whose minor-pass values no one reads, is skipped. The major pass after
  // the step recomputes everything, so every value anyone sees is unchanged.
  // (A block with continuous state is always Anything: BlockSetup::finish.)
  std::vector<unsigned char> needed(n, opts_.plan_passes ? 0 : 1);
  for (std::size_t b = 0; b < n; ++b)
    if (blocks[b]->output_dependence() == OutputDependence::Anything) needed[b] = 1;
  // Mark producers backwards from the consumers; a derivatives() input fed back from a
  // later block (through a state, no feedthrough) takes another sweep.
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t b = n; b-- > 0;) {
      if (!needed[b]) continue;
      auto mark = [&](std::uint32_t p) { if (!needed[p]) needed[p] = 1, grew = true; };
      for (auto p : producers[b]) mark(p);
      for (auto p : deriv_producers[b]) mark(p);
      if (copy_minor[b] >= 0) mark(static_cast<std::uint32_t>(copy_minor[b]));
    }
  }

  major_list_.clear();
  minor_list_.clear();
  major_ptrs_.clear();
  minor_ptrs_.clear();
  copies_.clear();
  tapes_.clear();
  strided_ = false;
  auto copy_from = [&](int a, std::size_t b) {
    const auto& from = diagram_->block_outputs(a);
    const auto& to = diagram_->block_outputs(b);
    if (from.size() == 1)
      copies_.push_back(std::make_unique<CopyOutput>(from[0], to[0]));
    else
      copies_.push_back(std::make_unique<CopyOutputs>(from, to));
    return static_cast<const Block*>(copies_.back().get());
  };
  copied_blocks_ = 0;
  for (std::size_t b = 0; b < n; ++b) {
    if (fixed_[b]) continue;
    const auto id = static_cast<std::uint32_t>(b);
    copied_blocks_ += copy_major[b] >= 0;
    major_list_.push_back(id);
    major_ptrs_.push_back(copy_major[b] >= 0 ? copy_from(copy_major[b], b) : blocks[b].get());
    strided_ = strided_ || stride_[b] != 1;
    if (moves[b] && needed[b]) {
      minor_list_.push_back(id);
      // The same twin on both passes: the major pass's copy serves.
      minor_ptrs_.push_back(copy_minor[b] < 0               ? blocks[b].get()
                            : copy_minor[b] == copy_major[b] ? major_ptrs_.back()
                                                             : copy_from(copy_minor[b], b));
    }
  }
  if (opts_.plan_passes) {
    group_by_class(major_list_, major_ptrs_, producers, copy_major);
    group_by_class(minor_list_, minor_ptrs_, producers, copy_minor);
  }
  // Runs of two or more lowered entries become tapes (a plan evaluated as drawn has none).
  auto make_tapes = [&](const std::vector<const Block*>& list, std::vector<const Block*>& fast) {
    fast.clear();
    if (!opts_.plan_passes) {
      fast = list;
      return;
    }
    for (std::size_t k = 0; k < list.size();) {
      std::vector<LoweredOp> ops;
      std::size_t j = k;
      for (LoweredOp op; j < list.size() && list[j]->lower(op); ++j) ops.push_back(op);
      if (ops.size() < 2) {
        fast.push_back(list[k++]);
        continue;
      }
      const CompiledTapeFn fn = opts_.compiled_tapes ? find_compiled_tape(ops) : nullptr;
      tapes_.push_back(std::make_unique<Tape>(std::move(ops), fn));
      fast.push_back(tapes_.back().get());
      k = j;
    }
  };
  make_tapes(major_ptrs_, major_fast_);
  make_tapes(minor_ptrs_, minor_fast_);
  replan_ = false;
}

namespace {
std::size_t class_runs(const std::vector<const Block*>& list) {
  std::size_t runs = 0;
  for (std::size_t k = 0; k < list.size(); ++k)
    runs += k == 0 || typeid(*list[k]) != typeid(*list[k - 1]);
  return runs;
}
}  // namespace

Simulation::PlanStats Simulation::plan_stats() const {
  PlanStats st{fixed_list_.size(), copied_blocks_, major_list_.size(), minor_list_.size(),
               class_runs(major_ptrs_), class_runs(minor_ptrs_)};
  for (const auto& t : tapes_) {
    const auto& tape = static_cast<const Tape&>(*t);
    ++st.tapes;
    st.tape_ops += tape.ops().size();
    st.compiled_tapes += tape.compiled();
  }
  return st;
}

std::vector<std::vector<LoweredOp>> Simulation::tape_ops() const {
  std::vector<std::vector<LoweredOp>> v;
  for (const auto& t : tapes_) v.push_back(static_cast<const Tape&>(*t).ops());
  return v;
}

}  // namespace arfds
