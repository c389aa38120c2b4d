#include "engine/kernel/diagram_builder.hpp"
#include "engine/kernel/load_warnings.hpp"

#include <algorithm>
#include <functional>
#include <queue>

#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/did_you_mean.hpp"
#include "engine/kernel/input_cache.hpp"
#include "engine/kernel/input_file.hpp"
#include "engine/kernel/loaded_models.hpp"
#include "engine/kernel/registry.hpp"
#include "engine/kernel/yaml_cache.hpp"
#include "engine/kernel/yaml_util.hpp"
#include <yaml-cpp/depthguard.h>

namespace arfds {

namespace {

constexpr int kMaxIncludeDepth = 32;
// A diagram file larger than this is refused: yaml-cpp holds ~100x the text (a 50 MB file
// of 785,836 blocks took 5.8 GB). The largest diagram of this repository is under 20 kB.
constexpr std::uintmax_t kMaxFileBytes = kMaxDiagramFileBytes;

const std::set<std::string> kDiagramKeys = {"diagram", "doc",     "parameters", "parameters_from", "inputs",
                                            "blocks",  "outputs", "subsystems", "rate", "run_options"};
const std::set<std::string> kBlockKeys = {"name", "type", "inputs", "params", "rate", "units", "doc"};
const std::set<std::string> kSubsystemKeys = {"name", "file", "inputs", "rate", "doc"};

std::string nesting_message(const YAML::DeepRecursion& e) {
  return "YAML nesting deeper than " + std::to_string(e.depth()) + " levels (lists or maps inside each other)";
}

// yaml-cpp keeps every entry of a map with a repeated key, and lookups find the first:
// a second `k:` was silently ignored. Refused here, at the repeated key. Aliases make
// the tree a graph that can expand exponentially ("billion laughs"): the walk counts the
// nodes it visits and stops at kMaxYamlExpandedNodes.
void refuse_duplicate_keys(const YamlNode& n, const std::string& file, std::size_t& visited) {
  if (++visited > kMaxYamlExpandedNodes)
    throw LoadError({file, n.Mark().line + 1, n.Mark().column + 1}, "",
                    "the YAML expands to more than " + std::to_string(kMaxYamlExpandedNodes) + " nodes (aliases?)");
  if (n.IsSequence()) {
    for (const auto& c : n) refuse_duplicate_keys(c, file, visited);
  } else if (n.IsMap()) {
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const YamlNode k = it->first;
      if (k.IsScalar() && !seen.insert(k.Scalar()).second)
        throw LoadError({file, k.Mark().line + 1, k.Mark().column + 1}, "",
                        "key '" + k.Scalar().substr(0, 60) + "' appears twice in the same map");
      refuse_duplicate_keys(it->second, file, visited);
    }
  }
}
void refuse_duplicate_keys(const YamlNode& root, const std::string& file) {
  std::size_t visited = 0;
  refuse_duplicate_keys(root, file, visited);
}

YamlNode parse_yaml_file(const std::filesystem::path& file) {
  const std::string text = input_cache::read_input_file(file.string(), kMaxFileBytes, "YAML");
  try {
    // The duplicate-key walk depends on the bytes alone: a tree from the cache passed it.
    return load_yaml_cached_checked(text, [&](const YamlNode& root) { refuse_duplicate_keys(root, file.string()); });
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp's own message is "bad file"
    throw LoadError({file.string(), e.mark.line + 1, e.mark.column + 1}, "", nesting_message(e));
  } catch (const YAML::Exception& e) {
    throw LoadError({file.string(), e.mark.line + 1, e.mark.column + 1}, "",
                    "YAML syntax: " + e.msg);
  }
}

// What a YAML subtree says, as a string two subtrees share only when they say the same:
// each node's type, style and tag (not the plain and quoted scalars' "?" and "!", which
// blocks do not read), its scalar length-prefixed, its children in order. (It replaced
// YAML::Dump, a tenth of a load, and distinguishes at least what Dump did.)
void append_content_key(const YamlNode& n, std::string& key) {
  key += static_cast<char>('0' + static_cast<int>(n.Type()));
  key += static_cast<char>('0' + static_cast<int>(n.Style()));
  if (const std::string& tag = n.Tag(); !tag.empty() && tag != "?" && tag != "!") key.append(tag).push_back('\0');
  if (n.IsScalar()) {
    key.append(std::to_string(n.Scalar().size())).push_back(':');
    key += n.Scalar();
  } else if (n.IsSequence() || n.IsMap()) {
    key.append(std::to_string(n.size())).push_back('[');
    if (n.IsSequence()) {
      for (const auto& c : n) append_content_key(c, key);
    } else {
      for (const auto& kv : n) {
        append_content_key(kv.first, key);
        append_content_key(kv.second, key);
      }
    }
    key.push_back(']');
  }
}

}  // namespace

SourceLocation DiagramBuilder::location(const YamlNode& n, const std::string& file) const {
  if (n && n.Mark().line >= 0) return {file, n.Mark().line + 1, n.Mark().column + 1};
  return {file, 0, 0};
}

void DiagramBuilder::fail(const YamlNode& n, const std::string& file, const std::string& block,
                          const std::string& msg) const {
  throw LoadError(location(n, file), block, msg);
}

