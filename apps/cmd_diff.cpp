// `arfds diff A.yaml B.yaml`: the semantic difference of two diagram files -- blocks added,
// removed, renamed (matched by type, parameters and wiring), parameters changed (with the
// unit the block type declares), inputs rewired, rates changed; the diagram's parameters,
// inputs, outputs and subsystems -- independent of key order, formatting and block order.
// `--git REV FILE` compares FILE at a git revision with the working copy; `--external` takes
// git's external-diff arguments (docs/diagrams.md, "Reviewing changes").
// Exit 0: equivalent; 1: different; 3: unreadable input.
#include "engine/kernel/yaml_tree.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "engine/kernel/input_cache.hpp"
#include "engine/kernel/input_file.hpp"
#include "engine/kernel/registry.hpp"
#include "engine/kernel/yaml_util.hpp"

namespace {

constexpr const char* kHelp =
    "usage: arfds diff A.yaml B.yaml\n"
    "       arfds diff --git REV FILE      FILE at git revision REV against the working copy\n"
    "       arfds diff --external PATH OLD OLD_HEX OLD_MODE NEW NEW_HEX NEW_MODE   (git diff driver)\n"
    "  The semantic difference of two diagram files: blocks added, removed, renamed (matched by\n"
    "  type, parameters and wiring), parameters changed (old -> new, with units), inputs rewired,\n"
    "  rates changed, and the diagram's parameters, inputs, outputs and subsystems. Key order,\n"
    "  formatting and block order do not count. Exit 0: equivalent; 1: different; 3: bad input.\n";

// A value as text that ignores formatting: numbers by value (1 == 1.0), maps by sorted key.
std::string canon(const arfds::YamlNode& n) {
  if (!n || n.IsNull()) return "~";
  if (n.IsScalar()) {
    if (auto v = arfds::scalar_number(n)) {
      char buf[40];
      for (int prec = 1; prec <= 17; ++prec) {  // the shortest text that reads back the same
        std::snprintf(buf, sizeof buf, "%.*g", prec, *v);
        if (std::strtod(buf, nullptr) == *v) break;
      }
      return buf;
    }
    return n.Scalar();
  }
  std::string s;
  if (n.IsSequence()) {
    s = "[";
    for (std::size_t i = 0; i < n.size(); ++i) s += (i ? ", " : "") + canon(n[i]);
    return s + "]";
  }
  std::map<std::string, std::string> m;
  for (auto it = n.begin(); it != n.end(); ++it) m[it->first.Scalar()] = canon(it->second);
  s = "{";
  bool first = true;
  for (const auto& [k, v] : m) {
    s += (first ? "" : ", ") + k + ": " + v;
    first = false;
  }
  return s + "}";
}

struct NotADiagram : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Fields = std::map<std::string, std::string>;  // key -> canonical value

struct BlockView {
  std::string type, rate, units, doc;
  Fields params, inputs;
};

struct DiagramView {
  std::string name, rate;
  Fields parameters, outputs;
  std::set<std::string> inputs;
  std::map<std::string, Fields> subsystems;  // name -> file, inputs.<port>, rate
  std::map<std::string, BlockView> blocks;
  std::vector<std::string> block_order;
};

// The port names a block type documents ("udot (optional)" -> "udot"), for list-form inputs.
std::vector<std::string> port_names(const std::string& type) {
  std::vector<std::string> out;
  const arfds::BlockTypeInfo* info = arfds::BlockRegistry::instance().find(type);
  if (!info) return out;
  for (const auto& d : info->inputs) {
    std::size_t n = 0;
    while (n < d.size() && (std::isalnum(static_cast<unsigned char>(d[n])) || d[n] == '_')) ++n;
    if (n == 0 || d.find("..") != std::string::npos) return {};
    out.push_back(d.substr(0, n));
  }
  return out;
}

Fields inputs_of(const arfds::YamlNode& ins, const std::string& type) {
  Fields f;
  if (!ins) return f;
  if (ins.IsMap()) {
    for (auto it = ins.begin(); it != ins.end(); ++it) f[it->first.Scalar()] = canon(it->second);
  } else if (ins.IsSequence()) {
    const auto ports = port_names(type);
    for (std::size_t i = 0; i < ins.size(); ++i)
      f[i < ports.size() ? ports[i] : "#" + std::to_string(i + 1)] = canon(ins[i]);
  }
  return f;
}

DiagramView view(const arfds::YamlNode& doc, const std::string& file) {
  if (!doc.IsMap() || (doc.size() > 0 && !doc["diagram"]))
    throw NotADiagram(file + ": not a diagram (a YAML map with diagram:, blocks:, ...)");
  DiagramView d;
  d.name = canon(doc["diagram"]);
  if (doc["rate"]) d.rate = canon(doc["rate"]);
  if (const arfds::YamlNode p = doc["parameters"]; p && p.IsMap())
    for (auto it = p.begin(); it != p.end(); ++it) d.parameters[it->first.Scalar()] = canon(it->second);
  if (const arfds::YamlNode pf = doc["parameters_from"]) d.parameters["(parameters_from)"] = canon(pf);
  if (const arfds::YamlNode ro = doc["run_options"]; ro && ro.IsMap())
    for (auto it = ro.begin(); it != ro.end(); ++it)
      d.parameters["(run_options " + it->first.Scalar() + ")"] = canon(it->second);
  if (const arfds::YamlNode o = doc["outputs"]; o && o.IsMap())
    for (auto it = o.begin(); it != o.end(); ++it) d.outputs[it->first.Scalar()] = canon(it->second);
  if (const arfds::YamlNode i = doc["inputs"]; i && i.IsSequence())
    for (const auto& e : i) d.inputs.insert(canon(e));
  if (const arfds::YamlNode ss = doc["subsystems"]; ss && ss.IsSequence())
    for (const auto& s : ss) {
      Fields f;
      f["file"] = canon(s["file"]);
      if (s["rate"]) f["rate"] = canon(s["rate"]);
      for (const auto& [k, v] : inputs_of(s["inputs"], "")) f["input " + k] = v;
      d.subsystems[canon(s["name"])] = f;
    }
  if (const arfds::YamlNode bs = doc["blocks"]; bs && bs.IsSequence())
    for (const auto& b : bs) {
      if (!b.IsMap()) continue;
      const std::string name = canon(b["name"]);
      BlockView v;
      v.type = canon(b["type"]);
      v.rate = b["rate"] ? canon(b["rate"]) : "continuous";
      if (b["units"]) v.units = canon(b["units"]);
      if (const arfds::YamlNode p = b["params"]; p && p.IsMap())
        for (auto it = p.begin(); it != p.end(); ++it) v.params[it->first.Scalar()] = canon(it->second);
      v.inputs = inputs_of(b["inputs"], v.type);
      d.blocks[name] = v;
      d.block_order.push_back(name);
    }
  return d;
}

// A signal reference with a renamed block's old name replaced by its new one.
std::string renamed_ref(const std::string& ref, const std::map<std::string, std::string>& renames) {
  const auto dot = ref.find('.');
  const std::string head = ref.substr(0, dot);
  auto it = renames.find(head);
  if (it == renames.end()) return ref;
  return it->second + (dot == std::string::npos ? "" : ref.substr(dot));
}

Fields renamed(const Fields& f, const std::map<std::string, std::string>& renames) {
  Fields out;
  for (const auto& [k, v] : f) out[k] = renamed_ref(v, renames);
  return out;
}

std::string unit_of(const std::string& type, const std::string& param) {
  const arfds::BlockTypeInfo* info = arfds::BlockRegistry::instance().find(type);
  const arfds::ParamDoc* p = info ? info->param(param) : nullptr;
  return p && p->unit != "-" ? " [" + p->unit + "]" : "";
}

void diff_fields(const std::string& what, const Fields& a, const Fields& b, std::vector<std::string>& out,
                 const std::string& type = "") {
  for (const auto& [k, v] : a) {
    auto it = b.find(k);
    if (it == b.end()) out.push_back(what + " " + k + " removed (was " + v + ")");
    else if (it->second != v) out.push_back(what + " " + k + ": " + v + " -> " + it->second + (type.empty() ? "" : unit_of(type, k)));
  }
  for (const auto& [k, v] : b)
    if (!a.count(k)) out.push_back(what + " " + k + " added: " + v + (type.empty() ? "" : unit_of(type, k)));
}

std::vector<std::string> semantic_diff(const DiagramView& a, const DiagramView& b) {
  std::vector<std::string> out;
  if (a.name != b.name) out.push_back("diagram name: " + a.name + " -> " + b.name);
  if (a.rate != b.rate) out.push_back("diagram rate: " + (a.rate.empty() ? "(none)" : a.rate) + " -> " + (b.rate.empty() ? "(none)" : b.rate));
  diff_fields("parameter", a.parameters, b.parameters, out);
  for (const auto& i : a.inputs)
    if (!b.inputs.count(i)) out.push_back("input " + i + " removed");
  for (const auto& i : b.inputs)
    if (!a.inputs.count(i)) out.push_back("input " + i + " added");
  // Renames: a block only in A and one only in B of the same type, parameters and rate whose
  // inputs agree (after earlier renames), or whose parameters are not all defaults-alike.
  std::vector<std::string> only_a, only_b;
  for (const auto& n : a.block_order)
    if (!b.blocks.count(n)) only_a.push_back(n);
  for (const auto& n : b.block_order)
    if (!a.blocks.count(n)) only_b.push_back(n);
  std::map<std::string, std::string> renames;
  std::set<std::string> taken;
  for (int pass = 0; pass < 2; ++pass)  // inputs fed by a renamed block match on the second pass
    for (const auto& oa : only_a) {
      if (renames.count(oa)) continue;
      const BlockView& x = a.blocks.at(oa);
      for (const auto& nb : only_b) {
        if (taken.count(nb)) continue;
        const BlockView& y = b.blocks.at(nb);
        if (x.type == y.type && x.params == y.params && x.rate == y.rate &&
            renamed(x.inputs, renames) == y.inputs) {
          renames[oa] = nb;
          taken.insert(nb);
          break;
        }
      }
    }
  for (const auto& [o, n] : renames) out.push_back("block renamed: " + o + " -> " + n + " (" + a.blocks.at(o).type + ")");
  for (const auto& n : only_a)
    if (!renames.count(n)) out.push_back("block removed: " + n + " (" + a.blocks.at(n).type + ")");
  for (const auto& n : only_b)
    if (!taken.count(n)) out.push_back("block added: " + n + " (" + b.blocks.at(n).type + ")");
  for (const auto& n : b.block_order) {
    std::string old = n;
    for (const auto& [o, nn] : renames)
      if (nn == n) old = o;
    if (!a.blocks.count(old)) continue;
    const BlockView& x = a.blocks.at(old);
    const BlockView& y = b.blocks.at(n);
    const std::string w = "block " + n;
    if (x.type != y.type) out.push_back(w + ": type " + x.type + " -> " + y.type);
    diff_fields(w + ": parameter", x.params, y.params, out, y.type);
    diff_fields(w + ": input", renamed(x.inputs, renames), y.inputs, out);
    if (x.rate != y.rate) out.push_back(w + ": rate " + x.rate + " -> " + y.rate);
    if (x.units != y.units) out.push_back(w + ": units " + x.units + " -> " + y.units);
  }
  diff_fields("output", renamed(a.outputs, renames), b.outputs, out);
  for (const auto& [n, f] : a.subsystems) {
    auto it = b.subsystems.find(n);
    if (it == b.subsystems.end()) out.push_back("subsystem removed: " + n + " (" + f.at("file") + ")");
    else diff_fields("subsystem " + n + ":", renamed(f, renames), it->second, out);
  }
  for (const auto& [n, f] : b.subsystems)
    if (!a.subsystems.count(n)) out.push_back("subsystem added: " + n + " (" + f.at("file") + ")");
  return out;
}

arfds::YamlNode parse(const std::string& text, const std::string& name) {
  arfds::YamlNode doc;
  try {
    doc = arfds::parse_yaml(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(name + ":" + std::to_string(e.mark.line + 1) + ": YAML error: " + e.msg);
  }
  // The comparison walks every node as written out: a few aliases can stand for billions.
  if (arfds::expanded_node_count(doc, arfds::kMaxYamlExpandedNodes) > arfds::kMaxYamlExpandedNodes)
    throw std::runtime_error(name + ": the YAML expands to more than " + std::to_string(arfds::kMaxYamlExpandedNodes) +
                             " nodes (aliases?)");
  return doc;
}

// A diagram file whole: a regular file of at most the loader's bound (a FIFO or /dev/zero is
// refused, not read for ever).
std::string read_text(const std::string& file) {
  std::string text;
  std::uint64_t size = 0;
  if (!arfds::input_cache::read_whole_file(file, text, arfds::kMaxDiagramFileBytes, &size)) {
    if (size > arfds::kMaxDiagramFileBytes)
      throw std::runtime_error(file + ": the file is " + std::to_string(size) + " bytes; the limit is " +
                               std::to_string(arfds::kMaxDiagramFileBytes));
    throw std::runtime_error(file + ": cannot read (no such file, or not a regular file?)");
  }
  return text;
}

// `git show REV:./FILE`, run in FILE's folder; throws with git's message when it fails.
std::string git_show(const std::string& rev, const std::string& file) {
  std::string dir = ".", base = file;
  if (const auto slash = file.rfind('/'); slash != std::string::npos) {
    dir = file.substr(0, slash);
    base = file.substr(slash + 1);
  }
  const auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const std::string cmd = "git -C " + quote(dir) + " show " + quote(rev + ":./" + base) + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run git");
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int st = ::pclose(p);
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    while (!out.empty() && out.back() == '\n') out.pop_back();
    throw std::runtime_error(file + " at revision '" + rev + "': " + (out.empty() ? "git failed" : out));
  }
  return out;
}

int cmd_diff(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kHelp;
    return 0;
  }
  std::string a_text, b_text, a_name, b_name;
  bool external = false;
  try {
    if (args.size() == 3 && args[0] == "--git") {
      a_name = args[2] + "@" + args[1];
      b_name = args[2];
      a_text = git_show(args[1], args[2]);
      b_text = read_text(args[2]);
    } else if (args.size() == 8 && args[0] == "--external") {
      external = true;
      a_name = "a/" + args[1];
      b_name = "b/" + args[1];
      a_text = args[2] == "/dev/null" ? "" : read_text(args[2]);
      b_text = args[5] == "/dev/null" ? "" : read_text(args[5]);
    } else if (args.size() == 2 && args[0][0] != '-') {
      a_name = args[0];
      b_name = args[1];
      a_text = read_text(args[0]);
      b_text = read_text(args[1]);
    } else {
      std::cerr << "arfds: diff: give two files, --git REV FILE, or --external and git's 7 arguments\n" << kHelp;
      return 2;
    }
    const arfds::YamlNode a = a_text.empty() ? arfds::parse_yaml("{}") : parse(a_text, a_name);
    const arfds::YamlNode b = b_text.empty() ? arfds::parse_yaml("{}") : parse(b_text, b_name);
    const auto d = semantic_diff(view(a, a_name), view(b, b_name));
    if (d.empty()) {
      if (external) std::cout << "arfds diff " << a_name << " " << b_name << ": no semantic difference\n";
      return 0;
    }
    std::cout << "arfds diff " << a_name << " " << b_name << "\n";
    for (const auto& l : d) std::cout << "  " << l << "\n";
    return external ? 0 : 1;  // git stops at an external diff that exits non-zero
  } catch (const NotADiagram& e) {
    if (!external) {
      std::cerr << "arfds: diff: " << e.what() << "\n";
      return 3;
    }
    // A data file (a vehicle file) under the same .gitattributes glob: git's usual text diff.
    const std::string cmd = "git diff --no-index --no-ext-diff -- '" + args[2] + "' '" + args[5] + "'";
    (void)std::system(cmd.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "arfds: diff: " << e.what() << "\n";
    return external ? 0 : 3;
  }
}

const arfds::app::CommandRegistrar reg{"diff", "semantic difference of two diagrams (or of one across git revisions)",
                                       &cmd_diff};

}  // namespace
