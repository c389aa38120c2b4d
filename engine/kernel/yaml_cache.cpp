#include "engine/kernel/yaml_cache.hpp"

#include "engine/kernel/error.hpp"
#include "engine/kernel/input_cache.hpp"

namespace arfds {

namespace {
// The kind names the payload layout (yaml_tree.cpp's encode_yaml_doc); a change to it
// changes the version here.
constexpr std::string_view kKind = "yaml-doc/1";
// Trees stored by load_yaml_cached_checked: the same layout, only trees that passed the check.
constexpr std::string_view kCheckedKind = "yaml-doc-checked/1";
}  // namespace

YamlNode load_yaml_cached(const std::string& text) {
  if (auto payload = input_cache::find(kKind, text))
    if (auto doc = decode_yaml_doc(*payload)) return *doc;
  YamlNode doc = parse_yaml(text);
  if (!input_cache::directory().empty()) input_cache::store(kKind, text, encode_yaml_doc(doc));
  return doc;
}

YamlNode load_yaml_cached_checked(const std::string& text, const std::function<void(const YamlNode&)>& check) {
  if (auto payload = input_cache::find(kCheckedKind, text))
    if (auto doc = decode_yaml_doc(*payload)) return *doc;
  YamlNode doc = parse_yaml(text);
  check(doc);  // throws: nothing stored
  if (!input_cache::directory().empty()) input_cache::store(kCheckedKind, text, encode_yaml_doc(doc));
  return doc;
}

YamlNode load_yaml_file_cached(const std::string& file) {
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