const YamlNode& DiagramBuilder::parsed(const std::filesystem::path& file) {
  const std::string key = file.lexically_normal().string();
  auto it = parsed_.find(key);
  if (it == parsed_.end()) it = parsed_.emplace(key, parse_yaml_file(file)).first;
  return it->second;
}

const std::string& DiagramBuilder::canonical(const std::filesystem::path& file) {
  auto [it, fresh] = canonical_.try_emplace(file.string());
  if (fresh) {
    it->second = std::filesystem::weakly_canonical(file).string();
    input_cache::record_resolved(file.string(), it->second);
  }
  return it->second;
}

std::shared_ptr<Diagram> DiagramBuilder::build_file(const std::filesystem::path& file) {
  const YamlNode root = parse_yaml_file(file);
  run(root, file.string());
  return d_;
}

std::shared_ptr<Diagram> DiagramBuilder::build_string(const std::string& yaml,
                                                      const std::string& name) {
  YamlNode root;
  try {
    root = parse_yaml(yaml);
    refuse_duplicate_keys(root, name);
  } catch (const YAML::DeepRecursion& e) {
    throw LoadError({name, e.mark.line + 1, e.mark.column + 1}, "", nesting_message(e));
  } catch (const YAML::Exception& e) {
    throw LoadError({name, e.mark.line + 1, e.mark.column + 1}, "", "YAML syntax: " + e.msg);
  }
  run(root, name);
  return d_;
}

void DiagramBuilder::run(const YamlNode& root, const std::string& file) {
  if (!root.IsMap()) fail(root, file, "", "a diagram file must be a map (diagram:, blocks:, ...)");
  LoadWarningSink warnings;
  for (Mode m : {Mode::Discover, Mode::Build}) {
    mode_ = m;
    warnings.clear();  // the build pass meets the same blocks as discovery: keep its own
    d_ = std::make_shared<Diagram>();
    d_->file_ = file;
    d_->name_ = root["diagram"] && root["diagram"].IsScalar() ? root["diagram"].Scalar() : "";
    // Scopes are numbered in walk order; the build walk reuses discovery's
    // scopes so an alias may refer to a subsystem walked later.
    if (m == Mode::Discover) scopes_.clear();
    next_scope_ = 1;
    blocks_.clear();
    rates_.clear();
    block_where_.clear();
    block_keys_.clear();    // per block, as blocks_: the build walk's, not discovery's too
    block_params_.clear();
    inputs_.clear();
    n_cstate_ = work_bytes_ = n_objects_ = 0;
    if (m == Mode::Build) {
      // Declared run parameters first, in discovery order, so their ids are stable.
      for (const auto& dp : declared_params_) d_->params_.declare(dp.info);
    }
    if (m == Mode::Discover) scopes_.push_back(Scope{"", -1, file, std::nullopt});
    std::vector<std::string> stack{canonical(file)};
    walk(root, file, 0, 0, stack);
  }
  if (!errors_.empty()) throw LoadErrors(errors_);
  sort_and_finish();
  warnings.keep(d_);
}

void DiagramBuilder::declare_parameters(const YamlNode& params, const std::string& file) {
  if (!params) return;
  if (!params.IsMap()) fail(params, file, "", "'parameters' must be a map NAME: {value, unit, doc}");
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string name = it->first.Scalar();
    if (!is_identifier(name)) fail(it->first, file, "", "bad parameter name '" + name + "'");
    const YamlNode spec = it->second;  // a copy: it-> yields a proxy that dies at the ;
    if (!spec.IsMap())
      fail(spec, file, "",
           "parameter '" + name + "' must be a map {value: ..., unit: ..., doc: ...}");
    for (auto k = spec.begin(); k != spec.end(); ++k) {
      const std::string key = k->first.Scalar();
      if (key != "value" && key != "unit" && key != "doc")
        fail(k->first, file, "",
             "parameter '" + name + "': unknown key '" + key + "' (expected value, unit, doc)");
    }
    const auto v = scalar_number(spec["value"]);
    if (!v) fail(spec["value"] ? spec["value"] : spec, file, "",
                 "parameter '" + name + "' needs a numeric 'value'");
    if (!spec["unit"] || !spec["unit"].IsScalar())
      fail(spec, file, "", "parameter '" + name + "' needs a 'unit' (use \"-\" for none)");
    ParamInfo info{name, *v, spec["unit"].Scalar(),
                   spec["doc"] && spec["doc"].IsScalar() ? spec["doc"].Scalar() : "",
                   location(it->first, file)};
    if (mode_ == Mode::Discover) {
      auto f = declared_param_index_.find(name);
      if (f == declared_param_index_.end()) {
        declared_param_index_.emplace(name, declared_params_.size());
        declared_params_.push_back({info});
      } else if (declared_params_[f->second].info.default_value != info.default_value ||
                 declared_params_[f->second].info.unit != info.unit) {
        fail(it->first, file, "",
             "parameter '" + name + "' is declared again with a different value or unit (first at " +
                 declared_params_[f->second].info.where.str() + ")");
      }
    }
  }
}

