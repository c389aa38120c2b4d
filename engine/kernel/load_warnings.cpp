#include "engine/kernel/load_warnings.hpp"

#include <algorithm>
#include <mutex>
#include <utility>

namespace arfds {

namespace {
thread_local LoadWarningSink* t_sink = nullptr;

// Per loaded diagram (by owner, so a new diagram at a freed one's address is another
// key); expired entries are dropped as new ones come.
std::mutex g_m;
std::vector<std::pair<std::weak_ptr<const Diagram>, std::vector<std::string>>> g_kept;

bool same_owner(const std::weak_ptr<const Diagram>& a, const std::shared_ptr<const Diagram>& b) {
  return !a.owner_before(b) && !b.owner_before(a);
}
}  // namespace

void load_warning(const std::string& message) {
  LoadWarningSink* s = t_sink;
  if (!s) return;
  std::string w = s->where_.empty() ? std::string("<diagram>") : s->where_;
  w += ": warning: ";
  if (!s->path_.empty()) w += "block '" + s->path_ + "': ";
  s->got_.push_back(w + message);
}

std::vector<std::string> load_warnings(const std::shared_ptr<const Diagram>& d) {
  std::lock_guard<std::mutex> g(g_m);
  for (const auto& [k, v] : g_kept)
    if (same_owner(k, d)) return v;
  return {};
}

LoadWarningSink::LoadWarningSink() : prev_(t_sink) { t_sink = this; }
LoadWarningSink::~LoadWarningSink() { t_sink = prev_; }
LoadWarningSink* LoadWarningSink::current() { return t_sink; }

void LoadWarningSink::block(std::string where, std::string path) {
  where_ = std::move(where);
  path_ = std::move(path);
}

void LoadWarningSink::keep(const std::shared_ptr<const Diagram>& d) const {
  if (got_.empty() || !d) return;
  std::lock_guard<std::mutex> g(g_m);
  g_kept.erase(std::remove_if(g_kept.begin(), g_kept.end(), [](const auto& e) { return e.first.expired(); }),
               g_kept.end());
  g_kept.emplace_back(d, got_);
}

}  // namespace arfds
