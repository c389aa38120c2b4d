// Small helpers for reading YAML scalars strictly.
#pragma once

#include "engine/kernel/yaml_tree.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

namespace arfds {

// A scalar that is a number (or true/false, read as 1/0); nullopt otherwise.
inline std::optional<double> scalar_number(const YamlNode& n) {
  if (!n || !n.IsScalar()) return std::nullopt;
  const std::string& s = n.Scalar();
  if (s == "true" || s == "True" || s == "TRUE") return 1.0;
  if (s == "false" || s == "False" || s == "FALSE") return 0.0;
  if (s.empty()) return std::nullopt;
  const char* b = s.c_str();
  char* e = nullptr;
  errno = 0;
  const double v = std::strtod(b, &e);
  if (e == b || *e != '\0' || errno == ERANGE) return std::nullopt;
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

inline std::string node_kind(const YamlNode& n) {
  if (!n) return "nothing";
  if (n.IsScalar()) return "a scalar";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "null";
}

// A valid identifier for a block, port, subsystem or parameter: letters,
// digits, underscores; not starting with a digit.
inline bool is_identifier(const std::string& s) {
  if (s.empty() || s.size() > 128) return false;
  if (std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace arfds
