#include "engine/kernel/yaml_cache.hpp"

#include <unordered_set>

#include "engine/kernel/error.hpp"
#include "engine/kernel/input_cache.hpp"

namespace arfds {

namespace {

// yaml-cpp 0.7 builds a document's nodes with its internal NodeBuilder, which a program
// cannot call, and a YAML::Node offers no way to set a node's mark. The decoder below does
// what NodeBuilder does (detail::memory_holder::create_node, set_mark, set_scalar, set_tag,
// set_type, set_style, push_back, insert: all public in yaml-cpp's headers), on the detail
// node of a YAML::Node it created, reached through the standard's rule that an explicit
// instantiation may name private members.
template <class Tag, typename Tag::type M>
struct Expose {
  friend typename Tag::type member(Tag) { return M; }
};
struct NodePtr {
  using type = YAML::detail::node* YAML::Node::*;
  friend type member(NodePtr);
};
struct NodeMemory {
  using type = YAML::detail::shared_memory_holder YAML::Node::*;
  friend type member(NodeMemory);
};
struct NodeValid {
  using type = bool YAML::Node::*;
  friend type member(NodeValid);
};
struct NodeInvalidKey {
  using type = std::string YAML::Node::*;
  friend type member(NodeInvalidKey);
};
template struct Expose<NodePtr, &YAML::Node::m_pNode>;
template struct Expose<NodeValid, &YAML::Node::m_isValid>;
template struct Expose<NodeInvalidKey, &YAML::Node::m_invalidKey>;
template struct Expose<NodeMemory, &YAML::Node::m_pMemory>;

// The kind names the payload layout; a change to it changes the version here.
constexpr std::string_view kKind = "yaml-tree/1/yaml-cpp-0.7";
// Trees stored by load_yaml_cached_checked: the same layout, only trees that passed the check.
constexpr std::string_view kCheckedKind = "yaml-tree-checked/1/yaml-cpp-0.7";
// Deeper documents are not cached (yaml-cpp itself refuses nesting past 2000 levels).
constexpr int kMaxDepth = 1000;

enum Tag : std::uint8_t { kEmpty = 0, kNull = 1, kScalar = 2, kSequence = 3, kMap = 4 };

bool encode(const YAML::Node& n, input_cache::Writer& w, std::unordered_set<const void*>& seen, int depth) {
  if (depth > kMaxDepth) return false;
  // An alias shares its anchor's node; a copy would not, so such documents stay uncached.
  if (!seen.insert(n.*member(NodePtr{})).second) return false;
  const YAML::Mark m = n.Mark();
  switch (n.Type()) {
    case YAML::NodeType::Null: w.u8(kNull); break;
    case YAML::NodeType::Scalar: w.u8(kScalar); break;
    case YAML::NodeType::Sequence: w.u8(kSequence); break;
    case YAML::NodeType::Map: w.u8(kMap); break;
    default: return false;
  }
  w.i32(m.pos);
  w.i32(m.line);
  w.i32(m.column);
  w.str(n.Tag());
  w.u8(static_cast<std::uint8_t>(n.Style()));
  if (n.IsScalar()) {
    w.str(n.Scalar());
  } else if (n.IsSequence()) {
    w.u64(n.size());
    for (const auto& c : n)
      if (!encode(c, w, seen, depth + 1)) return false;
  } else if (n.IsMap()) {
    w.u64(n.size());
    for (const auto& kv : n)
      if (!encode(kv.first, w, seen, depth + 1) || !encode(kv.second, w, seen, depth + 1)) return false;
  }
  return true;
}

// One node and its children, as NodeBuilder's Push / On... / Pop make them.
YAML::detail::node* decode(input_cache::Reader& r, const YAML::detail::shared_memory_holder& mem, int depth) {
  if (depth > kMaxDepth) return nullptr;
  const std::uint8_t type = r.u8();
  YAML::Mark mark;
  mark.pos = r.i32();
  mark.line = r.i32();
  mark.column = r.i32();
  const std::string tag = r.str();
  const std::uint8_t style = r.u8();
  if (r.failed() || type < kNull || type > kMap || style > YAML::EmitterStyle::Flow) return nullptr;
  YAML::detail::node& node = mem->create_node();
  node.set_mark(mark);
  switch (type) {
    case kNull:
      node.set_null();
      if (!tag.empty()) node.set_tag(tag);
      break;
    case kScalar:
      node.set_scalar(r.str());
      node.set_tag(tag);
      break;
    case kSequence:
    case kMap: {
      node.set_tag(tag);
      node.set_type(type == kSequence ? YAML::NodeType::Sequence : YAML::NodeType::Map);
      node.set_style(static_cast<YAML::EmitterStyle::value>(style));
      const std::uint64_t count = r.u64();
      // Each child takes at least 22 bytes: a count beyond the rest is damage.
      if (r.failed() || count > r.remaining() / 22) return nullptr;
      for (std::uint64_t i = 0; i < count; ++i) {
        YAML::detail::node* a = decode(r, mem, depth + 1);
        if (!a) return nullptr;
        if (type == kSequence) {
          node.push_back(*a, mem);
        } else {
          YAML::detail::node* b = decode(r, mem, depth + 1);
          if (!b) return nullptr;
          node.insert(*a, *b, mem);
        }
      }
      break;
    }
  }
  return r.failed() ? nullptr : &node;
}

}  // namespace

bool encode_yaml_tree(const YAML::Node& doc, std::string& payload) {
  input_cache::Writer w;
  if (!(doc.*member(NodePtr{}))) {  // an empty document: YAML::Load gives Node()
    w.u8(kEmpty);
  } else {
    std::unordered_set<const void*> seen;
    if (!encode(doc, w, seen, 0)) return false;
  }
  payload = w.bytes();
  return true;
}

std::optional<YAML::Node> decode_yaml_tree(const std::string& payload) {
  if (payload.size() == 1 && payload[0] == static_cast<char>(kEmpty)) return YAML::Node();
  input_cache::Reader r(payload);
  YAML::Node holder(YAML::NodeType::Null);  // owns the memory the document's nodes live in
  const YAML::detail::shared_memory_holder mem = holder.*member(NodeMemory{});
  YAML::detail::node* root = decode(r, mem, 0);
  if (!root || !r.done()) return std::nullopt;
  holder.*member(NodePtr{}) = root;  // the document: the root node, in the holder's memory
  return holder;
}

YAML::Node load_yaml_cached(const std::string& text) {
  if (auto payload = input_cache::find(kKind, text))
    if (auto doc = decode_yaml_tree(*payload)) return *doc;
  YAML::Node doc = YAML::Load(text);
  if (!input_cache::directory().empty()) {
    std::string payload;
    if (encode_yaml_tree(doc, payload)) input_cache::store(kKind, text, payload);
  }
  return doc;
}

YAML::Node load_yaml_cached_checked(const std::string& text, const std::function<void(const YAML::Node&)>& check) {
  if (auto payload = input_cache::find(kCheckedKind, text))
    if (auto doc = decode_yaml_tree(*payload)) return *doc;
  YAML::Node doc = YAML::Load(text);
  check(doc);  // throws: nothing stored
  if (!input_cache::directory().empty()) {
    std::string payload;
    if (encode_yaml_tree(doc, payload)) input_cache::store(kCheckedKind, text, payload);
  }
  return doc;
}

YAML::Node yaml_child(const YAML::Node& map, const std::string& key) {
  const YAML::detail::node* n = map.*member(NodePtr{});
  if (!n || !map.IsMap()) return map[key];
  for (auto it = n->begin(); it != n->end(); ++it) {
    const YAML::detail::node* k = it->first;
    if (k && k->is_defined() && k->type() == YAML::NodeType::Scalar && k->scalar() == key) {
      // What operator[] returns for it, Node(value, map's memory), without its second search
      // (which makes a Node, and so a reference count, for every key it compares).
      YAML::Node found;
      // (operator[] const hands out the same non-const node: a Node holds no other kind)
      found.*member(NodePtr{}) = const_cast<YAML::detail::node*>(it->second);
      found.*member(NodeMemory{}) = map.*member(NodeMemory{});
      return found;
    }
  }
  // What operator[] returns for a missing key, Node(ZombieNode, key), without the stream.
  YAML::Node zombie;
  zombie.*member(NodeValid{}) = false;
  zombie.*member(NodeInvalidKey{}) = key;
  return zombie;
}

YAML::Node load_yaml_file_cached(const std::string& file) {
  std::string text;
  // Regular files only (a FIFO or device is refused), at most kMaxInputFileBytes: the vehicle
  // and guidance files come here straight from a block's parameter, with no check before.
  std::uint64_t size = 0;
  if (!input_cache::read_whole_file(file, text, kMaxInputFileBytes, &size)) {
    if (size > kMaxInputFileBytes)
      throw LoadError({file, 0, 0}, "",
                      "YAML file is " + std::to_string(size) + " bytes; the limit is " + std::to_string(kMaxInputFileBytes));
    throw YAML::BadFile(file);
  }
  return load_yaml_cached(std::move(text));
}

}  // namespace arfds
