// " (did you mean: a, b)" for a misspelt name: the candidates within a small edit
// distance (Levenshtein, at most 2 and less than half the name), closest first.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace arfds {

inline std::size_t edit_distance(const std::string& a, const std::string& b, std::size_t cap) {
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > cap) return cap + 1;
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    std::size_t row_min = cur[0];
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      row_min = std::min(row_min, cur[j]);
    }
    if (row_min > cap) return cap + 1;
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// The closest candidates (at most `max`), or none.
inline std::vector<std::string> near_names(const std::string& name, const std::vector<std::string>& candidates,
                                           std::size_t max = 5) {
  const std::size_t cap = std::min<std::size_t>(2, (name.size() + 1) / 2 - (name.size() > 1 ? 0 : 1));
  std::vector<std::pair<std::size_t, std::string>> hits;
  for (const auto& c : candidates) {
    if (c == name || c.size() > name.size() + cap + 64) continue;
    const std::size_t d = edit_distance(name, c, cap);
    if (d <= cap) hits.emplace_back(d, c);
  }
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < hits.size() && i < max; ++i) out.push_back(hits[i].second);
  return out;
}

inline std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const auto n = near_names(name, candidates);
  if (n.empty()) return "";
  std::string s = " (did you mean: ";
  for (std::size_t i = 0; i < n.size(); ++i) s += (i ? ", " : "") + n[i];
  return s + ")";
}

}  // namespace arfds
