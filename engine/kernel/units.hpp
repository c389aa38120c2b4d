// Converting a value given with a unit ("12in", "3.5 nmi", "20 deg") to the unit a
// parameter is declared in, for command-line overrides (`arfds run --set`). Units are
// a small table of linear factors to SI by dimension (length, angle, time, mass,
// force, speed, ...): a conversion between units of one dimension is a ratio of
// factors; between dimensions, or with a unit not in the table, it is refused.
#pragma once

#include <optional>
#include <string>

namespace arfds {

// "NAME=VALUE[UNIT]" split: value text parsed as a double, unit the rest (trimmed,
// "" = none). Returns false when VALUE is not a finite number.
bool parse_value_with_unit(const std::string& text, double& value, std::string& unit);

// value (in `from`) in the unit `to`; nullopt when they are not both known and of one
// dimension. An empty `from` means "already in `to`". Equal spellings always convert.
std::optional<double> convert_unit(double value, const std::string& from, const std::string& to);

}  // namespace arfds
