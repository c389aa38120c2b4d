// YAML documents through the input cache (engine/kernel/input_cache.hpp): the same tree
// parse_yaml would build (types, tags, styles, scalars, and each node's mark, so errors
// still point at the file's line and column), read back from the cache without parsing.
#pragma once

#include <functional>
#include <string>

#include "engine/kernel/yaml_tree.hpp"

namespace arfds {

// parse_yaml(text): throws what YAML::Load throws. A document parsed before (same bytes)
// comes from the cache; one parsed now is stored in it.
YamlNode load_yaml_cached(const std::string& text);

// load_yaml_cached with `check` (a function of the tree alone, throwing on what it refuses)
// run on a tree parsed now, before it is stored: only trees that passed it are stored, under
// their own kind, so a tree from the cache passed it when its bytes were stored and is not
// checked again.
YamlNode load_yaml_cached_checked(const std::string& text, const std::function<void(const YamlNode&)>& check);

// YAML::LoadFile(file) through the cache: throws YAML::BadFile when the file cannot be read.
YamlNode load_yaml_file_cached(const std::string& file);

}  // namespace arfds
