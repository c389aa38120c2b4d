#include "engine/host/scenario_dot.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "engine/kernel/block.hpp"
#include "engine/kernel/yaml_cache.hpp"

namespace arfds {

namespace {

std::string dot_quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o.push_back('\\');
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o.push_back(c);
  }
  return o + "\"";
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string leaf(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

// Diagram::config_key is "type\nfolder\n" and the block's `params:` in the builder's content
// encoding (append_content_key in engine/kernel/diagram_builder.cpp: node type and style digits, an
// optional tag ended by NUL, then "len:chars" for a scalar or "n[...]" for a sequence or
// map). This renders that encoding back as flow YAML, "{signs: +-, gains: [1, 0.1]}".
void render_content(const std::string& k, std::size_t& i, std::string& out) {
  if (i + 2 > k.size()) return;
  const int type = k[i] - '0';
  i += 2;  // type, style
  if (i < k.size() && k[i] != '[' && !std::isdigit(static_cast<unsigned char>(k[i]))) {
    const auto nul = k.find('\0', i);  // a tag
    i = nul == std::string::npos ? k.size() : nul + 1;
  }
  std::size_t n = 0;
  while (i < k.size() && std::isdigit(static_cast<unsigned char>(k[i]))) n = n * 10 + static_cast<std::size_t>(k[i++] - '0');
  if (type == 2) {  // scalar: "len:chars"
    if (i < k.size() && k[i] == ':') ++i;
    out += k.substr(i, n);
    i = std::min(k.size(), i + n);
    return;
  }
  if (type != 3 && type != 4) return;  // null / undefined
  if (i < k.size() && k[i] == '[') ++i;
  out += type == 3 ? "[" : "{";
  for (std::size_t c = 0; c < n && i < k.size(); ++c) {
    if (c) out += ", ";
    render_content(k, i, out);
    if (type == 4) {
      out += ": ";
      render_content(k, i, out);
    }
  }
  if (i < k.size() && k[i] == ']') ++i;
  out += type == 3 ? "]" : "}";
}

std::string params_text(const std::string& cfg) {
  const auto a = cfg.find('\n');
  const auto b = a == std::string::npos ? a : cfg.find('\n', a + 1);
  if (b == std::string::npos) return "";
  std::size_t i = b + 1;
  std::string out;
  render_content(cfg, i, out);
  return out;
}

// The value after `key:` in a block's YAML parameters (flow YAML, params_text), up to the
// next ',' / '}' / line end outside brackets; "" when absent.
std::string yaml_value(const std::string& cfg, const std::string& key) {
  const auto a = cfg.find(key + ":");
  if (a == std::string::npos) return "";
  std::size_t i = a + key.size() + 1, depth = 0;
  std::string v;
  for (; i < cfg.size(); ++i) {
    const char c = cfg[i];
    if (c == '[') ++depth;
    if (c == ']' && depth) --depth;
    if (!depth && (c == ',' || c == '}' || c == '\n')) break;
    v.push_back(c);
  }
  while (!v.empty() && (v.front() == ' ' || v.front() == '"')) v.erase(v.begin());
  while (!v.empty() && (v.back() == ' ' || v.back() == '"')) v.pop_back();
  return v;
}

// A block's numeric parameters by name and value ("min = -2"), the name without the
// block's own path (a diagram parameter keeps its name: "value = DELEIC = 1").
std::map<std::string, std::string> params_of(const Diagram& d, std::size_t b) {
  std::map<std::string, std::string> m;
  const std::string prefix = d.blocks()[b]->path() + ".";
  auto text = [](const ParamInfo& p) {
    // "-" and "units of u" (the input's own unit) are not units to print.
    const bool unitless = p.unit.empty() || p.unit == "-" || p.unit.rfind("units", 0) == 0;
    return num(p.default_value) + (unitless ? "" : " " + p.unit);
  };
  for (const ParamInfo& p : d.params().all())  // the block's own: PATH.key
    if (p.name.rfind(prefix, 0) == 0 && p.name.find('.', prefix.size()) == std::string::npos)
      m[p.name.substr(prefix.size())] = text(p);
  for (auto id : d.block_params(b)) {  // run parameters it uses (e.g. a sampling period)
    const ParamInfo& p = d.params().all()[id];
    if (p.name.rfind(prefix, 0) != 0) m[p.name] = text(p);
  }
  return m;
}

// A polynomial in s, descending powers, as text: "0.5 s + 1", "s² + 2 s + 1" (zero
// terms left out, unit coefficients shown only on s⁰, minus signs as −).
std::string poly_text(const std::vector<double>& c) {
  static const char* const sup[] = {"⁰", "¹", "²", "³", "⁴",
                                    "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double v = c[i];
    if (v == 0.0) continue;
    const std::size_t p = c.size() - 1 - i;
    const double a = v < 0 ? -v : v;
    out += out.empty() ? (v < 0 ? "−" : "") : (v < 0 ? " − " : " + ");
    if (p == 0 || a != 1.0) out += num(a) + (p ? " " : "");
    if (p >= 1) out += "s";
    if (p >= 2)
      for (char ch : std::to_string(p)) out += sup[ch - '0'];
  }
  return out.empty() ? "0" : out;
}

// The map node of `n` that starts at (line, column), both from 0.
std::optional<YamlNode> node_at(const YamlNode& n, int line, int column) {
  if (!n.IsMap() && !n.IsSequence()) return std::nullopt;
  if (n.IsMap() && n.Mark().line == line && n.Mark().column == column) return n;
  for (auto it = n.begin(); it != n.end(); ++it)
    if (auto hit = node_at(n.IsMap() ? it->second : *it, line, column)) return hit;
  return std::nullopt;
}

// A linear block's transfer function num(s)/den(s) from its parameters: transfer_function's
// num and den, the convolution blocks' forms with their K, A, B, C, W, D, E, modlag's
// gain/(s + gain). nullopt when a coefficient is not a number known at load.
struct Fraction {
  std::vector<double> num, den;
};
// A block's `params:` map as written in its YAML entry (found by the place its first
// output was declared); nullopt if there is none.
std::optional<YamlNode> params_yaml(const Diagram& d, std::size_t b) {
  const auto& outs = d.block_outputs(b);
  if (outs.empty()) return std::nullopt;
  const SourceLocation& w = d.signals()[outs[0]].where;
  try {
    const auto entry = node_at(load_yaml_file_cached(w.file), w.line - 1, w.column - 1);
    if (!entry) return std::nullopt;
    const YamlNode ps = (*entry)["params"];
    if (!ps || !ps.IsMap()) return std::nullopt;
    return ps;
  } catch (const std::exception&) {
    return std::nullopt;  // the file cannot be read again
  }
}

std::optional<Fraction> transfer_of(const Diagram& d, std::size_t b, const std::string& type) {
  const std::string prefix = d.blocks()[b]->path() + ".";
  auto p = [&](const char* k) -> std::optional<double> {
    const auto id = d.params().find(prefix + k);
    if (!id) return std::nullopt;
    return d.params().info(*id).default_value;
  };
  if (type == "modlag") {
    const auto g = p("gain");
    if (!g) return std::nullopt;
    return Fraction{{*g}, {1.0, *g}};
  }
  const auto ps = params_yaml(d, b);
  if (!ps) return std::nullopt;
  if (type == "transfer_function") {
    try {  // num and den are lists of numbers, kept by the block alone
      if (!(*ps)["num"] || !(*ps)["den"]) return std::nullopt;
      Fraction f{(*ps)["num"].as<std::vector<double>>(), (*ps)["den"].as<std::vector<double>>()};
      if (f.num.empty() || f.den.empty()) return std::nullopt;
      return f;
    } catch (const std::exception&) {
      return std::nullopt;  // not a list of numbers: drawn by name
    }
  }
  const YamlNode fn = (*ps)["form"];
  const std::string form = fn && fn.IsScalar() ? fn.Scalar() : std::string();
  const double K = p("K").value_or(1.0), A = p("A").value_or(0.0), B = p("B").value_or(type == "convolution_first_order" ? 1.0 : 0.0),
               C = p("C").value_or(0.0);
  if (type == "convolution_first_order") {
    const auto W = p("W");
    if (!W) return std::nullopt;
    const std::vector<double> den{1.0, *W};
    if (form == "1/(s+W)") return Fraction{{1.0}, den};
    if (form == "Ks/(s+W)") return Fraction{{K, 0.0}, den};
    if (form == "K(As+B)/(s+W)") return Fraction{{K * A, K * B}, den};
    if (form.empty() || form == "K/(s+W)") return Fraction{{K}, den};
    return std::nullopt;
  }
  if (type == "convolution_second_order") {
    const auto D = p("D"), E = p("E");
    if (!D || !E) return std::nullopt;
    const std::vector<double> den{1.0, *D, *E};
    if (form == "1/(s2+Ds+E)") return Fraction{{1.0}, den};
    if (form == "Ks/(s2+Ds+E)") return Fraction{{K, 0.0}, den};
    if (form == "Ks2/(s2+Ds+E)") return Fraction{{K, 0.0, 0.0}, den};
    if (form == "K(s+A)/(s2+Ds+E)") return Fraction{{K, K * A}, den};
    if (form == "K(As2+Bs+C)/(s2+Ds+E)") return Fraction{{K * A, K * B, K * C}, den};
    if (form.empty() || form == "K/(s2+Ds+E)") return Fraction{{K}, den};
  }
  return std::nullopt;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o.push_back(c);
  }
  return o;
}

std::string get(const std::map<std::string, std::string>& m, const std::string& k) {
  const auto it = m.find(k);
  return it == m.end() ? "?" : it->second;
}

// The node of one block, drawn as in a control block diagram (figures B1-B10): sums as
// circles with their signs, gains as triangles with their value, limiters, dead bands,
// hysteresis and lookups with an icon and their limits, switches with their condition.
std::string block_node(const Diagram& d, std::size_t b, const std::string& ind) {
  const Block& blk = *d.blocks()[b];
  const std::string& type = blk.type();
  const std::string name = leaf(blk.path());
  const auto ps = params_of(d, b);
  const std::string cfg = params_text(d.config_key(b));
  std::string shape = "box", label, style;
  auto sig = [&](std::size_t k) {
    const auto& in = d.block_inputs(b);
    return k < in.size() ? leaf_signal(d, in[k]) : std::string("?");
  };
  if (type == "sum") {
    shape = "circle";
    std::string signs = yaml_value(cfg, "signs");
    if (signs.empty()) signs = std::string(d.block_inputs(b).size(), '+');
    std::string s;
    for (char c : signs) s += std::string(s.empty() ? "" : " ") + (c == '-' ? "\u2212" : "+");
    label = "\u03a3\n" + s;
    const std::string gains = yaml_value(cfg, "gains"), bias = yaml_value(cfg, "bias");
    std::string x = name;
    if (!gains.empty()) x += "\ngains " + gains;
    if (!bias.empty()) x += "\nbias " + bias;
    return ind + "b" + std::to_string(b) + " [id=" + dot_quote("block:" + blk.path()) + ", shape=circle, label=" +
           dot_quote(label) + ", xlabel=" + dot_quote(x) + ", tooltip=" + dot_quote(blk.path() + " (sum)") + "];\n";
  }
  if (type == "gain") {
    shape = "triangle";
    style = ", orientation=-90";
    label = "k = " + get(ps, "k");
  } else if (type == "product") {
    shape = "circle";
    label = "\u00d7";
  } else if (type == "limiter") {
    label = name + "\n_/\u203e limit\n[" + get(ps, "min") + ", " + get(ps, "max") + "]";
  } else if (type == "deadband") {
    label = name + "\n_/ /\u203e dead band\n\u00b1" + get(ps, "width");
  } else if (type == "hysteresis" || type == "quantizer_hysteresis") {
    label = name + "\n\u2290\u228f hysteresis";
    for (const auto& [k, v] : ps) label += "\n" + k + " = " + v;
  } else if (type == "lookup" || type == "schedule") {
    label = name + "\n\u2591 table (" + type + ")";
    const std::string pts = yaml_value(cfg, "points");
    if (!pts.empty()) label += "\n" + pts;
  } else if (type == "switch") {
    shape = "diamond";
    label = name + "\nif " + sig(0) + "\nthen " + sig(1) + "\nelse " + sig(2);
  } else if (type == "constant") {
    shape = "box";
    style = ", style=rounded";
    label = get(ps, "value");
    if (label == "?") label = name;  // value: a diagram parameter (resolved at load)
  } else if (type == "integrator") {
    label = name + "\nk / s";
    for (const auto& [k, v] : ps) label += "\n" + k + " = " + v;
  } else if (type == "transfer_function" || type == "convolution_first_order" || type == "convolution_second_order" ||
             type == "modlag") {
    if (const auto f = transfer_of(d, b, type)) {
      // num over den as a fraction (a Graphviz HTML label: the numerator cell ruled below),
      // then the parameters by name and value.
      std::string h = "<<table border=\"0\" cellborder=\"0\" cellspacing=\"0\" cellpadding=\"1\"><tr><td>" +
                      html_escape(name) + "</td></tr><tr><td border=\"1\" sides=\"b\">" + html_escape(poly_text(f->num)) +
                      "</td></tr><tr><td>" + html_escape(poly_text(f->den)) + "</td></tr>";
      for (const auto& [k, v] : ps) h += "<tr><td>" + html_escape(k + " = " + v) + "</td></tr>";
      h += "</table>>";
      return ind + "b" + std::to_string(b) + " [id=" + dot_quote("block:" + blk.path()) + ", shape=box, label=" + h +
             ", tooltip=" + dot_quote(blk.path() + " (" + type + ")") + "];\n";
    }
    label = name + "\n" + type + " (s)";
    for (const auto& [k, v] : ps) label += "\n" + k + " = " + v;
  } else if (type == "compare" || type == "logic") {
    shape = "box";
    style = ", style=rounded";
    label = name + "\n" + yaml_value(cfg, "op");
  } else {
    label = name + "\n" + type;
    for (const auto& [k, v] : ps) label += "\n" + k + " = " + v;
  }
  return ind + "b" + std::to_string(b) + " [id=" + dot_quote("block:" + blk.path()) + ", shape=" + shape + style +
         ", label=" + dot_quote(label) + ", tooltip=" + dot_quote(blk.path() + " (" + type + ")") + "];\n";
}

// Subsystem tree: prefix -> blocks directly inside it and child prefixes.
struct Cluster {
  std::vector<std::size_t> blocks;
  std::map<std::string, Cluster> children;
};

void emit(const Diagram& d, const Cluster& c, const std::string& prefix, int depth, std::string& out) {
  const std::string ind(static_cast<std::size_t>(2 * depth), ' ');
  for (const auto& [name, child] : c.children) {
    const std::string full = prefix.empty() ? name : prefix + "." + name;
    out += ind + "subgraph " + dot_quote("cluster_" + full) + " {\n";
    out += ind + "  id=" + dot_quote("subsystem:" + full) + ";\n  label=" + dot_quote(name) + ";\n";
    emit(d, child, full, depth + 1, out);
    out += ind + "}\n";
  }
  for (auto b : c.blocks) out += block_node(d, b, ind);
}

}  // namespace

