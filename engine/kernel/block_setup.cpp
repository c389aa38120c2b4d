#include "engine/kernel/block_setup.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/kernel/block.hpp"
#include "engine/kernel/diagram_builder.hpp"
#include "engine/kernel/yaml_cache.hpp"
#include "engine/kernel/yaml_util.hpp"

namespace arfds {

namespace {
// Edit distance, for "did you mean": insertions, deletions, substitutions, case ignored.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string nearest_name(const std::string& given, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, given.size() / 3) + 1;
  for (const auto& n : names) {
    const std::size_t d = edit_distance(given, n);
    if (d < best_d) {
      best_d = d;
      best = n;
    }
  }
  return best;
}

BlockSetup::BlockSetup(DiagramBuilder& b, const YamlNode& node, std::string path,
                       std::string type, std::string file, const std::vector<ParamDoc>& declared)
    : builder_(b), node_(node), path_(std::move(path)), type_(std::move(type)), file_(std::move(file)),
      declared_(declared) {
  const YamlNode ins = node_["inputs"];
  if (ins && !ins.IsMap() && !ins.IsSequence())
    fail(ins, "'inputs' must be a map {port: signal} or a list [signal, ...]");
  const YamlNode ps = node_["params"];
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

void BlockSetup::fail(const YamlNode& where, const std::string& message) const {
  throw LoadError(builder_.location(where && where.IsDefined() ? where : node_, file_), path_, message);
}

std::uint32_t BlockSetup::connect(const std::string& port, const YamlNode& ref, SigType type,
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
  const YamlNode ins = node_["inputs"];
  if (!ins) return std::nullopt;
  if (ins.IsMap()) {
    const YamlNode ref = ins[port];
    if (ref) return connect(port, ref, type, feedthrough);
    // `"*": prefix` connects every port not named to the signal `prefix.port`
    // when there is one (35 aerodynamic coefficients from one database block).
    const YamlNode wild = ins["*"];
    if (!wild) return std::nullopt;
    if (!wild.IsScalar()) fail(wild, "'*' must name a block or subsystem whose outputs feed ports of the same name");
    if (!builder_.can_resolve(wild.Scalar() + "." + port) && !builder_.is_failed_reference(wild.Scalar()))
      return std::nullopt;
    return connect(port, YamlNode::scalar(wild.Scalar() + "." + port), type, feedthrough);
  }
  if (next_list_index_ < ins.size()) {
    const YamlNode ref = ins[next_list_index_++];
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
  const YamlNode ins = node_["inputs"];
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

YamlNode BlockSetup::lookup_param(const std::string& key) const {
  const YamlNode ps = node_["params"];
  if (!ps) return YamlNode::undefined();
  return ps[key];
}

namespace {
[[noreturn]] void computed_default_read(const std::string& type, const std::string& key) {
  throw std::logic_error("block type '" + type + "' reads parameter '" + key +
                         "', which has a computed default, without asking has() first");
}
}  // namespace

const ParamDoc& BlockSetup::declared(const std::string& key, std::initializer_list<ParamType> types,
                                     const char* reader) {
  const ParamDoc* d = nullptr;
  for (const ParamDoc& p : declared_)
    if (p.name == key) d = &p;
  if (!d)
    throw std::logic_error("block type '" + type_ + "' reads parameter '" + key +
                           "', which its registration does not declare (add it to the ParamDoc "
                           "list of ARFDS_REGISTER_BLOCK)");
  const bool run_reader = std::string(reader) == "param";
  if (std::find(types.begin(), types.end(), d->type) == types.end() || d->run_parameter != run_reader)
    throw std::logic_error("block type '" + type_ + "' reads parameter '" + key + "' with " + reader +
                           "() but declares it " + d->type_text());
  if (std::find(used_params_.begin(), used_params_.end(), key) == used_params_.end())
    used_params_.push_back(key);
  return *d;
}

std::uint32_t BlockSetup::param(const std::string& key) {
  const ParamDoc& d = declared(key, {ParamType::Real}, "param");
  if (!d.default_from.empty())
    throw std::logic_error("block type '" + type_ + "': parameter '" + key +
                           "' takes its default from " + d.default_from + ": read it with param(key, default)");
  const double def = d.default_value ? std::get<double>(*d.default_value) : 0.0;
  param_ids_.push_back(builder_.block_param(*this, key, lookup_param(key), def, d.default_value.has_value(),
                                            d.unit, d.meaning));
  return param_ids_.back();
}

std::uint32_t BlockSetup::param(const std::string& key, double load_default) {
  const ParamDoc& d = declared(key, {ParamType::Real}, "param");
  if (d.default_from.empty())
    throw std::logic_error("block type '" + type_ + "': parameter '" + key +
                           "' is not declared with pd::run_from, so it takes no default at load");
  param_ids_.push_back(builder_.block_param(*this, key, lookup_param(key), load_default, true, d.unit, d.meaning));
  return param_ids_.back();
}

double BlockSetup::constant(const std::string& key) {
  const ParamDoc& d = declared(key, {ParamType::Real, ParamType::Integer}, "constant");
  const YamlNode v = lookup_param(key);
  if (!v) {
    if (!d.default_value && !d.default_from.empty()) computed_default_read(type_, key);
    if (!d.default_value) fail("missing parameter '" + key + "' (" + d.meaning + ", " + d.unit + ")");
    if (d.type == ParamType::Integer) return static_cast<double>(std::get<long long>(*d.default_value));
    return std::get<double>(*d.default_value);
  }
  auto num = scalar_number(v);
  if (!num) fail(v, "parameter '" + key + "' must be a number (" + d.unit + ")");
  if (d.type == ParamType::Integer && (*num != std::floor(*num) || std::fabs(*num) > 9.0e15))
    fail(v, "parameter '" + key + "' must be a whole number");
  return *num;
}

bool BlockSetup::flag(const std::string& key) {
  const ParamDoc& d = declared(key, {ParamType::Boolean}, "flag");
  const YamlNode v = lookup_param(key);
  if (!v) {
    if (!d.default_value && !d.default_from.empty()) computed_default_read(type_, key);
    if (!d.default_value) fail("missing parameter '" + key + "' (" + d.meaning + ")");
    return std::get<bool>(*d.default_value);
  }
  auto num = scalar_number(v);
  if (!num || (*num != 0.0 && *num != 1.0)) fail(v, "parameter '" + key + "' must be true or false (or 1 or 0)");
  return *num != 0.0;
}

std::string BlockSetup::text(const std::string& key) {
  const ParamDoc& d = declared(key, {ParamType::Text}, "text");
  const YamlNode v = lookup_param(key);
  if (!v) {
    if (!d.default_value && !d.default_from.empty()) computed_default_read(type_, key);
    if (!d.default_value) fail("missing parameter '" + key + "' (" + d.meaning + ")");
    return std::get<std::string>(*d.default_value);
  }
  if (!v.IsScalar()) fail(v, "parameter '" + key + "' must be text");
  if (!d.choices.empty() && std::find(d.choices.begin(), d.choices.end(), v.Scalar()) == d.choices.end()) {
    std::string list;
    for (const auto& c : d.choices) list += (list.empty() ? "" : ", ") + c;
    fail(v, "parameter '" + key + "' must be one of " + list + ", not '" + v.Scalar() + "'");
  }
  return v.Scalar();
}

std::vector<double> BlockSetup::reals(const std::string& key) {
  const ParamDoc& d = declared(key, {ParamType::RealList}, "reals");
  const YamlNode v = lookup_param(key);
  if (!v) {
    if (!d.default_value && !d.default_from.empty()) computed_default_read(type_, key);
    if (!d.default_value) fail("missing parameter '" + key + "' (a list of numbers)");
    return std::get<std::vector<double>>(*d.default_value);
  }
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

YamlNode BlockSetup::structured(const std::string& key) {
  const ParamDoc& d = declared(key, {ParamType::Structured}, "structured");
  const YamlNode v = lookup_param(key);
  if (!v && d.required()) fail("missing parameter '" + key + "' (" + d.meaning + ")");
  return v;
}

bool BlockSetup::has(const std::string& key) const {
  bool known = false;
  for (const ParamDoc& p : declared_) known = known || p.name == key;
  if (!known)
    throw std::logic_error("block type '" + type_ + "' asks for parameter '" + key +
                           "', which its registration does not declare");
  return static_cast<bool>(lookup_param(key));
}

std::filesystem::path BlockSetup::resolve_path(const std::string& relative) const {
  std::filesystem::path p(relative);
  if (p.is_absolute()) return p;
  return (std::filesystem::path(file_).parent_path() / p).lexically_normal();
}

const YamlNode& BlockSetup::yaml_file(const std::filesystem::path& file) {
  return builder_.parsed(file);
}

void BlockSetup::continuous_states(std::size_t n) { n_cstate_ = n; }

void BlockSetup::reserve_work(std::size_t bytes, std::size_t align) {
  work_bytes_ = bytes;
  work_align_ = align;
}

void BlockSetup::finish(Block& block) {
  block.names_ = std::make_unique<const Block::Names>(Block::Names{path_, type_, work_type_, object_type_});
  block.has_update_ = uses_update_;
  block.has_sample_ = uses_sample_;
  // A block with continuous state reads the stage state in output(): never skipped.
  block.dependence_ = n_cstate_ > 0 ? OutputDependence::Anything : dependence_;
  // Parameters the YAML gives that the type does not declare are mistakes (with the nearest
  // declared name); so are declared ones this configuration of the block does not read.
  if (const YamlNode ps = node_["params"]) {
    for (auto it = ps.begin(); it != ps.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (std::find(used_params_.begin(), used_params_.end(), k) != used_params_.end()) continue;
      std::vector<std::string> names;
      for (const ParamDoc& p : declared_) names.push_back(p.name);
      if (std::find(names.begin(), names.end(), k) != names.end())
        fail(it->first, "parameter '" + k + "' is not used by a " + type_ +
                            " block configured like this one (remove it)");
      std::string known;
      for (const auto& u : names) known += (known.empty() ? "" : ", ") + u;
      const std::string near = nearest_name(k, names);
      fail(it->first, "unknown parameter '" + k + "' for a " + type_ + " block" +
                          (near.empty() ? std::string() : " (did you mean '" + near + "'?)") +
                          (known.empty() ? std::string(" (it takes none)") : " (parameters: " + known + ")"));
    }
  }
  if (const YamlNode ins = node_["inputs"]) {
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