void DiagramBuilder::parse_run_options(const YamlNode& ro, const std::string& file, int depth) {
  if (depth > 0) fail(ro, file, "", "'run_options' belongs in the top-level diagram, not in a subsystem file");
  if (!ro.IsMap()) fail(ro, file, "", "'run_options' must be a map OPTION: RUN_PARAMETER (e.g. steps_per_second: IDELT)");
  std::vector<std::string> keys;
  for (const auto& k : kRunOptionKeys) keys.emplace_back(k.key);
  for (auto it = ro.begin(); it != ro.end(); ++it) {
    const std::string key = it->first.Scalar();
    const RunOptionKey* k = nullptr;
    for (const auto& c : kRunOptionKeys)
      if (key == c.key) k = &c;
    if (!k) {
      std::string all;
      for (const auto& c : keys) all += (all.empty() ? "" : ", ") + c;
      fail(it->first, file, "", "unknown run option '" + key + "'" + did_you_mean(key, keys) + " (options: " + all + ")");
    }
    const YamlNode v = it->second;
    if (!v.IsScalar() || !is_identifier(v.Scalar()))
      fail(v, file, "", "run option '" + key + "' must name a run parameter");
    if (mode_ != Mode::Build) continue;
    const auto id = d_->params_.find(v.Scalar());
    if (!id) fail(v, file, "", "run option '" + key + "': unknown run parameter '" + v.Scalar() + "'");
    d_->run_option_params_.*(k->member) = *id;
  }
  if (mode_ == Mode::Build &&
      d_->run_option_params_.record_every_step_until.has_value() != d_->run_option_params_.record_every.has_value())
    fail(ro, file, "", "run options 'record_every_step_until' and 'record_every' go together: give both or neither");
}

RateSpec DiagramBuilder::parse_rate(const YamlNode& n, const std::string& file) const {
  RateSpec r;
  auto param_or_number = [&](const YamlNode& v, const char* what) -> std::pair<double, std::optional<std::uint32_t>> {
    if (auto num = scalar_number(v)) return {*num, std::nullopt};
    if (v && v.IsScalar()) {
      if (mode_ == Mode::Discover) return {0.0, std::nullopt};
      if (auto id = d_->params_.find(v.Scalar())) return {0.0, *id};
      fail(v, file, "", std::string("rate ") + what + ": unknown run parameter '" + v.Scalar() + "'");
    }
    fail(v ? v : n, file, "", std::string("rate ") + what + " must be a number or a run parameter name");
  };
  if (n.IsScalar()) {
    if (n.Scalar() == "continuous") r.kind = RateKind::Continuous;
    else if (n.Scalar() == "step") r.kind = RateKind::Step;
    else fail(n, file, "", "unknown rate '" + n.Scalar() + "' (continuous, step, or {sampled: T})");
    return r;
  }
  if (!n.IsMap()) fail(n, file, "", "rate must be continuous, step, or {sampled: T, when: SWITCH}");
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k != "sampled" && k != "step" && k != "when")
      fail(it->first, file, "", "unknown rate key '" + k + "' (sampled, step, when)");
  }
  if (n["sampled"]) {
    r.kind = RateKind::Sampled;
    auto [v, p] = param_or_number(n["sampled"], "period");
    r.period_s = v;
    r.period_param = p;
    if (!p && mode_ == Mode::Build && !(v > 0.0)) fail(n["sampled"], file, "", "sampling period must be > 0 s");
  } else if (n["step"]) {
    r.kind = RateKind::Step;
  } else {
    fail(n, file, "", "rate map needs 'sampled: T' or 'step: true'");
  }
  if (n["when"]) {
    if (!n["when"].IsScalar()) fail(n["when"], file, "", "rate 'when' must name a run parameter");
    if (mode_ == Mode::Build) {
      auto id = d_->params_.find(n["when"].Scalar());
      if (!id) fail(n["when"], file, "", "rate 'when': unknown run parameter '" + n["when"].Scalar() + "'");
      r.when_param = *id;
    }
  }
  return r;
}

