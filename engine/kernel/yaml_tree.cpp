#include "engine/kernel/yaml_tree.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>
#include <unordered_map>

#include "engine/kernel/input_cache.hpp"

namespace arfds {

static_assert(sizeof(YamlDoc::Item) == 32 && std::has_unique_object_representations_v<YamlDoc::Item>,
              "the cache stores Items as bytes: no padding");

namespace {

// How many entries of `kids` an item owns: its elements, or two per key/value pair.
std::uint64_t child_slots(const YamlDoc::Item& it) {
  if (it.type == YAML::NodeType::Map) return 2 * std::uint64_t{it.count};
  return it.type == YAML::NodeType::Sequence ? it.count : 0;
}

// The value of a map's first scalar key that `matches`, or undefined().
template <class Matches>
YamlNode find_value(const std::shared_ptr<const YamlDoc>& d, const YamlDoc::Item& map, Matches matches) {
  const std::uint32_t* kv = d->kids.data() + map.first;
  for (std::uint32_t i = 0; i < map.count; ++i) {
    const YamlDoc::Item& k = d->items[kv[2 * i]];
    if (k.type == YAML::NodeType::Scalar && matches(d->strings[k.scalar])) return YamlNode(d, kv[2 * i + 1]);
  }
  return YamlNode::undefined();
}

// Visits every node reachable from `root` once, children before parents, with an explicit
// stack (a payload is not trusted to be shallow); false, before visiting everything, when a
// node is its own descendant.
template <class Visit>
bool post_order(const YamlDoc& d, std::uint32_t root, Visit visit) {
  std::vector<std::uint8_t> state(d.items.size(), 0);  // 0 unseen, 1 on the path, 2 done
  std::vector<std::pair<std::uint32_t, std::uint64_t>> stack{{root, 0}};  // (item, next slot)
  state[root] = 1;
  while (!stack.empty()) {
    auto& [node, next] = stack.back();
    const YamlDoc::Item& it = d.items[node];
    if (next < child_slots(it)) {
      const std::uint32_t kid = d.kids[it.first + next++];
      if (state[kid] == 1) return false;
      if (state[kid] == 0) {
        state[kid] = 1;
        stack.emplace_back(kid, 0);
      }
      continue;
    }
    state[node] = 2;
    visit(node);
    stack.pop_back();
  }
  return true;
}

}  // namespace

const std::string& YamlNode::empty() {
  static const std::string e;
  return e;
}

YamlNode YamlNode::scalar(std::string text) {
  auto d = std::make_shared<YamlDoc>();
  d->strings = {std::string(), std::move(text)};
  YamlDoc::Item it;
  it.type = YAML::NodeType::Scalar;
  it.scalar = 1;
  d->items.push_back(it);
  return YamlNode(std::move(d), 0);
}

YAML::Mark YamlNode::Mark() const {
  if (undefined_) return YAML::Mark();  // a node yaml-cpp made: its mark is 0, 0, 0
  if (!doc_) return YAML::Mark::null_mark();
  YAML::Mark m;
  m.pos = item().pos;
  m.line = item().line;
  m.column = item().column;
  return m;
}

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!doc_) return undefined();
  const YamlDoc::Item& it = item();
  if (it.type == YAML::NodeType::Scalar) throw YAML::BadSubscript(Mark(), key);
  if (it.type != YAML::NodeType::Map) return undefined();
  return find_value(doc_, it, [&](const std::string& k) { return k == key; });
}

YamlNode YamlNode::operator[](std::size_t index) const {
  if (!doc_) return undefined();
  const YamlDoc::Item& it = item();
  if (it.type == YAML::NodeType::Scalar) throw YAML::BadSubscript(Mark(), index);
  if (it.type == YAML::NodeType::Sequence) {
    if (index < it.count) return YamlNode(doc_, doc_->kids[it.first + index]);
  } else if (it.type == YAML::NodeType::Map) {
    // yaml-cpp compares each key converted to the index's type.
    return find_value(doc_, it, [&](const std::string& k) {
      std::size_t v = 0;
      return YAML::convert<std::size_t>::decode(YAML::Node(k), v) && v == index;
    });
  }
  return undefined();
}

YamlNode YamlNode::operator[](int index) const {
  if (index < 0) {
    if (doc_ && item().type == YAML::NodeType::Scalar) throw YAML::BadSubscript(Mark(), index);
    return undefined();
  }
  return (*this)[static_cast<std::size_t>(index)];
}

