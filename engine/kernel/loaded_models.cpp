#include "engine/kernel/loaded_models.hpp"

#include <iterator>
#include <list>
#include <mutex>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "engine/kernel/error.hpp"

namespace arfds::loaded_models {

namespace {

namespace fs = std::filesystem;

struct Entry {
  std::string key;  // the path as given and the working directory it was given in
  std::shared_ptr<const Diagram> diagram;
  std::vector<input_cache::FileRead> reads;
  std::vector<input_cache::PathResolved> resolved;
  std::uint64_t bytes = 0;  // of the files recorded: what keeping the entry holds in memory
};

struct Kept {
  std::mutex m;
  std::list<std::shared_ptr<const Entry>> entries;  // most recently used first
  std::uint64_t bytes = 0;                          // the entries' bytes, summed
};
// Never destroyed: a diagram's blocks must not be freed after other statics at exit (the
// order across files is unspecified), and the process frees everything at exit anyway.
Kept& kept() {
  static Kept* k = new Kept;
  return *k;
}

std::string key_of(const fs::path& file) {
  std::error_code ec;
  const fs::path cwd = file.is_absolute() ? fs::path() : fs::current_path(ec);
  if (ec) return {};
  return file.string() + '\0' + cwd.string();
}

// Whether everything `e` was built from is as it was.
bool unchanged(const Entry& e) {
  std::string now;
  for (const auto& r : e.reads) {
    // A file now longer than it was is refused by the bound, so it reads as changed.
    const std::uint64_t bound = r.ok ? r.bytes.size() : kMaxInputFileBytes;
    const bool ok = input_cache::read_file_unlogged(r.path, now, bound);
    if (ok != r.ok || (ok && now != r.bytes)) return false;
  }
  for (const auto& p : e.resolved) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(p.path, ec);
    if (ec || c.string() != p.resolved) return false;
  }
  return true;
}

}  // namespace

std::shared_ptr<const Diagram> find(const fs::path& file) {
  if (!input_cache::enabled()) return nullptr;
  const std::string key = key_of(file);
  if (key.empty()) return nullptr;
  std::shared_ptr<const Entry> e;
  Kept& k = kept();
  {
    std::lock_guard<std::mutex> g(k.m);
    for (auto it = k.entries.begin(); it != k.entries.end(); ++it)
      if ((*it)->key == key) {
        e = *it;
        k.entries.splice(k.entries.begin(), k.entries, it);
        break;
      }
  }
  // Checked outside the lock: other threads' loads need not wait on these reads.
  if (!e || !unchanged(*e)) return nullptr;
  if (input_cache::ReadLog* outer = input_cache::ReadLog::current()) {
    outer->reads.insert(outer->reads.end(), e->reads.begin(), e->reads.end());
    outer->resolved.insert(outer->resolved.end(), e->resolved.begin(), e->resolved.end());
  }
  return e->diagram;
}

void keep(const fs::path& file, const std::shared_ptr<const Diagram>& d, input_cache::ReadLog& read) {
  if (!input_cache::enabled() || !d) return;
  const std::string key = key_of(file);
  if (key.empty()) return;
  auto e = std::make_shared<Entry>();
  e->key = key;
  e->diagram = d;
  for (const auto& r : read.reads) e->bytes += r.bytes.size();
  const bool fits = e->bytes <= kMaxKeptBytes;
  if (fits && read.nested()) {
    e->reads = read.reads;
    e->resolved = read.resolved;
  } else if (fits) {
    e->reads = std::move(read.reads);
    e->resolved = std::move(read.resolved);
  }
  std::list<std::shared_ptr<const Entry>> gone;  // freed after the lock, as in clear()
  Kept& k = kept();
  std::lock_guard<std::mutex> g(k.m);
  auto drop = [&](std::list<std::shared_ptr<const Entry>>::iterator it) {
    k.bytes -= (*it)->bytes;
    gone.splice(gone.end(), k.entries, it);
  };
  // The entry built before from this path is stale now, kept or not.
  for (auto it = k.entries.begin(); it != k.entries.end();) {
    auto next = std::next(it);
    if ((*it)->key == key) drop(it);
    it = next;
  }
  if (!fits) return;  // a model whose files alone pass the bound is built on every load
  k.bytes += e->bytes;
  k.entries.push_front(std::move(e));
  while (k.entries.size() > kMaxModels || k.bytes > kMaxKeptBytes) drop(std::prev(k.entries.end()));
}

void clear() {
  std::list<std::shared_ptr<const Entry>> gone;
  {
    std::lock_guard<std::mutex> g(kept().m);
    gone.swap(kept().entries);
    kept().bytes = 0;
  }
}  // the diagrams are freed here, outside the lock

std::size_t size() {
  std::lock_guard<std::mutex> g(kept().m);
  return kept().entries.size();
}

}  // namespace arfds::loaded_models