void DiagramBuilder::walk(const YamlNode& doc, const std::string& file, int scope, int depth,
                          std::vector<std::string>& file_stack) {
  if (!doc.IsMap()) fail(doc, file, "", "a diagram file must be a map (diagram:, blocks:, ...)");
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!kDiagramKeys.count(key))
      fail(it->first, file, "",
           "unknown key '" + key +
               "' (a diagram has diagram, doc, parameters, parameters_from, inputs, blocks, outputs, subsystems, rate, "
               "run_options)");
  }
  const std::string prefix = scopes_[scope].prefix;
  declare_parameters(doc["parameters"], file);
  // Run parameters kept in a data file (the vehicle file): sections of it,
  // each entry NAME: {value, unit[, doc]}.
  if (const YamlNode& pf = doc["parameters_from"]) {
    if (!pf.IsSequence()) fail(pf, file, "", "'parameters_from' must be a list of {file, sections}");
    for (const auto& e : pf) {
      if (!e.IsMap() || !e["file"] || !e["file"].IsScalar() || !e["sections"] || !e["sections"].IsSequence())
        fail(e, file, "", "a parameters_from entry is {file: path, sections: [name, ...]}");
      const auto path = (std::filesystem::path(file).parent_path() / e["file"].Scalar()).lexically_normal();
      const YamlNode data = parsed(path);
      for (const auto& sec : e["sections"]) {
        if (!sec.IsScalar()) fail(sec, file, "", "a section is a name");
        const YamlNode part = data.IsMap() ? data[sec.Scalar()] : YamlNode();
        if (!part) fail(sec, file, "", "no section '" + sec.Scalar() + "' in " + path.string());
        declare_parameters(part, path.string());
      }
    }
  }
  if (const YamlNode& ro = doc["run_options"]) parse_run_options(ro, file, depth);
  // A file's own `rate:` wins over the rate its includer gives the subsystem.
  if (doc["rate"]) scopes_[scope].default_rate = parse_rate(doc["rate"], file);

  std::set<std::string> names;  // block, subsystem and input names in this scope
  // Inputs: bound by the includer; at the root they are free signals a run may set.
  if (const YamlNode& ins = doc["inputs"]) {
    if (!ins.IsSequence()) fail(ins, file, "", "'inputs' must be a list of signal names");
    for (const auto& in : ins) {
      if (!in.IsScalar() || !is_identifier(in.Scalar()))
        fail(in, file, "", "an input must be a plain name (letters, digits, _)");
      const std::string nm = in.Scalar();
      if (!names.insert(nm).second) fail(in, file, "", "duplicate name '" + nm + "'");
      if (scope == 0 && mode_ == Mode::Discover) {
        const auto id = static_cast<std::uint32_t>(signals_.size());
        signals_.push_back(SignalInfo{nm, SigType::Real, "", -1, location(in, file)});
        produced_.emplace(nm, id);
      }
    }
  }
  // Subsystems first: their exports are names in this scope.
  if (const YamlNode& subs = doc["subsystems"]) {
    if (!subs.IsSequence()) fail(subs, file, "", "'subsystems' must be a list");
    for (const auto& sn : subs) {
      if (!sn.IsMap()) fail(sn, file, "", "a subsystem must be a map {name, file, inputs}");
      for (auto it = sn.begin(); it != sn.end(); ++it)
        if (!kSubsystemKeys.count(it->first.Scalar()))
          fail(it->first, file, "", "unknown subsystem key '" + it->first.Scalar() + "' (name, file, inputs, rate, doc)");
      if (!sn["name"] || !sn["name"].IsScalar() || !is_identifier(sn["name"].Scalar()))
        fail(sn, file, "", "a subsystem needs a 'name' (letters, digits, _)");
      const std::string nm = sn["name"].Scalar();
      if (!names.insert(nm).second) fail(sn["name"], file, "", "duplicate name '" + nm + "'");
      if (!sn["file"] || !sn["file"].IsScalar()) fail(sn, file, prefix + nm, "a subsystem needs a 'file'");
      const auto sub_path = (std::filesystem::path(file).parent_path() / sn["file"].Scalar()).lexically_normal();
      // An include fan-out (each file including the next twice) grows as 2^depth.
      if (next_scope_ >= static_cast<int>(kMaxSubsystemInstances))
        fail(sn, file, prefix + nm,
             "more than " + std::to_string(kMaxSubsystemInstances) + " subsystem instances in the expanded diagram");
      if (depth + 1 > kMaxIncludeDepth)
        fail(sn, file, prefix + nm, "subsystems nested deeper than " + std::to_string(kMaxIncludeDepth));
      const std::string canon = canonical(sub_path);
      if (std::find(file_stack.begin(), file_stack.end(), canon) != file_stack.end())
        fail(sn["file"], file, prefix + nm, "subsystem file includes itself: " + sub_path.string());
      YamlNode sub_doc;
      try {
        sub_doc = parsed(sub_path);
      } catch (const LoadError& e) {
        // Say where it was included from, too.
        throw LoadError(e.where(), prefix + nm,
                        e.bare_message() + " (included from " + location(sn["file"], file).str() + ")");
      }
      const int child = next_scope_++;
      Scope sc{prefix + nm + ".", scope, sub_path.string(), scopes_[scope].default_rate};
      if (sn["rate"]) sc.default_rate = parse_rate(sn["rate"], file);
      if (mode_ == Mode::Discover) scopes_.push_back(sc);
      else scopes_[child] = sc;  // same walk order: same index (rates now resolved)
      // Bind the child's inputs to references in this scope.
      std::set<std::string> child_inputs;
      if (sub_doc.IsMap() && sub_doc["inputs"] && sub_doc["inputs"].IsSequence())
        for (const auto& in : sub_doc["inputs"])
          if (in.IsScalar()) child_inputs.insert(in.Scalar());
      const YamlNode& binds = sn["inputs"];
      if (binds && !binds.IsMap()) fail(binds, file, prefix + nm, "subsystem 'inputs' must be a map {its_input: signal}");
      std::set<std::string> bound;
      if (binds)
        for (auto it = binds.begin(); it != binds.end(); ++it) {
          const std::string in = it->first.Scalar();
          if (!child_inputs.count(in))
            fail(it->first, file, prefix + nm, "subsystem has no input '" + in + "' (" + sub_path.filename().string() + ")");
          if (!it->second.IsScalar()) fail(it->second, file, prefix + nm, "input '" + in + "' must name a signal");
          bound.insert(in);
          if (mode_ == Mode::Discover)
            aliases_[sc.prefix + in] = Alias{scope, it->second.Scalar(), location(it->second, file)};
        }
      for (const auto& in : child_inputs)
        if (!bound.count(in)) fail(sn, file, prefix + nm, "subsystem input '" + in + "' is connected to nothing");
      file_stack.push_back(canon);
      walk(sub_doc, sub_path.string(), child, depth + 1, file_stack);
      file_stack.pop_back();
    }
  }
  if (const YamlNode& blocks = doc["blocks"]) {
    if (!blocks.IsSequence()) fail(blocks, file, "", "'blocks' must be a list");
    for (const auto& bn : blocks) {
      // Outside the try: `arfds check` collects block errors, but this one ends the load.
      if (blocks_.size() + failed_blocks_.size() >= kMaxDiagramBlocks)
        fail(bn, file, "", "more than " + std::to_string(kMaxDiagramBlocks) + " blocks in the expanded diagram");
      try {
        build_block(bn, file, scope, names);
      } catch (const LoadError& e) {
        if (!collect_) throw;
        // Discovery meets the same errors as the build; count them once, in the build.
        if (mode_ == Mode::Build) errors_.push_back(e);
        if (bn.IsMap() && bn["name"] && bn["name"].IsScalar()) failed_blocks_.insert(prefix + bn["name"].Scalar());
      }
    }
  }
  if (const YamlNode& outs = doc["outputs"]) {
    if (!outs.IsMap()) fail(outs, file, "", "'outputs' must be a map {export_name: signal}");
    for (auto it = outs.begin(); it != outs.end(); ++it) {
      const std::string nm = it->first.Scalar();
      if (!is_identifier(nm)) fail(it->first, file, "", "bad output name '" + nm + "'");
      if (!it->second.IsScalar()) fail(it->second, file, "", "output '" + nm + "' must name a signal");
      if (mode_ == Mode::Discover) {
        if (names.count(nm)) fail(it->first, file, "", "output '" + nm + "' has the name of a block, input or subsystem");
        aliases_[prefix + nm] = Alias{scope, it->second.Scalar(), location(it->second, file)};
      } else if (!resolve(scope, it->second.Scalar())) {
        fail(it->second, file, "",
             "output '" + nm + "': unknown signal '" + it->second.Scalar() + "'" + suggestions(scope, it->second.Scalar()));
      }
    }
  }
}

