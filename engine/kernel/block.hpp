// The block interface: what every component (gain, convolution filter, guidance,
// rigid body...) declares and implements.
//
// A Block object is immutable once the diagram is loaded: it holds only the
// indices of its signals, parameters, states and work area. Every mutable value
// lives in the per-run Context (engine/kernel/context.hpp), so one loaded diagram can
// serve many runs at once, in threads.
//
// Step and pass semantics (docs/architecture.md): an integration step of length h
// is made of one or more passes. Pass 0 is evaluated at the completed state
// (t_n, x_n) -- the listing's INT = 1 pass -- and is the "major" pass; further
// passes are at the integration scheme's intermediate states. After the last
// pass the integrator forms x_{n+1}, and then every block that had a sample hit
// at pass 0 of this step gets update() for its discrete state (the listing's
// CONVO1 / MODLAG calls at 006166-006226).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <typeinfo>
#include <string>
#include <vector>

#include "engine/kernel/context.hpp"
#include "engine/kernel/lowered.hpp"

namespace arfds {

class BlockSetup;

// Something a block noticed during a run and reports once at its end
// (Block::summarize): table lookups clamped at the breakpoints.
struct Finding {
  std::string block;  // block path
  std::string what;   // e.g. "table 'CL' (models/orbiter/data/aero/CL.csv)"
  std::int64_t count = 0;  // major-pass lookups that were clamped
  double first_t_s = 0.0;  // simulated time of the first
  struct Axis {
    std::string name;          // the table's axis name
    std::string unit;          // "" = the unit of `signal` (the run fills it in)
    std::int64_t signal = -1;  // the input signal of this axis, or -1
    double min = 0.0, max = 0.0;  // the breakpoint range
    double below = 0.0;  // largest distance below min seen (0 = never below)
    double above = 0.0;  // largest distance above max seen
  };
  std::vector<Axis> axes;
};

// How often a block's output() runs.
//  Continuous: on every pass (aerodynamics, control laws in the listing).
//  Step:       on the major pass of every step only (the listing's INT<=1 code:
//              RCS jet logic at 004104); outputs hold during the other passes.
//  Sampled:    on the major pass of steps whose time is a multiple of the
//              period (guidance every GUIDDT with function switch 1 set).
enum class RateKind : std::uint8_t { Continuous, Step, Sampled };

// What a block's output() reads besides its feedthrough inputs and parameters. The
// scheduler uses it to skip work that cannot change a value (Simulation::start):
//  Anything:      time, continuous state, or state that output() itself changes on
//                 every pass (the guidance's listing state). Always evaluated.
//  DiscreteState: also discrete state that only init(), update() and the major pass
//                 change (filters, latches, delays). On a minor pass the block is
//                 skipped when none of its feedthrough inputs changed since the major pass.
//  InputsOnly:    nothing else: output is a function of inputs and parameters (gain,
//                 sum, switch...). Skipped on minor passes the same way; and when every
//                 feedthrough input is itself fixed for the run, evaluated once at start.
enum class OutputDependence : std::uint8_t { Anything, DiscreteState, InputsOnly };

class Block {
 public:
  virtual ~Block() = default;

  // Called once per run, before the first pass, after parameters are final.
  // Compute per-run constants (P(h), Q(h)...) into the work area and set the
  // initial discrete/continuous state. `period_s` is the interval between this
  // block's updates in this run (h for Continuous/Step, T for Sampled).
  virtual void init(Context& /*ctx*/, double /*period_s*/) const {}

  // Compute outputs from inputs (feedthrough) and state. Must not allocate.
  virtual void output(Context& ctx) const = 0;

  // A block whose output() is one lowered operation (a line of ARFDS_LOWERED_OPS in
  // engine/kernel/lowered.hpp: a sum, gain, compare, trig...) sets all of `op` here and returns
  // true; output() must then compute exactly lowered::<kernel> of the same operands. The pass plan runs such blocks
  // as tapes, interpreted or compiled (docs/architecture.md, "Compiled pass plans").
  virtual bool lower(LoweredOp& /*op*/) const { return false; }

  // Continuous-state blocks: write d(state)/dt into ctx.xdot at the block's
  // state offset. Called on every pass after all outputs are computed.
  virtual void derivatives(Context& /*ctx*/) const {}

  // Discrete-state blocks: capture the inputs update() will use. Called at the end of
  // each major pass with a sample hit, after every block's output() -- so a
  // non-feedthrough input (one output() does not read, which breaks algebraic loops) is
  // read at its final value -- and only on blocks that declared BlockSetup::uses_sample.
  virtual void sample(Context& /*ctx*/) const {}

  // Discrete-state blocks: advance the discrete state by one period, after the
  // integration step in which this block had a sample hit. Uses what output()
  // saved in the work area at the major pass.
  virtual void update(Context& /*ctx*/) const {}

