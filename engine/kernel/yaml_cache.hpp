// YAML documents through the input cache (engine/kernel/input_cache.hpp): the same tree
// YAML::Load would build (types, tags, styles, scalars, and each node's mark, so errors
// still point at the file's line and column), rebuilt from the cache without parsing.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <string>

namespace arfds {

// YAML::Load(text): throws what it throws. A document parsed before (same bytes) comes from
// the cache; one parsed now is stored in it.
YAML::Node load_yaml_cached(const std::string& text);

// load_yaml_cached with `check` (a function of the tree alone, throwing on what it refuses)
// run on a tree parsed now, before it is stored: only trees that passed it are stored, under
// their own kind, so a tree from the cache passed it when its bytes were stored and is not
// checked again.
YAML::Node load_yaml_cached_checked(const std::string& text, const std::function<void(const YAML::Node&)>& check);

// map[key] (const), the same node for a key that is there and the same invalid "zombie" node
// (false, naming the key) for one that is not. yaml-cpp formats a missing key through a
// std::stringstream to make that node, a tenth of a model's load; this looks among the
// map's keys first and makes it directly. Not a map: map[key].
YAML::Node yaml_child(const YAML::Node& map, const std::string& key);

// YAML::LoadFile(file) through the cache: throws YAML::BadFile when the file cannot be read.
YAML::Node load_yaml_file_cached(const std::string& file);

// The tree `doc` as the cache stores it (false: a document the cache does not hold, one
// with aliases or nested too deep), and back (nullopt: a payload that is not whole).
bool encode_yaml_tree(const YAML::Node& doc, std::string& payload);
std::optional<YAML::Node> decode_yaml_tree(const std::string& payload);

}  // namespace arfds