template <>
std::string YamlNode::as<std::string>() const {
  if (!doc_ || !IsScalar()) throw YAML::TypedBadConversion<std::string>(Mark());
  return Scalar();
}

template <>
double YamlNode::as<double>() const {
  if (!doc_ || !IsScalar()) throw YAML::TypedBadConversion<double>(Mark());
  double v = 0.0;
  // yaml-cpp's own conversion (a stream, then .inf/.nan spellings), on the same text.
  if (!YAML::convert<double>::decode(YAML::Node(Scalar()), v)) throw YAML::TypedBadConversion<double>(Mark());
  return v;
}

template <>
std::vector<double> YamlNode::as<std::vector<double>>() const {
  if (!doc_ || !IsSequence()) throw YAML::TypedBadConversion<std::vector<double>>(Mark());
  std::vector<double> v;
  v.reserve(size());
  for (const auto& e : *this) v.push_back(e.as<double>());
  return v;
}

// A scalar, a null and an undefined node have no children: begin() == end().
YamlNode::const_iterator YamlNode::begin() const {
  if (!doc_ || child_slots(item()) == 0) return {};
  return const_iterator(doc_, index_, 0);
}

YamlNode::const_iterator YamlNode::end() const {
  if (!doc_ || child_slots(item()) == 0) return {};
  return const_iterator(doc_, index_, item().count);
}

YamlEntry YamlNode::const_iterator::operator*() const {
  const YamlDoc::Item& it = doc_->items[node_];
  if (it.type == YAML::NodeType::Sequence) return YamlEntry(YamlNode(doc_, doc_->kids[it.first + at_]));
  return YamlEntry(YamlNode(doc_, doc_->kids[it.first + 2 * at_]), YamlNode(doc_, doc_->kids[it.first + 2 * at_ + 1]));
}

namespace {

// yaml-cpp's detail node behind a Node, reached through the standard's rule that an explicit
// instantiation may name private members: the identity that tells an alias from a copy.
template <class Tag, typename Tag::type M>
struct Expose {
  friend typename Tag::type member(Tag) { return M; }
};
struct NodePtr {
  using type = YAML::detail::node* YAML::Node::*;
  friend type member(NodePtr);
};
template struct Expose<NodePtr, &YAML::Node::m_pNode>;

class Copier {
 public:
  explicit Copier(YamlDoc& d) : d_(d) { d_.strings.emplace_back(); }

  // The node's index; a node met before (an alias) keeps its first index, so the copy shares
  // what yaml-cpp's tree shares. An alias inside its own anchor (`&a [*a]`) made yaml-cpp's
  // tree a cycle, which every walk over it followed until the stack ran out: refused here.
  std::uint32_t copy(const YAML::Node& n) {
    const void* id = n.*member(NodePtr{});
    if (auto f = seen_.find(id); f != seen_.end()) {
      if (on_path_[f->second]) throw YAML::ParserException(n.Mark(), "an alias inside the node its anchor names (a cycle)");
      return f->second;
    }
    const auto at = static_cast<std::uint32_t>(d_.items.size());
    seen_.emplace(id, at);
    on_path_.push_back(1);
    YamlDoc::Item item;
    item.type = static_cast<std::uint8_t>(n.Type());
    item.style = static_cast<std::uint8_t>(n.Style());
    const YAML::Mark m = n.Mark();
    item.pos = m.pos;
    item.line = m.line;
    item.column = m.column;
    item.tag = tag(n.Tag());
    if (!n.Scalar().empty()) {
      item.scalar = static_cast<std::uint32_t>(d_.strings.size());
      d_.strings.push_back(n.Scalar());
    }
    d_.items.push_back(item);
    std::vector<std::uint32_t> kids;
    if (n.IsSequence()) {
      for (const auto& c : n) kids.push_back(copy(c));
      d_.items[at].count = static_cast<std::uint32_t>(kids.size());
    } else if (n.IsMap()) {
      for (const auto& kv : n) {
        kids.push_back(copy(kv.first));
        kids.push_back(copy(kv.second));
      }
      d_.items[at].count = static_cast<std::uint32_t>(kids.size() / 2);
    }
    d_.items[at].first = static_cast<std::uint32_t>(d_.kids.size());
    d_.kids.insert(d_.kids.end(), kids.begin(), kids.end());
    on_path_[at] = 0;
    return at;
  }

