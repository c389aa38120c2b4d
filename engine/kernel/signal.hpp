// Signal types. All values are stored as double in one flat array (integers
// and booleans are exact in a double); the type is checked when a diagram is
// wired, so a boolean port cannot be fed a real signal by mistake.
#pragma once

#include <cstdint>
#include <string_view>

namespace arfds {

enum class SigType : std::uint8_t { Real, Int, Bool };

inline std::string_view to_string(SigType t) {
  switch (t) {
    case SigType::Real: return "real";
    case SigType::Int: return "integer";
    case SigType::Bool: return "boolean";
  }
  return "?";
}

// Integers and booleans may feed real inputs; a real may not feed an integer
// or boolean input, and booleans and integers do not mix.
inline bool assignable(SigType from, SigType to) {
  return from == to || to == SigType::Real;
}

}  // namespace arfds
