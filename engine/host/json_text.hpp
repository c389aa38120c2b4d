// JSON text for the run's files: string literals (valid UTF-8, whatever Lua gave) and numbers.
#pragma once

#include <string>

namespace arfds {

namespace json {
// A JSON string literal (with quotes) for UTF-8 text.
std::string quote(const std::string& s);
// A JSON number: %.17g (round-trips a double); non-finite values become null.
std::string number(double v);
}  // namespace json

}  // namespace arfds
