#include "engine/scenario_dot.hpp"

#include <map>
#include <vector>

namespace arfds {

namespace {

std::string dot_quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o.push_back('\\');
    o.push_back(c == '\n' ? ' ' : c);
  }
  return o + "\"";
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
    out += ind + "  label=" + dot_quote(name) + ";\n";
    emit(d, child, full, depth + 1, out);
    out += ind + "}\n";
  }
  for (auto b : c.blocks) {
    const auto& blk = *d.blocks()[b];
    const auto dot = blk.path().rfind('.');
    const std::string leaf = dot == std::string::npos ? blk.path() : blk.path().substr(dot + 1);
    out += ind + "b" + std::to_string(b) + " [label=" + dot_quote(leaf + "\n" + blk.type()) +
           ", tooltip=" + dot_quote(blk.path()) + "];\n";
  }
}

}  // namespace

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
  emit(d, root, "", 1, out);
  for (const auto& e : d.edges()) {
    out += "  b" + std::to_string(e.from) + " -> b" + std::to_string(e.to) +
           " [label=" + dot_quote(d.signals()[e.signal].name) + (e.feedthrough ? "" : ", style=dashed") + "];\n";
  }
  return out + "}\n";
}

}  // namespace arfds
