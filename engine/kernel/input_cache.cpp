#include "engine/kernel/input_cache.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <vector>

#include "engine/kernel/error.hpp"
#include "engine/kernel/input_file.hpp"

namespace arfds::input_cache {

namespace {

namespace fs = std::filesystem;

// Entry layout: kMagic, kFormat, the byte-order mark, the kind, the source bytes, the
// payload, the payload's hash. Any change to it or to a payload's layout changes kFormat or
// the kind's version, so an older entry reads as foreign.
constexpr std::string_view kMagic = "arfds input cache\n";
constexpr std::uint32_t kFormat = 1;
constexpr std::uint32_t kByteOrder = 0x01020304;
constexpr std::uint64_t kDefaultMaxBytes = std::uint64_t{64} << 20;
constexpr std::uint64_t kMaxEntryBytes = std::uint64_t{512} << 20;

std::uint64_t max_bytes() {
  if (const char* s = std::getenv("ARFDS_CACHE_MAX_MB"); s && *s) {
    char* e = nullptr;
    const unsigned long long mb = std::strtoull(s, &e, 10);
    if (e && *e == '\0' && mb < (std::uint64_t{1} << 40)) return mb << 20;
  }
  return kDefaultMaxBytes;
}

// Removes the oldest entries (and temporary files left by killed writers) until the
// directory holds at most three quarters of the bound.
void keep_bounded(const fs::path& dir) {
  struct Entry {
    fs::file_time_type when;
    std::uint64_t bytes;
    fs::path path;
  };
  std::vector<Entry> entries;
  std::uint64_t total = 0;
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e2;
    if (!it->is_regular_file(e2)) continue;
    const std::string name = it->path().filename().string();
    const auto when = it->last_write_time(e2);
    if (e2) continue;
    if (name.find(".tmp.") != std::string::npos) {
      if (now - when > std::chrono::hours(1)) fs::remove(it->path(), e2);
      continue;
    }
    if (name.size() < 4 || name.compare(name.size() - 4, 4, ".bin") != 0) continue;
    const std::uint64_t bytes = it->file_size(e2);
    if (e2) continue;
    total += bytes;
    entries.push_back({when, bytes, it->path()});
  }
  const std::uint64_t bound = max_bytes();
  if (total <= bound) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.when < b.when; });
  for (const auto& e : entries) {
    if (total <= bound / 4 * 3) break;
    std::error_code e2;
    if (fs::remove(e.path, e2)) total -= e.bytes;
  }
}

}  // namespace

namespace {
thread_local ReadLog* t_log = nullptr;
}  // namespace

ReadLog::ReadLog() : prev_(t_log) { t_log = this; }
ReadLog::~ReadLog() {
  t_log = prev_;
  if (!prev_) return;
  // Opened inside another: what this load read, the outer load read too.
  prev_->reads.insert(prev_->reads.end(), std::make_move_iterator(reads.begin()), std::make_move_iterator(reads.end()));
  prev_->resolved.insert(prev_->resolved.end(), std::make_move_iterator(resolved.begin()),
                         std::make_move_iterator(resolved.end()));
}
ReadLog* ReadLog::current() { return t_log; }

void record_resolved(const std::string& path, const std::string& resolved) {
  if (t_log) t_log->resolved.push_back({path, resolved});
}

bool read_whole_file(const fs::path& file, std::string& out, std::uint64_t max_bytes, std::uint64_t* size) {
  const bool ok = read_file_unlogged(file, out, max_bytes, size);
  if (t_log) t_log->reads.push_back({file.string(), ok, ok ? out : std::string()});
  return ok;
}

std::string read_input_file(const std::string& path, std::uint64_t max_bytes, const std::string& kind) {
  if (const std::string what = input_file_problem(path); !what.empty())
    throw LoadError({path, 0, 0}, "", "cannot open " + kind + " file: " + what);
  std::string text;
  std::uint64_t size = 0;
  if (!read_whole_file(path, text, max_bytes, &size))
    throw LoadError({path, 0, 0}, "",
                    size > max_bytes ? kind + " file is " + std::to_string(size) + " bytes; the limit is " +
                                           std::to_string(max_bytes)
                                     : "cannot read " + kind + " file");
  return text;
}