std::string leaf_signal(const Diagram& d, std::uint32_t s) {
  const std::string& n = d.signals()[s].name;
  return n.size() > 2 && n.compare(n.size() - 2, 2, ".y") == 0 ? leaf(n.substr(0, n.size() - 2)) : leaf(n);
}

std::string diagram_to_dot(const Diagram& d) {
  Cluster root;
  for (std::size_t b = 0; b < d.blocks().size(); ++b) {
    const std::string& p = d.blocks()[b]->path();
    Cluster* c = &root;
    std::size_t start = 0;
    for (std::size_t dot = p.find('.'); dot != std::string::npos; dot = p.find('.', start)) {
      c = &c->children[p.substr(start, dot - start)];
      start = dot + 1;
    }
    c->blocks.push_back(b);
  }
  std::string out = "digraph " + dot_quote(d.name().empty() ? "diagram" : d.name()) + " {\n";
  out += "  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\", fontsize=10];\n";
  out += "  edge [fontname=\"Helvetica\", fontsize=8];\n";
  // The diagram's inputs (signals no block produces) as ports on the left.
  std::set<std::uint32_t> inputs;
  for (std::size_t b = 0; b < d.blocks().size(); ++b)
    for (auto s : d.block_inputs(b))
      if (d.signals()[s].producer < 0) inputs.insert(s);
  out += "  { rank=source;\n";
  for (auto s : inputs) {
    const auto& si = d.signals()[s];
    out += "    in" + std::to_string(s) + " [id=" + dot_quote("input:" + si.name) + ", shape=cds, style=filled, fillcolor=\"#e8f0ff\", label=" +
           dot_quote(si.name + (si.unit.empty() || si.unit == "-" ? "" : " [" + si.unit + "]")) + "];\n";
  }
  out += "  }\n";
  // Its outputs (exported names: a name without '.' that is not a block's own) on the right.
  std::vector<std::pair<std::string, std::uint32_t>> outputs;
  for (const auto& n : d.signal_names()) {
    if (n.find('.') != std::string::npos) continue;
    const auto s = d.find_signal(n);
    if (!s || d.signals()[*s].producer < 0) continue;
    if (d.blocks()[static_cast<std::size_t>(d.signals()[*s].producer)]->path() == n) continue;
    outputs.emplace_back(n, *s);
  }
  out += "  { rank=sink;\n";
  for (std::size_t i = 0; i < outputs.size(); ++i)
    out += "    out_" + std::to_string(i) + " [id=" + dot_quote("output:" + outputs[i].first) +
           ", shape=cds, style=filled, fillcolor=\"#fff0e0\", label=" + dot_quote(outputs[i].first) + "];\n";
  out += "  }\n";
  emit(d, root, "", 1, out);
  for (const auto& e : d.edges()) {
    out += "  b" + std::to_string(e.from) + " -> b" + std::to_string(e.to) + " [id=" +
           dot_quote("edge:" + d.signals()[e.signal].name + ":" + d.blocks()[e.to]->path()) +
           ", label=" + dot_quote(leaf_signal(d, e.signal)) + (e.feedthrough ? "" : ", style=dashed") + "];\n";
  }
  for (std::size_t b = 0; b < d.blocks().size(); ++b)
    for (auto s : d.block_inputs(b))
      if (d.signals()[s].producer < 0)
        out += "  in" + std::to_string(s) + " -> b" + std::to_string(b) + " [id=" +
               dot_quote("edge:" + d.signals()[s].name + ":" + d.blocks()[b]->path()) + "];\n";
  for (std::size_t i = 0; i < outputs.size(); ++i)
    out += "  b" + std::to_string(d.signals()[outputs[i].second].producer) + " -> out_" + std::to_string(i) + " [id=" +
           dot_quote("edge:" + outputs[i].first) + "];\n";
  return out + "}\n";
}

}  // namespace arfds
