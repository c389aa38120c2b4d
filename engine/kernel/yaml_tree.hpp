// A parsed YAML document as the loaders read it: yaml-cpp's parser, its tree copied once into
// flat arrays. A yaml-cpp tree costs about seven allocations a node (node, node_ref,
// node_data, their reference counts, the memory holder's set), rebuilt and freed at every
// load; this one is three vectors, and the input cache stores and reads them back whole
// (engine/kernel/yaml_cache.hpp).
//
// YamlNode answers as a const YAML::Node does, so the loaders read it as they read yaml-cpp:
// the same types, tags, styles, scalars and marks (file:line of errors), aliases shared as
// yaml-cpp shares them, map lookups finding the first scalar key equal to the one asked, a
// subscript of a scalar YAML::BadSubscript, a failed as<T> YAML::TypedBadConversion<T>.
// A missing key or index gives an undefined node (false, of type Undefined, scalar ""), as
// a non-const YAML::Node's operator[] does; yaml-cpp's const one gives a "zombie" that throws
// YAML::InvalidNode when read, which no loader here relies on (each tests the node first).
// Read-only: nothing writes to a document once parsed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace arfds {

struct YamlDoc {
  struct Item {
    std::uint8_t type = 0;   // YAML::NodeType::value
    std::uint8_t style = 0;  // YAML::EmitterStyle::value
    std::uint16_t zero = 0;  // (no padding: the cache stores Items as bytes)
    std::int32_t pos = 0, line = 0, column = 0;
    std::uint32_t tag = 0, scalar = 0;  // into strings
    std::uint32_t first = 0, count = 0;  // into kids: count elements, or count key/value pairs
  };
  std::vector<Item> items;           // items[0] is the root
  std::vector<std::string> strings;  // strings[0] is ""
  std::vector<std::uint32_t> kids;
};

class YamlEntry;

class YamlNode {
 public:
  YamlNode() = default;  // as YAML::Node(): defined, null
  YamlNode(std::shared_ptr<const YamlDoc> doc, std::uint32_t index) : doc_(std::move(doc)), index_(index) {}
  // As YAML::Node(text): a scalar of no document (no tag, mark 0, 0, 0).
  static YamlNode scalar(std::string text);
  // As YAML::Node(YAML::NodeType::Undefined): not defined, of type Undefined.
  static YamlNode undefined() {
    YamlNode n;
    n.undefined_ = true;
    return n;
  }

  bool IsDefined() const { return !undefined_; }
  explicit operator bool() const { return IsDefined(); }
  bool operator!() const { return !IsDefined(); }
  YAML::NodeType::value Type() const {
    if (undefined_) return YAML::NodeType::Undefined;
    return doc_ ? static_cast<YAML::NodeType::value>(item().type) : YAML::NodeType::Null;
  }
  bool IsNull() const { return Type() == YAML::NodeType::Null; }
  bool IsScalar() const { return Type() == YAML::NodeType::Scalar; }
  bool IsSequence() const { return Type() == YAML::NodeType::Sequence; }
  bool IsMap() const { return Type() == YAML::NodeType::Map; }
  YAML::EmitterStyle::value Style() const {
    return doc_ ? static_cast<YAML::EmitterStyle::value>(item().style) : YAML::EmitterStyle::Default;
  }
  const std::string& Scalar() const {
    return doc_ ? doc_->strings[item().scalar] : empty();
  }
  const std::string& Tag() const {
    return doc_ ? doc_->strings[item().tag] : empty();
  }
  YAML::Mark Mark() const;
  std::size_t size() const {
    return doc_ && (IsSequence() || IsMap()) ? item().count : 0;
  }

  // map[key]: the value of the first scalar key equal to `key`; undefined() when none.
  YamlNode operator[](const std::string& key) const;
  YamlNode operator[](const char* key) const { return (*this)[std::string(key)]; }
  // seq[i]: the element; undefined() past the end (a map: the value of key i).
  YamlNode operator[](std::size_t index) const;
  YamlNode operator[](int index) const;

