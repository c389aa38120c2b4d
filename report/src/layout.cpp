#include "report/src/layout.hpp"

#include <algorithm>

namespace arfds::report {

std::vector<std::string> Layout::signals() const {
  std::vector<std::string> s;
  auto add = [&s](const std::string& n) {
    if (n != "t" && std::find(s.begin(), s.end(), n) == s.end()) s.push_back(n);
  };
  for (const auto& c : strip) add(c.signal);
  for (const auto& p : panels) {
    add(p.x);
    for (const auto& y : p.ys) add(y);
  }
  return s;
}

}  // namespace arfds::report
