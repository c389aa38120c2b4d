// A loaded block diagram: immutable once built. It holds the blocks in
// evaluation order, the signal and parameter tables and each block's rate
// specification. Runs (engine/simulator.hpp) keep every mutable value in their
// own Context, so one Diagram serves many runs at once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/kernel/block.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/params.hpp"
#include "engine/kernel/signal.hpp"

namespace arfds {

struct SignalInfo {
  std::string name;  // full path, e.g. "autopilot.elevator.limit.y"
  SigType type = SigType::Real;
  std::string unit;
  int producer = -1;  // index into Diagram::blocks(), or -1 for a free input
  SourceLocation where;
};

// A block's rate as written in the diagram; resolved per run against the
// run's parameters (a sampling period may be a run parameter such as GUIDDT,
// and `when` gates the rate on a switch such as function switch 1).
struct RateSpec {
  RateKind kind = RateKind::Continuous;
  double period_s = 0.0;                  // literal period, Sampled only
  std::optional<std::uint32_t> period_param;  // period from a run parameter
  std::optional<std::uint32_t> when_param;    // if set and 0 at run start: Continuous
};

// Run options a model takes from its run parameters, as its top-level `run_options:`
// section maps them (docs/diagrams.md): `steps_per_second: IDELT` makes IDELT the run's
// steps per second. An option the section does not map keeps RunOptions' default (or what
// the run is given); a parameter the section does not name is an ordinary parameter.
struct RunOptionParams {
  std::optional<std::uint32_t> steps_per_second;         // h = 1/value s
  std::optional<std::uint32_t> scheme;                   // 1 RK2, 2 RK4, 3 AM2, 4 AM4
  std::optional<std::uint32_t> predictor_only;           // != 0: Adams-Moulton predictor only
  std::optional<std::uint32_t> t0;                       // start time, s
  std::optional<std::uint32_t> single_step;              // != 0: the console steps one at a time
  std::optional<std::uint32_t> record_every_step_until;  // s; with record_every
  std::optional<std::uint32_t> record_every;             // s; with record_every_step_until
};
struct RunOptionKey {
  const char* key;      // as written under run_options:
  const char* meaning;  // for `arfds schema` and messages
  std::optional<std::uint32_t> RunOptionParams::*member;
};
inline constexpr RunOptionKey kRunOptionKeys[] = {
    {"steps_per_second", "integration steps per second (h = 1/value s)", &RunOptionParams::steps_per_second},
    {"scheme", "integration scheme (1 RK2, 2 RK4, 3 AM2, 4 AM4)", &RunOptionParams::scheme},
    {"predictor_only", "Adams-Moulton predictor-only switch (non-zero: on)", &RunOptionParams::predictor_only},
    {"t0", "start time, s", &RunOptionParams::t0},
    {"single_step", "console single-step switch (non-zero: on)", &RunOptionParams::single_step},
    {"record_every_step_until", "time until which every step is recorded, s (with record_every)",
     &RunOptionParams::record_every_step_until},
    {"record_every", "recording interval after that time, s (with record_every_step_until)",
     &RunOptionParams::record_every},
};

class Diagram {
 public:
  // Load a YAML diagram file (and the files it includes). Throws LoadError. Loading the
  // same path again while every file it read is unchanged returns the same diagram
  // (engine/kernel/loaded_models.hpp).
  static std::shared_ptr<const Diagram> load(const std::filesystem::path& file);
  // Load, collecting every block-level problem instead of stopping at the first
  // (`arfds check`): throws LoadErrors listing them all. A diagram-level mistake
  // (syntax, unknown key, a missing subsystem file) still stops the load.
  static std::shared_ptr<const Diagram> check(const std::filesystem::path& file);
  // Load from YAML text (tests, fuzzing); `name` labels messages.
  static std::shared_ptr<const Diagram> load_string(const std::string& yaml,
                                                    const std::string& name = "<string>");

  const std::vector<std::unique_ptr<Block>>& blocks() const { return blocks_; }
  const std::vector<RateSpec>& rates() const { return rates_; }  // per block
  const std::vector<SignalInfo>& signals() const { return signals_; }
  const ParamTable& params() const { return params_; }
  const RunOptionParams& run_option_params() const { return run_option_params_; }
  std::size_t n_cstate() const { return n_cstate_; }
  std::size_t work_bytes() const { return work_bytes_; }
  std::size_t n_objects() const { return n_objects_; }
  const std::string& name() const { return name_; }
  const std::string& file() const { return file_; }

  std::optional<std::uint32_t> find_signal(const std::string& name) const;
  // Every name find_signal() knows (block ports, first-output short names, exports,
  // subsystem inputs), sorted.
  std::vector<std::string> signal_names() const;
  std::optional<std::uint32_t> find_param(const std::string& name) const {
    return params_.find(name);
  }
  std::optional<std::size_t> find_block(const std::string& path) const;
  // Signals no block produces: free inputs a run may set.
  std::vector<std::uint32_t> free_inputs() const;
  // For `arfds diagram`: edges producer block -> consumer block, by signal.
  struct Edge {
    std::size_t from, to;
    std::uint32_t signal;
    bool feedthrough;
  };
  const std::vector<Edge>& edges() const { return edges_; }
  // Whether block `b`'s output() reads a signal no block produces (a free input a
  // run may set between steps): such a block's output is not fixed for the run.
  bool reads_free_input(std::size_t b) const { return reads_free_input_[b] != 0; }
  // For the scheduler's common-subexpression check (Simulation::plan_passes): an
  // InputsOnly block's type and configuration ("" for other blocks), the signals its
  // output() reads (feedthrough inputs, in port order), the run parameters it uses,
  // and its output signals (in port order).
  const std::string& config_key(std::size_t b) const { return config_keys_[b]; }
  const std::vector<std::uint32_t>& block_inputs(std::size_t b) const { return block_inputs_[b]; }
  const std::vector<std::uint32_t>& block_params(std::size_t b) const { return block_params_[b]; }
  const std::vector<std::uint32_t>& block_outputs(std::size_t b) const { return block_outputs_[b]; }

 private:
  friend class DiagramBuilder;
  std::string name_, file_;
  std::vector<std::unique_ptr<Block>> blocks_;
  std::vector<RateSpec> rates_;
  std::vector<SignalInfo> signals_;
  std::unordered_map<std::string, std::uint32_t> signal_index_;  // includes aliases
  std::unordered_map<std::string, std::size_t> block_index_;
  ParamTable params_;
  RunOptionParams run_option_params_;
  std::vector<Edge> edges_;
  std::vector<unsigned char> reads_free_input_;  // per block
  std::vector<std::string> config_keys_;
  std::vector<std::vector<std::uint32_t>> block_inputs_, block_params_, block_outputs_;
  std::size_t n_cstate_ = 0;
  std::size_t work_bytes_ = 0;
  std::size_t n_objects_ = 0;
};

}  // namespace arfds