void DiagramBuilder::build_block(const YamlNode& bn, const std::string& file, int scope,
                                 std::set<std::string>& names) {
  const std::string prefix = scopes_[scope].prefix;
  if (!bn.IsMap()) fail(bn, file, "", "a block must be a map {name, type, inputs, params}");
  for (auto it = bn.begin(); it != bn.end(); ++it)
    if (!kBlockKeys.count(it->first.Scalar()))
      fail(it->first, file, bn["name"] && bn["name"].IsScalar() ? prefix + bn["name"].Scalar() : "",
           "unknown key '" + it->first.Scalar() + "' (a block has name, type, inputs, params, rate, units, doc)");
  if (!bn["name"] || !bn["name"].IsScalar() || !is_identifier(bn["name"].Scalar()))
    fail(bn, file, "", "a block needs a 'name' (letters, digits, _)");
  const std::string name = bn["name"].Scalar();
  const std::string path = prefix + name;
  if (!names.insert(name).second) fail(bn["name"], file, path, "duplicate name '" + name + "'");
  if (LoadWarningSink* w = LoadWarningSink::current()) w->block(location(bn, file).str(), path);
  if (!bn["type"] || !bn["type"].IsScalar()) fail(bn, file, path, "a block needs a 'type'");
  const std::string type = bn["type"].Scalar();
  const BlockTypeInfo* info = BlockRegistry::instance().find(type);
  if (!info) {
    std::string known;
    for (const auto& [t, _] : BlockRegistry::instance().all()) {
      (void)_;
      if (!known.empty()) known += ", ";
      known += t;
    }
    fail(bn["type"], file, path, "unknown block type '" + type + "' (known: " + known + ")");
  }
  current_scope_ = scope;
  current_block_ = blocks_.size();
  BlockSetup setup(*this, bn, path, type, file, info->params);
  std::unique_ptr<Block> block;
  try {
    block = info->make(setup);
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& e) {
    fail(bn, file, path, e.what());
  }
  setup.finish(*block);
  // In both walks: discovery sets the labels before any connection is checked, and the
  // build meets a bad `units:` again, which is where `arfds check` collects its errors.
  if (bn["units"]) label_units(bn["units"], file, path);
  RateSpec rate = scopes_[scope].default_rate.value_or(RateSpec{});
  if (bn["rate"]) rate = parse_rate(bn["rate"], file);
  // What makes two InputsOnly blocks compute the same function (besides their inputs
  // and the values of their run parameters, compared per run): the type and everything
  // under params: as written. The folder is part of it because a block may name a file
  // relative to its diagram.
  std::string key;
  if (block->output_dependence() == OutputDependence::InputsOnly) {
    key = type + "\n" + std::filesystem::path(file).parent_path().string() + "\n";
    if (const YamlNode ps = bn["params"]) append_content_key(ps, key);
  }
  blocks_.push_back(std::move(block));
  rates_.push_back(rate);
  block_where_.push_back(location(bn, file));
  block_keys_.push_back(std::move(key));
  block_params_.push_back(setup.param_ids());
}

