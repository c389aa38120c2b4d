// A block parameter's declaration: name, unit, meaning, type and default, stated once per
// block in its registration (ARFDS_REGISTER_BLOCK, engine/kernel/registry.hpp). BlockSetup reads a
// parameter only by name and takes the rest from here; `arfds blocks`, `arfds params` and
// `arfds schema` print the same facts.
//
//   pd::run("k", "-", "gain")                 a run parameter (number or run-parameter name), required
//   pd::run("initial", "deg", "value at t0", 0.0)                          ... with a default
//   pd::run_from("S", "ft^2", "reference area", "vehicle file")  default the block finds at load
//   pd::real / pd::integer / pd::boolean / pd::text / pd::path / pd::reals   load-time constants
//   pd::structured("points", "[[x, y], ...]")   YAML the block reads itself (BlockSetup::structured)
//   pd::text("op", "lt|le|...").one_of({"lt", "le"})       text restricted to these values
//   pd::reals("gains", "-", "one per input").computed_default("all 1")   block-computed default
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace arfds {

enum class ParamType { Real, Integer, Boolean, Text, RealList, Structured };

using ParamValue = std::variant<double, long long, bool, std::string, std::vector<double>>;

struct ParamDoc {
  std::string name, unit, meaning;
  ParamType type = ParamType::Real;
  // A run parameter: YAML gives a number or the name of a declared run parameter, and a
  // scenario can set it by name (BlockSetup::param). Otherwise a load-time constant.
  bool run_parameter = false;
  std::optional<ParamValue> default_value;  // none: required, unless default_from is set
  std::string default_from;  // the block computes the default at load (e.g. "vehicle file")
  std::vector<std::string> choices;  // Text: the values it takes (empty: any text)

  bool required() const { return !default_value && default_from.empty(); }
  // "required", the default as `arfds blocks` prints it, or default_from.
  std::string default_text() const;
  // "real", "integer", "boolean", "text", "list of reals", "structured" (+ ", run parameter").
  std::string type_text() const;
  // Not required: when YAML does not give it the block computes a default at load, described
  // here ("one per input"); the block asks BlockSetup::has() before reading it.
  ParamDoc computed_default(std::string what) && {
    default_from = std::move(what);
    return std::move(*this);
  }
  // Structured only: a JSON Schema of the value, for `arfds schema` (empty: any YAML).
  std::string value_schema;
  ParamDoc json_schema(std::string schema) && {
    value_schema = std::move(schema);
    return std::move(*this);
  }
  // Text only: restrict to these values.
  ParamDoc one_of(std::vector<std::string> values) && {
    choices = std::move(values);
    return std::move(*this);
  }
};

namespace pd {
ParamDoc run(std::string name, std::string unit, std::string meaning);
ParamDoc run(std::string name, std::string unit, std::string meaning, double default_value);
ParamDoc run_from(std::string name, std::string unit, std::string meaning, std::string source);
ParamDoc real(std::string name, std::string unit, std::string meaning);
ParamDoc real(std::string name, std::string unit, std::string meaning, double default_value);
ParamDoc integer(std::string name, std::string unit, std::string meaning);
ParamDoc integer(std::string name, std::string unit, std::string meaning, long long default_value);
ParamDoc boolean(std::string name, std::string meaning);
ParamDoc boolean(std::string name, std::string meaning, bool default_value);
ParamDoc text(std::string name, std::string meaning);
ParamDoc text(std::string name, std::string meaning, std::string default_value);
// A file name, relative to the diagram that declares the block.
ParamDoc path(std::string name, std::string meaning);
ParamDoc path(std::string name, std::string meaning, std::string default_value);
ParamDoc reals(std::string name, std::string unit, std::string meaning);
ParamDoc reals(std::string name, std::string unit, std::string meaning, std::vector<double> default_value);
ParamDoc structured(std::string name, std::string meaning);
}  // namespace pd

}  // namespace arfds