bool read_file_unlogged(const fs::path& file, std::string& out, std::uint64_t max_bytes, std::uint64_t* size) {
  if (size) *size = 0;
  // O_NONBLOCK: opening a FIFO does not wait for a writer (fstat then refuses it).
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return false;
  struct stat st {};
  bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= 0;
  if (ok && size) *size = static_cast<std::uint64_t>(st.st_size);
  ok = ok && static_cast<std::uint64_t>(st.st_size) <= max_bytes;
  if (ok) {
    out.resize(static_cast<std::size_t>(st.st_size));
    std::size_t got = 0;
    while (ok && got < out.size()) {
      const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ok = false;  // shorter than fstat said: changed under us, or an error
      else got += static_cast<std::size_t>(n);
    }
  }
  ::close(fd);
  return ok;
}

std::uint64_t hash64(std::string_view bytes) {
  // Eight bytes a step, multiply-xorshift mixing; quality matters only for spreading names.
  constexpr std::uint64_t kMul = 0x9E3779B97F4A7C15ull;
  std::uint64_t h = 0x243F6A8885A308D3ull ^ (bytes.size() * kMul);
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes.data() + i, 8);
    h = (h ^ w) * kMul;
    h ^= h >> 29;
  }
  std::uint64_t tail = 0;
  if (i < bytes.size()) std::memcpy(&tail, bytes.data() + i, bytes.size() - i);
  h = (h ^ tail) * kMul;
  h ^= h >> 32;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  return h;
}

bool enabled() {
  const char* off = std::getenv("ARFDS_CACHE");
  return !(off && std::string_view(off) == "0");
}

fs::path directory() {
  if (!enabled()) return {};
  if (const char* d = std::getenv("ARFDS_CACHE_DIR"); d && *d) return fs::path(d);
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x == '/') return fs::path(x) / "arfds";
  if (const char* h = std::getenv("HOME"); h && *h == '/') return fs::path(h) / ".cache" / "arfds";
  return {};
}

fs::path entry_path(std::string_view kind, std::string_view source) {
  const fs::path dir = directory();
  if (dir.empty()) return {};
  std::string name;
  for (char c : kind) name += (std::isalnum(static_cast<unsigned char>(c)) ? c : '-');
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash64(source)));
  return dir / (name + "-" + hex + ".bin");
}

std::optional<std::string> find(std::string_view kind, std::string_view source) {
  const fs::path file = entry_path(kind, source);
  if (file.empty()) return std::nullopt;
  std::string bytes;
  if (!read_file_unlogged(file, bytes, kMaxEntryBytes)) return std::nullopt;
  Reader r(bytes);
  std::string magic(kMagic.size(), '\0');
  r.get(magic.data(), magic.size());
  if (r.failed() || magic != kMagic || r.u32() != kFormat || r.u32() != kByteOrder) return std::nullopt;
  if (r.str() != kind) return std::nullopt;
  if (r.u64() != source.size() || r.remaining() < source.size()) return std::nullopt;
  const std::size_t source_at = bytes.size() - r.remaining();
  if (!source.empty() && std::memcmp(bytes.data() + source_at, source.data(), source.size()) != 0)
    return std::nullopt;
  Reader p(std::string_view(bytes).substr(source_at + source.size()));
  std::string payload = p.str();
  const std::uint64_t sum = p.u64();
  if (!p.done() || sum != hash64(payload)) return std::nullopt;
  return payload;
}

void store(std::string_view kind, std::string_view source, std::string_view payload) {
  // An entry that would take most of the bound would only push the others out.
  if (source.size() + payload.size() > max_bytes() / 4) return;
  const fs::path file = entry_path(kind, source);
  if (file.empty()) return;
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  Writer w;
  w.raw(kMagic.data(), kMagic.size());
  w.u32(kFormat);
  w.u32(kByteOrder);
  w.str(kind);
  w.str(source);
  w.str(payload);
  w.u64(hash64(payload));
  static std::atomic<unsigned> serial{0};
  const fs::path tmp = file.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(serial++);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return;
  const bool ok = std::fwrite(w.bytes().data(), 1, w.bytes().size(), f) == w.bytes().size();
  if (std::fclose(f) != 0 || !ok) {
    fs::remove(tmp, ec);
    return;
  }
  fs::rename(tmp, file, ec);  // atomic: a reader sees the old entry or the whole new one
  if (ec) {
    fs::remove(tmp, ec);
    return;
  }
  keep_bounded(file.parent_path());
}

}  // namespace arfds::input_cache
