#include "models/physics/aero_yaml.hpp"

#include "engine/kernel/error.hpp"
#include "engine/kernel/yaml_cache.hpp"

namespace arfds::aero_yaml {

void fail(const YamlNode& where, const std::string& file, const std::string& msg) {
  SourceLocation loc{file, 0, 0};
  if (where.IsDefined() && where.Mark().line >= 0) {
    loc.line = where.Mark().line + 1;
    loc.column = where.Mark().column + 1;
  }
  throw LoadError(loc, "", msg);
}

YamlNode section(const YamlNode& parent, const std::string& key, const std::string& file) {
  YamlNode n = parent[key];
  if (!n) fail(parent, file, "missing section '" + key + "'");
  if (!n.IsMap()) fail(n, file, "'" + key + "' must be a map");
  return n;
}

double quantity(const YamlNode& parent, const std::string& key, const std::string& unit,
                const std::string& file) {
  YamlNode n = parent[key];
  if (!n) fail(parent, file, "missing value '" + key + "' [" + unit + "]");
  if (!n.IsMap() || !n["value"] || !n["unit"])
    fail(n, file, "'" + key + "' must be written {value: <number>, unit: " + unit + "}");
  const std::string u = n["unit"].as<std::string>();
  if (u != unit)
    fail(n["unit"], file, "'" + key + "' has unit '" + u + "', expected '" + unit + "'");
  try {
    return n["value"].as<double>();
  } catch (const YAML::Exception&) {
    fail(n["value"], file, "'" + key + "' value is not a number");
  }
}

std::vector<double> numbers(const YamlNode& parent, const std::string& key,
                            const std::string& file) {
  YamlNode n = parent[key];
  if (!n || !n.IsSequence()) fail(n ? n : parent, file, "'" + key + "' must be a list of numbers");
  std::vector<double> v;
  for (const auto& e : n) {
    try {
      v.push_back(e.as<double>());
    } catch (const YAML::Exception&) {
      fail(e, file, "'" + key + "' has an entry that is not a number");
    }
  }
  return v;
}

YamlNode load_file(const std::string& file) {
  try {
    return load_yaml_file_cached(file);
  } catch (const YAML::BadFile&) {
    throw LoadError(SourceLocation{file, 0, 0}, "", "cannot open vehicle file");
  } catch (const YAML::ParserException& e) {
    throw LoadError(SourceLocation{file, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
}

}  // namespace arfds::aero_yaml
