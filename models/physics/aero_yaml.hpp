// Reading the vehicle file (models/orbiter/data/vehicle.yaml): values are written
// `KEY: {value: 182986.0, unit: lb}` and every problem is a LoadError naming the
// file, line and what is wrong. Load time only; nothing here runs per step.
#pragma once

#include "engine/kernel/yaml_tree.hpp"

#include <string>
#include <vector>

namespace arfds::aero_yaml {

// Throws LoadError at `where` (its line and column) in `file`.
[[noreturn]] void fail(const YamlNode& where, const std::string& file, const std::string& msg);

// The map `parent[key]`; fails when absent or not a map.
YamlNode section(const YamlNode& parent, const std::string& key, const std::string& file);

// `parent[key]` written {value: x, unit: u}; fails when absent, not a number, or
// when its unit is not `unit` (so a file in other units cannot be read silently).
double quantity(const YamlNode& parent, const std::string& key, const std::string& unit,
                const std::string& file);

// A list of numbers `parent[key]`; fails when absent or not numbers.
std::vector<double> numbers(const YamlNode& parent, const std::string& key,
                            const std::string& file);

// Loads a whole YAML file, turning a parse error into a LoadError with its line.
YamlNode load_file(const std::string& file);

}  // namespace arfds::aero_yaml