// `units: {port: unit}` on a block: the unit of an output a generic block cannot know
// (a gain or a limiter passes degrees through as well as feet). A block that declares its
// output's unit itself must agree.
void DiagramBuilder::label_units(const YamlNode& units, const std::string& file, const std::string& path) {
  if (!units.IsMap()) fail(units, file, path, "'units' must be a map {output: unit}, e.g. {y: deg}");
  for (auto it = units.begin(); it != units.end(); ++it) {
    const std::string port = it->first.Scalar();
    const auto id = produced_.find(path + "." + port);
    if (id == produced_.end()) {
      std::string ports;
      for (const auto& sig : signals_)
        if (sig.producer == static_cast<int>(current_block_))
          ports += (ports.empty() ? "" : ", ") + sig.name.substr(path.size() + 1);
      fail(it->first, file, path, "units: the block has no output '" + port + "' (outputs: " + ports + ")");
    }
    if (!it->second.IsScalar() || it->second.Scalar().empty())
      fail(it->second, file, path, "units: output '" + port + "' needs a unit name (use \"-\" for none)");
    SignalInfo& si = signals_[id->second];
    const std::string unit = it->second.Scalar();
    if (!si.unit.empty() && si.unit != unit)
      fail(it->second, file, path, "units: output '" + port + "' is in " + si.unit + ", not " + unit);
    si.unit = unit;
  }
}

std::uint32_t DiagramBuilder::declare_output(const BlockSetup& s, const std::string& port,
                                             SigType type, const std::string& unit,
                                             const YamlNode& where) {
  const std::string full = s.path() + "." + port;
  if (mode_ == Mode::Discover) {
    if (produced_.count(full) || aliases_.count(full))
      throw LoadError(location(where, s.file()), s.path(), "output '" + port + "' declared twice");
    const auto id = static_cast<std::uint32_t>(signals_.size());
    signals_.push_back(SignalInfo{full, type, unit, static_cast<int>(current_block_), location(where, s.file())});
    produced_.emplace(full, id);
    // A block's first output can be named by the block path alone.
    if (!aliases_.count(s.path()) && !produced_.count(s.path()))
      aliases_[s.path()] = Alias{-1, full, {}};
    return id;
  }
  return produced_.at(full);
}

std::optional<std::uint32_t> DiagramBuilder::lookup(const std::string& full, int depth) const {
  if (depth > 64) return std::nullopt;  // alias chains this long are cycles
  if (auto it = produced_.find(full); it != produced_.end()) return it->second;
  if (auto it = aliases_.find(full); it != aliases_.end()) {
    if (it->second.scope < 0) return lookup(it->second.ref, depth + 1);
    return resolve(it->second.scope, it->second.ref, depth + 1);
  }
  return std::nullopt;
}

std::optional<std::uint32_t> DiagramBuilder::resolve(int scope, const std::string& ref, int depth) const {
  if (!ref.empty() && ref[0] == '/') return lookup(ref.substr(1), depth);  // absolute name
  return lookup(scopes_[scope].prefix + ref, depth);
}

std::string DiagramBuilder::suggestions(int scope, const std::string& ref) const {
  // Offer names in this scope that share the reference's first component or
  // its last one -- the usual typo is in one part of a dotted name.
  const std::string& prefix = scopes_[scope].prefix;
  const std::string head = ref.substr(0, ref.find('.'));
  const std::string tail = ref.substr(ref.rfind('.') + 1);
  std::vector<std::string> found, locals;
  auto consider = [&](const std::string& full) {
    if (full.compare(0, prefix.size(), prefix) != 0) return;
    const std::string local = full.substr(prefix.size());
    if (local.find('.') != local.rfind('.')) return;  // deeper than one level
    const std::string lh = local.substr(0, local.find('.'));
    const std::string lt = local.substr(local.rfind('.') + 1);
    if (lh == head || lt == tail) found.push_back(local);
    locals.push_back(local);
  };
  for (const auto& [n, _] : produced_) { (void)_; consider(n); }
  for (const auto& [n, _] : aliases_) { (void)_; consider(n); }
  for (auto& n : near_names(ref, locals)) found.push_back(std::move(n));  // 'onw' for 'one' 
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  if (found.empty()) return "";
  std::string s = " (did you mean: ";
  for (std::size_t i = 0; i < found.size() && i < 6; ++i) s += (i ? ", " : "") + found[i];
  return s + ")";
}

std::uint32_t DiagramBuilder::resolve_input(const BlockSetup& s, const std::string& port,
                                            const YamlNode& ref, SigType type, bool feedthrough,
                                            const std::string& unit) {
  if (mode_ == Mode::Discover) return 0;
  if (!ref.IsScalar()) throw LoadError(location(ref, s.file()), s.path(), "input '" + port + "' must name a signal");
  const auto id = resolve(current_scope_, ref.Scalar());
  // A reference to a block that failed to load is that block's error, not a second one.
  if (!id && collect_ && refers_to_failed(scopes_[current_scope_].prefix + ref.Scalar())) return 0;
  if (!id)
    throw LoadError(location(ref, s.file()), s.path(),
                    "input '" + port + "' is connected to unknown signal '" + ref.Scalar() + "'" +
                        suggestions(current_scope_, ref.Scalar()));
  const SignalInfo& si = signals_[*id];
  if (!assignable(si.type, type))
    throw LoadError(location(ref, s.file()), s.path(),
                    "input '" + port + "' wants a " + std::string(to_string(type)) + " signal but '" +
                        si.name + "' is " + std::string(to_string(si.type)));
  if (!unit.empty() && !si.unit.empty() && unit != si.unit)
    throw LoadError(location(ref, s.file()), s.path(),
                    "input '" + port + "' wants a signal in " + unit + " but '" + si.name + "' is in " + si.unit);
  inputs_.push_back(PendingInput{current_block_, *id, feedthrough});
  return *id;
}