  // At the end of a run (ScenarioRun::finish_files, also after a fault):
  // append what this block wants reported -- one Finding per table that was
  // looked up outside its breakpoints. Keep the counts in the work area during
  // the major pass (no allocation per step); allocate only here.
  virtual void summarize(const Context& /*ctx*/, std::vector<Finding>& /*out*/) const {}

  // Per-run objects (BlockSetup::per_run_object) and Simulation::snapshot()/restore()
  // (linear analysis). Scratch: the object keeps nothing from one pass to the next (a
  // compiled parser, an input buffer); Copied: save_object() returns a copy of what it keeps
  // and restore_object() puts one back; Uncopied (the default): a snapshot cannot carry it,
  // and Snapshot::uncopied names the block.
  enum class ObjectState { Scratch, Copied, Uncopied };
  virtual ObjectState object_state() const { return ObjectState::Uncopied; }
  virtual std::shared_ptr<void> save_object(const Context& /*ctx*/) const { return nullptr; }
  virtual void restore_object(Context& /*ctx*/, const void* /*saved*/) const {}
  bool has_object() const { return object_slot_ != static_cast<std::size_t>(-1); }

  // Identification, for messages: the block's full path ("autopilot.elevator.kalpha").
  const std::string& path() const { return names_ ? names_->path : no_name(); }
  const std::string& type() const { return names_ ? names_->type : no_name(); }

  bool has_derivatives() const { return n_cstate_ > 0; }
  bool has_update() const { return has_update_; }
  bool has_sample() const { return has_sample_; }
  OutputDependence output_dependence() const { return dependence_; }
  std::size_t cstate_offset() const { return cstate_offset_; }
  std::size_t n_cstate() const { return n_cstate_; }

 protected:
  // Helpers for implementations.
  double in(const Context& c, std::uint32_t sig) const { return c.sig[sig]; }
  void out(Context& c, std::uint32_t sig, double v) const { c.sig[sig] = v; }
  // The work area, as the type the block declared with BlockSetup::work<T>() (checked in
  // debug and sanitizer builds: asking for another type throws std::logic_error).
  template <class T>
  T& work(Context& c) const {
    check_type(names_ ? names_->work_type : nullptr, typeid(T), "work");
    return *reinterpret_cast<T*>(c.work.data() + work_offset_);
  }
  template <class T>
  const T& work(const Context& c) const {
    check_type(names_ ? names_->work_type : nullptr, typeid(T), "work");
    return *reinterpret_cast<const T*>(c.work.data() + work_offset_);
  }
  double* x(Context& c) const { return c.x.data() + cstate_offset_; }
  double* xdot(Context& c) const { return c.xdot.data() + cstate_offset_; }
  double param(const Context& c, std::uint32_t p) const { return c.params[p]; }
  // The block's per-run object, of the type declared with BlockSetup::per_run_object<T>()
  // (checked in debug and sanitizer builds, as work<T>() is).
  template <class T>
  T* object(const Context& c) const {
    check_type(names_ ? names_->object_type : nullptr, typeid(T), "object");
    return static_cast<T*>(c.objects[object_slot_].get());
  }
  template <class T>
  void set_object(Context& c, std::shared_ptr<T> obj) const {
    check_type(names_ ? names_->object_type : nullptr, typeid(T), "object");
    c.objects[object_slot_] = std::move(obj);
  }

 private:
  friend class BlockSetup;
  friend class DiagramBuilder;
  // The names are for messages only, so they live out of line: the per-pass fields
  // (the vtable pointer, these offsets and the derived block's own indices) then share
  // the object's first cache line.
  struct Names {
    std::string path, type;
    const std::type_info* work_type = nullptr;    // BlockSetup::work<T>()
    const std::type_info* object_type = nullptr;  // BlockSetup::per_run_object<T>()
  };
  // Debug and sanitizer builds only: a block's work<T>() / object<T>() must name the declared type (none
  // declared: the engine's own copies, which have no names).
  static void check_type([[maybe_unused]] const std::type_info* declared,
                         [[maybe_unused]] const std::type_info& asked, [[maybe_unused]] const char* what) {
#if !defined(NDEBUG) || defined(ARFDS_CHECKED_CASTS)
    if (declared && *declared != asked)
      throw std::logic_error(std::string("block asks for its ") + what + " area as " + asked.name() +
                             " but declared " + declared->name());
#endif
  }
  std::unique_ptr<const Names> names_;  // set by BlockSetup::finish; none for the engine's own copies
  static const std::string& no_name() {
    static const std::string empty;
    return empty;
  }
  std::size_t cstate_offset_ = 0;
  std::size_t n_cstate_ = 0;
  std::size_t work_offset_ = 0;
  std::size_t object_slot_ = static_cast<std::size_t>(-1);
  bool has_update_ = false;
  bool has_sample_ = false;
  OutputDependence dependence_ = OutputDependence::Anything;
};

}  // namespace arfds