  // std::string, double and std::vector<double>, converted as yaml-cpp's as<T> converts them.
  template <class T>
  T as() const;

  class const_iterator;
  const_iterator begin() const;
  const_iterator end() const;

  // The same node of the same document (yaml-cpp's Node::is).
  bool is(const YamlNode& o) const { return doc_ && doc_ == o.doc_ && index_ == o.index_; }
  const YamlDoc* doc() const { return doc_.get(); }
  std::uint32_t index() const { return index_; }

 private:
  const YamlDoc::Item& item() const { return doc_->items[index_]; }
  static const std::string& empty();

  std::shared_ptr<const YamlDoc> doc_;  // null: YamlNode(), a defined null (or undefined())
  std::uint32_t index_ = 0;
  bool undefined_ = false;
};

// What iterating yields, as yaml-cpp's iterator_value: the element itself in a sequence,
// `first` and `second` in a map; the parts that do not apply are undefined.
class YamlEntry : public YamlNode {
 public:
  explicit YamlEntry(YamlNode element)
      : YamlNode(std::move(element)), first(YamlNode::undefined()), second(YamlNode::undefined()) {}
  YamlEntry(YamlNode key, YamlNode value)
      : YamlNode(YamlNode::undefined()), first(std::move(key)), second(std::move(value)) {}
  YamlNode first, second;
};

class YamlNode::const_iterator {
 public:
  using value_type = YamlEntry;
  using difference_type = std::ptrdiff_t;
  using iterator_category = std::forward_iterator_tag;
  using pointer = void;
  using reference = YamlEntry;
  struct Arrow {
    YamlEntry e;
    const YamlEntry* operator->() const { return &e; }
  };

  const_iterator() = default;
  // Over the node's children from child `at`; holds the document, as yaml-cpp's iterators do.
  const_iterator(std::shared_ptr<const YamlDoc> doc, std::uint32_t node, std::uint32_t at)
      : doc_(std::move(doc)), node_(node), at_(at) {}
  YamlEntry operator*() const;
  Arrow operator->() const { return Arrow{**this}; }
  const_iterator& operator++() {
    ++at_;
    return *this;
  }
  const_iterator operator++(int) {
    const_iterator t = *this;
    ++at_;
    return t;
  }
  bool operator==(const const_iterator& o) const { return at_ == o.at_; }  // of one node
  bool operator!=(const const_iterator& o) const { return at_ != o.at_; }

 private:
  std::shared_ptr<const YamlDoc> doc_;
  std::uint32_t node_ = 0, at_ = 0;
};

template <>
std::string YamlNode::as<std::string>() const;
template <>
double YamlNode::as<double>() const;
template <>
std::vector<double> YamlNode::as<std::vector<double>>() const;

// YAML::Load(text), copied into a YamlDoc: throws what YAML::Load throws, and
// YAML::ParserException for an alias inside the node its anchor names (a cycle).
YamlNode parse_yaml(const std::string& text);
// A yaml-cpp tree copied (parse_yaml's second half), with the same refusal.
YamlNode copy_yaml_tree(const YAML::Node& root);

// Nodes the document has with every alias expanded (aliases share nodes, so a short file can
// stand for a huge tree: "billion laughs"), counted without expanding, up to `cap` + 1.
std::uint64_t expanded_node_count(const YamlNode& root, std::uint64_t cap);
// The bound the loaders keep to.
constexpr std::uint64_t kMaxYamlExpandedNodes = 5'000'000;

// The document as the input cache stores it, and back (nullopt: a payload that is not whole,
// whose indices leave its arrays, or whose root reaches a cycle).
std::string encode_yaml_doc(const YamlNode& root);
std::optional<YamlNode> decode_yaml_doc(const std::string& payload);

}  // namespace arfds
