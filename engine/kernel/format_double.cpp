#include "engine/kernel/format_double.hpp"

#include <charconv>

namespace arfds {

std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

void append_double(std::string& out, double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 17);
  out.append(b, static_cast<std::size_t>(r.ptr - b));  // 24 characters at most: never fails
}

}  // namespace arfds