namespace {
// A unit a value can be checked against: not empty, not "-" (dimensionless or unit-agnostic,
// as a generic gain's k is), and not a description such as "units of u" or "units/s".
bool definite_unit(const std::string& u) {
  return !u.empty() && u != "-" && u.find("units") == std::string::npos;
}
}  // namespace

std::uint32_t DiagramBuilder::block_param(const BlockSetup& s, const std::string& key,
                                          const YamlNode& value, double default_value,
                                          bool has_default, const std::string& unit,
                                          const std::string& meaning) {
  if (mode_ == Mode::Discover) return 0;
  double v = default_value;
  YamlNode value_node = value;
  if (value && value.IsMap()) {
    // {value: 2.0, unit: deg}: the unit must be the one the block takes.
    for (auto it = value.begin(); it != value.end(); ++it)
      if (it->first.Scalar() != "value" && it->first.Scalar() != "unit")
        throw LoadError(location(it->first, s.file()), s.path(),
                        "parameter '" + key + "': unknown key '" + it->first.Scalar() + "' (value, unit)");
    const YamlNode u = value["unit"];
    if (!u || !u.IsScalar())
      throw LoadError(location(value, s.file()), s.path(), "parameter '" + key + "': a {value, unit} map needs a unit");
    if (!unit.empty() && u.Scalar() != unit)
      throw LoadError(location(u, s.file()), s.path(),
                      "parameter '" + key + "' is given in " + u.Scalar() + " but the block takes " + unit);
    value_node = value["value"];
    if (!value_node)
      throw LoadError(location(value, s.file()), s.path(), "parameter '" + key + "': a {value, unit} map needs a value");
  }
  if (const YamlNode& value = value_node) {
    if (auto num = scalar_number(value)) {
      v = *num;
    } else if (value.IsScalar()) {
      if (auto id = d_->params_.find(value.Scalar())) {
        // A named run parameter carries its declared unit; where the block takes a definite
        // unit and the parameter declares one, they must agree (as for {value, unit} above).
        const std::string& declared = d_->params_.info(*id).unit;
        if (definite_unit(unit) && definite_unit(declared) && declared != unit)
          throw LoadError(location(value, s.file()), s.path(),
                          "parameter '" + key + "': run parameter '" + value.Scalar() + "' is in " +
                              declared + " but the block takes " + unit);
        return *id;
      }
      throw LoadError(location(value, s.file()), s.path(),
                      "parameter '" + key + "': '" + value.Scalar() +
                          "' is neither a number nor a declared run parameter");
    } else {
      throw LoadError(location(value, s.file()), s.path(),
                      "parameter '" + key + "' must be a number or a run parameter name, not " + node_kind(value));
    }
  } else if (!has_default) {
    throw LoadError(location(s.node(), s.file()), s.path(),
                    "missing parameter '" + key + "' (" + meaning + ", " + unit + ")");
  }
  return d_->params_.declare(ParamInfo{s.path() + "." + key, v, unit, meaning, location(value, s.file())});
}

void DiagramBuilder::reserve_state(std::size_t n_cstate, std::size_t work_bytes,
                                   std::size_t work_align, Block& b) {
  b.cstate_offset_ = n_cstate_;
  b.n_cstate_ = n_cstate;
  n_cstate_ += n_cstate;
  if (work_align > kWorkAlign)
    throw LoadError({}, b.path(), "work area alignment above 16 bytes is not supported");
  work_align = std::max<std::size_t>(work_align, 1);
  work_bytes_ = (work_bytes_ + work_align - 1) / work_align * work_align;
  b.work_offset_ = work_bytes_;
  work_bytes_ += work_bytes;
}

bool DiagramBuilder::refers_to_failed(const std::string& full) const {
  // Through subsystem-input aliases too: a subsystem's input bound to a failed block's
  // output is that block's error (a NaN in its table is then the only one reported).
  std::string name = full;
  for (int depth = 0; depth <= 64; ++depth) {
    for (const auto& f : failed_blocks_)
      if (name == f || name.compare(0, f.size() + 1, f + ".") == 0) return true;
    const auto it = aliases_.find(name);
    if (it == aliases_.end()) return false;
    const std::string& ref = it->second.ref;
    if (it->second.scope < 0) name = ref;
    else if (!ref.empty() && ref[0] == '/') name = ref.substr(1);
    else name = scopes_[static_cast<std::size_t>(it->second.scope)].prefix + ref;
  }
  return false;
}

void DiagramBuilder::reserve_object(Block& b) { b.object_slot_ = n_objects_++; }