 private:
  std::uint32_t tag(const std::string& t) {
    if (t.empty()) return 0;
    auto [it, added] = tags_.emplace(t, static_cast<std::uint32_t>(d_.strings.size()));
    if (added) d_.strings.push_back(t);
    return it->second;
  }
  YamlDoc& d_;
  std::unordered_map<const void*, std::uint32_t> seen_;
  std::vector<char> on_path_;  // by item: still being copied (an ancestor of the node now)
  std::unordered_map<std::string, std::uint32_t> tags_;
};

}  // namespace

YamlNode copy_yaml_tree(const YAML::Node& root) {
  if (!(root.*member(NodePtr{}))) return YamlNode();  // YAML::Load of an empty document: Node()
  auto doc = std::make_shared<YamlDoc>();
  Copier(*doc).copy(root);
  return YamlNode(std::move(doc), 0);
}

YamlNode parse_yaml(const std::string& text) { return copy_yaml_tree(YAML::Load(text)); }

std::uint64_t expanded_node_count(const YamlNode& root, std::uint64_t cap) {
  const YamlDoc* d = root.doc();
  if (!d) return root.IsDefined() ? 1 : 0;
  // Each node's expanded size once, children before parents, saturating past the cap. (A
  // document has no cycle, parse_yaml and decode_yaml_doc see to it; one counts as over.)
  std::vector<std::uint64_t> size(d->items.size(), 0);
  const bool whole = post_order(*d, root.index(), [&](std::uint32_t node) {
    const YamlDoc::Item& it = d->items[node];
    std::uint64_t n = 1;
    for (std::uint64_t k = 0; k < child_slots(it) && n <= cap; ++k) n += size[d->kids[it.first + k]];
    size[node] = std::min(n, cap + 1);
  });
  return whole ? size[root.index()] : cap + 1;
}

std::string encode_yaml_doc(const YamlNode& root) {
  input_cache::Writer w;
  const YamlDoc* d = root.doc();
  if (!d || root.index() != 0) {  // an empty document (a node within one is never stored)
    w.u64(0);
    return w.bytes();
  }
  w.u64(d->items.size());
  w.raw(d->items.data(), d->items.size() * sizeof(YamlDoc::Item));
  w.u64(d->kids.size());
  w.raw(d->kids.data(), d->kids.size() * sizeof(std::uint32_t));
  w.u64(d->strings.size());
  for (const auto& s : d->strings) w.str(s);
  return w.bytes();
}

std::optional<YamlNode> decode_yaml_doc(const std::string& payload) {
  input_cache::Reader r(payload);
  const std::uint64_t n_items = r.u64();
  if (r.failed()) return std::nullopt;
  if (n_items == 0) return r.done() ? std::optional<YamlNode>(YamlNode()) : std::nullopt;
  auto d = std::make_shared<YamlDoc>();
  if (n_items > r.remaining() / sizeof(YamlDoc::Item)) return std::nullopt;
  d->items.resize(n_items);
  r.get(d->items.data(), n_items * sizeof(YamlDoc::Item));
  const std::uint64_t n_kids = r.u64();
  if (r.failed() || n_kids > r.remaining() / sizeof(std::uint32_t)) return std::nullopt;
  d->kids.resize(n_kids);
  r.get(d->kids.data(), n_kids * sizeof(std::uint32_t));
  const std::uint64_t n_strings = r.u64();
  if (r.failed() || n_strings == 0 || n_strings > r.remaining() / sizeof(std::uint64_t)) return std::nullopt;
  d->strings.reserve(n_strings);
  for (std::uint64_t i = 0; i < n_strings && !r.failed(); ++i) d->strings.push_back(r.str());
  if (!r.done() || !d->strings[0].empty()) return std::nullopt;
  // Every index inside its array: a payload that is not one this program wrote is refused.
  for (const auto& it : d->items) {
    if (it.type < YAML::NodeType::Null || it.type > YAML::NodeType::Map || it.style > YAML::EmitterStyle::Flow)
      return std::nullopt;
    if (it.tag >= n_strings || it.scalar >= n_strings) return std::nullopt;
    if ((child_slots(it) == 0 && it.count != 0) || it.first > n_kids || child_slots(it) > n_kids - it.first)
      return std::nullopt;
  }
  for (std::uint32_t k : d->kids)
    if (k >= n_items) return std::nullopt;
  // A cycle among the nodes the root reaches (parse_yaml never makes one; others are never read).
  if (!post_order(*d, 0, [](std::uint32_t) {})) return std::nullopt;
  return YamlNode(std::move(d), 0);
}

}  // namespace arfds
