// Builds a Diagram from YAML in two walks over the same files:
//  1. discovery: every block is constructed once with a BlockSetup that only
//     records the outputs it declares, so the whole symbol table (signals,
//     aliases, subsystem exports, run parameters) is known;
//  2. build: every block is constructed again, now with each input resolved to
//     its signal index, each parameter to its index, and types checked.
// Then blocks are sorted by data dependency (algebraic loops are errors) and
// state and work offsets are assigned. Internal to the engine.
#pragma once

#include "engine/kernel/yaml_tree.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/kernel/diagram.hpp"

namespace arfds {

class DiagramBuilder {
 public:
  enum class Mode { Discover, Build };

  std::shared_ptr<Diagram> build_file(const std::filesystem::path& file);
  // Keep going after a block's error (collect them; throw LoadErrors at the end).
  void collect_errors(bool on) { collect_ = on; }
  std::shared_ptr<Diagram> build_string(const std::string& yaml, const std::string& name);

  // ---- used by BlockSetup ------------------------------------------------
  Mode mode() const { return mode_; }
  std::uint32_t declare_output(const BlockSetup& s, const std::string& port, SigType type,
                               const std::string& unit, const YamlNode& where);
  std::uint32_t resolve_input(const BlockSetup& s, const std::string& port, const YamlNode& ref,
                              SigType type, bool feedthrough, const std::string& unit = "");
  std::uint32_t block_param(const BlockSetup& s, const std::string& key, const YamlNode& value,
                            double default_value, bool has_default, const std::string& unit,
                            const std::string& meaning);
  void reserve_state(std::size_t n_cstate, std::size_t work_bytes, std::size_t work_align,
                     Block& b);
  void reserve_object(Block& b);
  // Whether a reference resolves in the current block's scope (always true
  // while discovering, when nothing resolves yet).
  bool can_resolve(const std::string& ref) const {
    return mode_ == Mode::Discover || resolve(current_scope_, ref).has_value();
  }
  // `arfds check` (collecting errors): `ref` names (an output of) a block that failed to
  // load, whose error is the one to report.
  bool is_failed_reference(const std::string& ref) const {
    return collect_ && mode_ == Mode::Build && refers_to_failed(scopes_[current_scope_].prefix + ref);
  }
  SourceLocation location(const YamlNode& n, const std::string& file) const;
  // BlockSetup::shared: objects loaded for blocks, by type and key, for this load.
  std::shared_ptr<const void> find_shared(const std::string& key) const {
    const auto it = shared_.find(key);
    return it == shared_.end() ? nullptr : it->second;
  }
  void keep_shared(const std::string& key, std::shared_ptr<const void> v) { shared_.emplace(key, std::move(v)); }
  // A diagram or data file parsed once per load: discovery and build both walk every
  // file, several entries may name one data file, and several blocks read one vehicle
  // file (BlockSetup::yaml_file). Keyed by the lexically normal path.
  const YamlNode& parsed(const std::filesystem::path& file);
  // weakly_canonical(file) (the include-cycle check's key), looked up once per file and load:
  // each call stats every component of the path.
  const std::string& canonical(const std::filesystem::path& file);

 private:
  std::map<std::string, std::shared_ptr<const void>> shared_;
  struct Scope {
    std::string prefix;  // "" for the root, "autopilot." for a subsystem
    int parent = -1;
    std::string file;
    std::optional<RateSpec> default_rate;
  };
  struct Alias {
    int scope;        // scope in which `ref` is resolved
    std::string ref;  // reference text
    SourceLocation where;
  };
  struct PendingInput {
    std::size_t block;
    std::uint32_t signal;
    bool feedthrough;
  };

  std::map<std::string, YamlNode> parsed_;  // parsed(): lexically normal path -> document
  std::map<std::string, std::string> canonical_;  // canonical(): path -> weakly_canonical, once per load

  void run(const YamlNode& root, const std::string& file);
  void walk(const YamlNode& doc, const std::string& file, int scope, int depth,
            std::vector<std::string>& file_stack);
  void declare_parameters(const YamlNode& params, const std::string& file);
  void build_block(const YamlNode& bn, const std::string& file, int scope,
                   std::set<std::string>& names);
  RateSpec parse_rate(const YamlNode& n, const std::string& file) const;
  // The top-level `run_options:` section (Diagram::run_option_params).
  void parse_run_options(const YamlNode& ro, const std::string& file, int depth);
  void label_units(const YamlNode& units, const std::string& file, const std::string& path);
  std::optional<std::uint32_t> lookup(const std::string& full, int depth) const;
  std::optional<std::uint32_t> resolve(int scope, const std::string& ref, int depth = 0) const;
  std::string suggestions(int scope, const std::string& ref) const;
  void sort_and_finish();
  [[noreturn]] void fail(const YamlNode& n, const std::string& file, const std::string& block,
                         const std::string& msg) const;

  Mode mode_ = Mode::Discover;
  std::shared_ptr<Diagram> d_;
  std::vector<Scope> scopes_;
  int current_scope_ = 0;
  int next_scope_ = 1;
  bool collect_ = false;
  std::vector<LoadError> errors_;
  std::set<std::string> failed_blocks_;  // paths of blocks whose construction failed
  bool refers_to_failed(const std::string& full) const;
  std::size_t current_block_ = 0;

  // Symbol table (filled in discovery, kept for build).
  std::unordered_map<std::string, std::uint32_t> produced_;  // canonical name -> signal id
  std::vector<SignalInfo> signals_;
  std::unordered_map<std::string, Alias> aliases_;
  struct DeclaredParam {
    ParamInfo info;
  };
  std::vector<DeclaredParam> declared_params_;
  std::unordered_map<std::string, std::size_t> declared_param_index_;

  // Build products.
  std::vector<std::unique_ptr<Block>> blocks_;
  std::vector<RateSpec> rates_;
  std::vector<SourceLocation> block_where_;
  std::vector<std::string> block_keys_;                 // per block: Diagram::config_key
  std::vector<std::vector<std::uint32_t>> block_params_;  // per block: run parameters used
  std::vector<PendingInput> inputs_;
  std::size_t n_cstate_ = 0;
  std::size_t work_bytes_ = 0;
  std::size_t n_objects_ = 0;
};

}  // namespace arfds