void DiagramBuilder::sort_and_finish() {
  const std::size_t n = blocks_.size();
  // Dependency edges through feedthrough inputs.
  std::vector<std::vector<std::size_t>> succ(n);
  std::vector<int> indeg(n, 0);
  std::vector<Diagram::Edge> edges;
  std::vector<unsigned char> free_fed(n, 0);  // reads a free input in output()
  for (const auto& pi : inputs_) {
    const int p = signals_[pi.signal].producer;
    if (p < 0) {
      if (pi.feedthrough) free_fed[pi.block] = 1;
      continue;
    }
    edges.push_back({static_cast<std::size_t>(p), pi.block, pi.signal, pi.feedthrough});
    if (!pi.feedthrough) continue;
    succ[p].push_back(pi.block);
    ++indeg[pi.block];
  }
  // Kahn's algorithm, lowest declaration index first: deterministic order.
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
  for (std::size_t i = 0; i < n; ++i)
    if (indeg[i] == 0) ready.push(i);
  std::vector<std::size_t> order;
  order.reserve(n);
  while (!ready.empty()) {
    const std::size_t b = ready.top();
    ready.pop();
    order.push_back(b);
    for (auto s : succ[b])
      if (--indeg[s] == 0) ready.push(s);
  }
  if (order.size() != n) {
    // Find one cycle among the blocks left, and name it. Iterative depth-first
    // search: a diagram may hold a loop of any length without exhausting the stack.
    std::vector<int> color(n, 0);  // 0 new, 1 on the path, 2 done
    std::vector<std::size_t> path;  // the current path
    std::vector<std::size_t> next;  // per path entry: index of the next successor to try
    std::vector<std::size_t> cycle;
    for (std::size_t i = 0; i < n && cycle.empty(); ++i) {
      if (indeg[i] == 0 || color[i] != 0) continue;
      path.assign(1, i);
      next.assign(1, 0);
      color[i] = 1;
      while (!path.empty() && cycle.empty()) {
        const std::size_t u = path.back();
        if (next.back() == succ[u].size()) {
          color[u] = 2;
          path.pop_back();
          next.pop_back();
          continue;
        }
        const std::size_t v = succ[u][next.back()++];
        if (indeg[v] == 0) continue;  // sorted already: not in a cycle
        if (color[v] == 1) {
          cycle.assign(std::find(path.begin(), path.end(), v), path.end());
        } else if (color[v] == 0) {
          color[v] = 1;
          path.push_back(v);
          next.push_back(0);
        }
      }
    }
    std::string msg = "algebraic loop: ";
    for (auto b : cycle) msg += blocks_[b]->path() + " -> ";
    msg += blocks_[cycle.front()]->path() +
           " (every block in the cycle feeds its input straight through; break it with a unit_delay, an integrator or another block with state)";
    throw LoadError(block_where_[cycle.front()], blocks_[cycle.front()]->path(), msg);
  }
  std::vector<std::size_t> new_index(n);
  for (std::size_t k = 0; k < n; ++k) new_index[order[k]] = k;
  for (std::size_t k = 0; k < n; ++k) {
    d_->blocks_.push_back(std::move(blocks_[order[k]]));
    d_->rates_.push_back(rates_[order[k]]);
    d_->reads_free_input_.push_back(free_fed[order[k]]);
    d_->config_keys_.push_back(std::move(block_keys_[order[k]]));
    d_->block_params_.push_back(std::move(block_params_[order[k]]));
    d_->block_index_.emplace(d_->blocks_.back()->path(), k);
  }
  for (auto& e : edges) {
    e.from = new_index[e.from];
    e.to = new_index[e.to];
  }
  d_->edges_ = std::move(edges);
  d_->block_inputs_.assign(n, {});
  for (const auto& pi : inputs_)
    if (pi.feedthrough) d_->block_inputs_[new_index[pi.block]].push_back(pi.signal);
  d_->block_outputs_.assign(n, {});
  for (std::uint32_t i = 0; i < signals_.size(); ++i)
    if (signals_[i].producer >= 0) d_->block_outputs_[new_index[signals_[i].producer]].push_back(i);
  for (auto& si : signals_)
    if (si.producer >= 0) si.producer = static_cast<int>(new_index[si.producer]);
  d_->signals_ = signals_;
  for (const auto& [nm, id] : produced_) d_->signal_index_.emplace(nm, id);
  for (const auto& [nm, _] : aliases_) {
    (void)_;
    if (auto id = lookup(nm, 0)) d_->signal_index_.emplace(nm, *id);
  }
  d_->n_cstate_ = n_cstate_;
  d_->work_bytes_ = work_bytes_;
  d_->n_objects_ = n_objects_;
}

// ---- Diagram ---------------------------------------------------------------

std::shared_ptr<const Diagram> Diagram::load(const std::filesystem::path& file) {
  if (auto d = loaded_models::find(file)) return d;
  std::shared_ptr<const Diagram> d;
  input_cache::ReadLog read;  // every file the build reads, for the next load's check
  {
    DiagramBuilder b;
    d = b.build_file(file);
  }
  loaded_models::keep(file, d, read);
  return d;
}

std::shared_ptr<const Diagram> Diagram::check(const std::filesystem::path& file) {
  DiagramBuilder b;
  b.collect_errors(true);
  return b.build_file(file);
}

std::shared_ptr<const Diagram> Diagram::load_string(const std::string& yaml, const std::string& name) {
  DiagramBuilder b;
  return b.build_string(yaml, name);
}

std::vector<std::string> Diagram::signal_names() const {
  std::vector<std::string> names;
  names.reserve(signal_index_.size());
  for (const auto& [n, _] : signal_index_) names.push_back(n);
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<std::uint32_t> Diagram::find_signal(const std::string& name) const {
  auto it = signal_index_.find(name);
  if (it == signal_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> Diagram::find_block(const std::string& path) const {
  auto it = block_index_.find(path);
  if (it == block_index_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::uint32_t> Diagram::free_inputs() const {
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < signals_.size(); ++i)
    if (signals_[i].producer < 0) v.push_back(i);
  return v;
}

}  // namespace arfds
