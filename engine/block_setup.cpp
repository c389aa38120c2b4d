#include "engine/block_setup.hpp"

#include <algorithm>

#include "engine/block.hpp"
#include "engine/diagram_builder.hpp"
#include "engine/yaml_cache.hpp"
#include "engine/yaml_util.hpp"

namespace arfds {

BlockSetup::BlockSetup(DiagramBuilder& b, const YAML::Node& node, std::string path,
                       std::string type, std::string file)
    : builder_(b), node_(node), path_(std::move(path)), type_(std::move(type)), file_(std::move(file)) {
  const YAML::Node ins = yaml_child(node_, "inputs");
  if (ins && !ins.IsMap() && !ins.IsSequence())
    fail(ins, "'inputs' must be a map {port: signal} or a list [signal, ...]");
  const YAML::Node ps = yaml_child(node_, "params");
  if (ps && !ps.IsMap()) fail(ps, "'params' must be a map {name: value}");
}

bool BlockSetup::discovering() const { return builder_.mode() == DiagramBuilder::Mode::Discover; }

std::shared_ptr<const void> BlockSetup::find_shared(const std::string& key) const {
  return builder_.find_shared(key);
}

void BlockSetup::keep_shared(const std::string& key, std::shared_ptr<const void> v) {
  builder_.keep_shared(key, std::move(v));
}

void BlockSetup::fail(const std::string& message) const {
  throw LoadError(builder_.location(node_, file_), path_, message);
}

void BlockSetup::fail(const YAML::Node& where, const std::string& message) const {
  throw LoadError(builder_.location(where && where.IsDefined() ? where : node_, file_), path_, message);
}

std::uint32_t BlockSetup::connect(const std::string& port, const YAML::Node& ref, SigType type,
                                  bool feedthrough) {
  return builder_.resolve_input(*this, port, ref, type, feedthrough, pending_unit_);
}

std::uint32_t BlockSetup::input_unit(const std::string& port, const std::string& unit, SigType type,
                                     bool feedthrough) {
  pending_unit_ = unit;
  const auto id = input(port, type, feedthrough);
  pending_unit_.clear();
  return id;
}

std::optional<std::uint32_t> BlockSetup::optional_input(const std::string& port, SigType type,
                                                        bool feedthrough) {
  declared_ports_.push_back(port);
  const YAML::Node ins = yaml_child(node_, "inputs");
  if (!ins) return std::nullopt;
  if (ins.IsMap()) {
    const YAML::Node ref = yaml_child(ins, port);
    if (ref) return connect(port, ref, type, feedthrough);
    // `"*": prefix` connects every port not named to the signal `prefix.port`
    // when there is one (35 aerodynamic coefficients from one database block).
    const YAML::Node wild = yaml_child(ins, "*");
    if (!wild) return std::nullopt;
    if (!wild.IsScalar()) fail(wild, "'*' must name a block or subsystem whose outputs feed ports of the same name");
    if (!builder_.can_resolve(wild.Scalar() + "." + port)) return std::nullopt;
    return connect(port, YAML::Node(wild.Scalar() + "." + port), type, feedthrough);
  }
  if (next_list_index_ < ins.size()) {
    const YAML::Node ref = ins[next_list_index_++];
    return connect(port, ref, type, feedthrough);
  }
  return std::nullopt;
}

std::uint32_t BlockSetup::input(const std::string& port, SigType type, bool feedthrough) {
  auto id = optional_input(port, type, feedthrough);
  if (!id) fail("input '" + port + "' is connected to nothing (add it under inputs:)");
  return *id;
}

std::vector<std::uint32_t> BlockSetup::input_list(std::size_t min_count, SigType type,
                                                  bool feedthrough) {
  const YAML::Node ins = yaml_child(node_, "inputs");
  if (!ins || !ins.IsSequence())
    fail(ins, "inputs must be a list [signal, ...] for a " + type_ + " block");
  if (ins.size() < min_count)
    fail(ins, "needs at least " + std::to_string(min_count) + " inputs, has " + std::to_string(ins.size()));
  std::vector<std::uint32_t> ids;
  for (; next_list_index_ < ins.size(); ++next_list_index_) {
    const std::string port = "u" + std::to_string(next_list_index_ + 1);
    declared_ports_.push_back(port);
    ids.push_back(connect(port, ins[next_list_index_], type, feedthrough));
  }
  return ids;
}

std::uint32_t BlockSetup::output(const std::string& port, SigType type, const std::string& unit) {
  if (!is_identifier(port)) fail("bad output port name '" + port + "'");
  return builder_.declare_output(*this, port, type, unit, node_);
}

YAML::Node BlockSetup::lookup_param(const std::string& key) const {
  const YAML::Node ps = yaml_child(node_, "params");
  if (!ps) return YAML::Node(YAML::NodeType::Undefined);
  return yaml_child(ps, key);
}

std::uint32_t BlockSetup::param(const std::string& key, const std::string& unit,
                                const std::string& meaning) {
  used_params_.push_back(key);
  param_ids_.push_back(builder_.block_param(*this, key, lookup_param(key), 0.0, false, unit, meaning));
  return param_ids_.back();
}

std::uint32_t BlockSetup::param(const std::string& key, const std::string& unit,
                                const std::string& meaning, double default_value) {
  used_params_.push_back(key);
  param_ids_.push_back(builder_.block_param(*this, key, lookup_param(key), default_value, true, unit, meaning));
  return param_ids_.back();
}

double BlockSetup::constant(const std::string& key, const std::string& unit) {
  used_params_.push_back(key);
  const YAML::Node v = lookup_param(key);
  if (!v) fail("missing parameter '" + key + "' (" + unit + ")");
  auto num = scalar_number(v);
  if (!num) fail(v, "parameter '" + key + "' must be a number (" + unit + ")");
  return *num;
}

double BlockSetup::constant(const std::string& key, const std::string& unit, double default_value) {
  used_params_.push_back(key);
  const YAML::Node v = lookup_param(key);
  if (!v) return default_value;
  auto num = scalar_number(v);
  if (!num) fail(v, "parameter '" + key + "' must be a number (" + unit + ")");
  return *num;
}

std::string BlockSetup::text(const std::string& key) {
  used_params_.push_back(key);
  const YAML::Node v = lookup_param(key);
  if (!v) fail("missing parameter '" + key + "'");
  if (!v.IsScalar()) fail(v, "parameter '" + key + "' must be text");
  return v.Scalar();
}

std::string BlockSetup::text(const std::string& key, const std::string& default_value) {
  used_params_.push_back(key);
  const YAML::Node v = lookup_param(key);
  if (!v) return default_value;
  if (!v.IsScalar()) fail(v, "parameter '" + key + "' must be text");
  return v.Scalar();
}

std::vector<double> BlockSetup::reals(const std::string& key) {
  used_params_.push_back(key);
  const YAML::Node v = lookup_param(key);
  if (!v) fail("missing parameter '" + key + "' (a list of numbers)");
  if (!v.IsSequence()) fail(v, "parameter '" + key + "' must be a list of numbers");
  std::vector<double> out;
  out.reserve(v.size());
  for (const auto& e : v) {
    auto num = scalar_number(e);
    if (!num) fail(e, "parameter '" + key + "': every entry must be a number");
    out.push_back(*num);
  }
  return out;
}

std::vector<double> BlockSetup::reals(const std::string& key, const std::vector<double>& default_value) {
  if (!lookup_param(key)) {
    used_params_.push_back(key);
    return default_value;
  }
  return reals(key);
}

bool BlockSetup::has(const std::string& key) const { return static_cast<bool>(lookup_param(key)); }

YAML::Node BlockSetup::params_node() const {
  // A block reading its parameters raw takes over checking them.
  const_cast<BlockSetup*>(this)->raw_params_ = true;
  const YAML::Node ps = yaml_child(node_, "params");
  return ps ? ps : YAML::Node(YAML::NodeType::Map);
}

std::filesystem::path BlockSetup::resolve_path(const std::string& relative) const {
  std::filesystem::path p(relative);
  if (p.is_absolute()) return p;
  return (std::filesystem::path(file_).parent_path() / p).lexically_normal();
}

const YAML::Node& BlockSetup::yaml_file(const std::filesystem::path& file) {
  return builder_.parsed(file);
}

void BlockSetup::continuous_states(std::size_t n) { n_cstate_ = n; }

void BlockSetup::reserve_work(std::size_t bytes, std::size_t align) {
  work_bytes_ = bytes;
  work_align_ = align;
}

void BlockSetup::finish(Block& block) {
  block.names_ = std::make_unique<const Block::Names>(Block::Names{path_, type_});
  block.has_update_ = uses_update_;
  block.has_sample_ = uses_sample_;
  // A block with continuous state reads the stage state in output(): never skipped.
  block.dependence_ = n_cstate_ > 0 ? OutputDependence::Anything : dependence_;
  // Parameters the YAML gives but the block never asked for are mistakes.
  if (const YAML::Node ps = yaml_child(node_, "params"); ps && !raw_params_) {
    for (auto it = ps.begin(); it != ps.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (std::find(used_params_.begin(), used_params_.end(), k) == used_params_.end()) {
        std::string known;
        for (const auto& u : used_params_) known += (known.empty() ? "" : ", ") + u;
        fail(it->first, "unknown parameter '" + k + "' for a " + type_ + " block" +
                            (known.empty() ? std::string(" (it takes none)") : " (known: " + known + ")"));
      }
    }
  }
  if (const YAML::Node ins = yaml_child(node_, "inputs")) {
    if (ins.IsMap()) {
      for (auto it = ins.begin(); it != ins.end(); ++it) {
        const std::string k = it->first.Scalar();
        if (k == "*") continue;
        if (std::find(declared_ports_.begin(), declared_ports_.end(), k) == declared_ports_.end()) {
          std::string known;
          for (const auto& u : declared_ports_) known += (known.empty() ? "" : ", ") + u;
          fail(it->first, "unknown input port '" + k + "' for a " + type_ + " block" +
                              (known.empty() ? std::string(" (it has none)") : " (ports: " + known + ")"));
        }
      }
    } else if (next_list_index_ < ins.size()) {
      fail(ins[next_list_index_], "too many inputs: a " + type_ + " block takes " +
                                      std::to_string(next_list_index_));
    }
  }
  builder_.reserve_state(n_cstate_, work_bytes_, work_align_, block);
  if (per_run_object_) builder_.reserve_object(block);
}

}  // namespace arfds
