// A content-addressed cache of parsed input files (YAML documents, CSV tables), so a model
// loads without parsing again what it parsed before (docs/architecture.md, "Input cache").
//
// An entry holds, besides the parsed form (the payload), the exact bytes of the file it was
// parsed from, and is used only when they equal the file's bytes now: a changed file can
// never be answered from the cache, whatever its hash. An entry that is truncated, damaged,
// of another format version or another kind of input is ignored and rewritten. Entries are
// written to a temporary file and renamed into place (concurrent writers each rename a
// whole entry), and the directory is kept under a size bound, oldest entries removed first.
//
// Where: $ARFDS_CACHE_DIR, else $XDG_CACHE_HOME/arfds, else $HOME/.cache/arfds.
// ARFDS_CACHE=0 turns it off (every file parsed, nothing written). ARFDS_CACHE_MAX_MB bounds
// the directory (default 64 MB). A cache that cannot be read or written is no error: the
// file is parsed as without a cache.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace arfds::input_cache {

// False when ARFDS_CACHE=0: no parsed file and no built diagram (loaded_models.hpp) is kept.
bool enabled();
// The cache directory, or empty when the cache is off (ARFDS_CACHE=0, or no directory to use).
std::filesystem::path directory();

// The payload stored for a `kind` of input ("yaml", "csv"; with its format version) parsed
// from `source`, or nullopt when there is none that is whole and was parsed from exactly
// these bytes.
std::optional<std::string> find(std::string_view kind, std::string_view source);

// Stores `payload` as the parsed form of `source` (not when the two take over a quarter of
// the size bound). Failures are silent (the next load parses).
void store(std::string_view kind, std::string_view source, std::string_view payload);

// The entry file (kind, source) maps to, existing or not (tests corrupt them).
std::filesystem::path entry_path(std::string_view kind, std::string_view source);

// The whole of `file` into `out` (false when it cannot be opened or read, or is over
// `max_bytes`): one open, fstat and read, where an ifstream copied through a stringbuf cost a
// tenth of loading the orbiter's 15 YAML and 36 CSV files. Regular files only: a FIFO or a
// device is refused without waiting on it.
// `size`, when given, receives the file's size as fstat gave it (also when it is over the
// bound, for the caller's message; 0 when the file could not be opened).
bool read_whole_file(const std::filesystem::path& file, std::string& out, std::uint64_t max_bytes,
                     std::uint64_t* size = nullptr);

// An input file whole, for a loader: refused with a LoadError at `path` when it is not a
// regular file ("cannot open <kind> file: a directory, not a file"), is over `max_bytes`
// ("<kind> file is N bytes; the limit is M") or cannot be read ("cannot read <kind> file").
std::string read_input_file(const std::string& path, std::uint64_t max_bytes, const std::string& kind);

// What a load read: while a ReadLog is open on a thread, every read_whole_file there (the
// inputs' reads; the cache's own entries are not inputs) and every path a loader resolved
// through the file system (record_resolved) is appended to it. Closing it (its destructor)
// reopens the one it was opened inside and hands it what it recorded.
// engine/kernel/loaded_models.hpp checks a built diagram's inputs against it.
struct FileRead {
  std::string path;   // as opened
  bool ok = false;    // whether it could be read (bytes is the whole file when it could)
  std::string bytes;
};
struct PathResolved {
  std::string path, resolved;  // weakly_canonical(path) at the time
};
class ReadLog {
 public:
  ReadLog();
  ~ReadLog();
  ReadLog(const ReadLog&) = delete;
  ReadLog& operator=(const ReadLog&) = delete;
  static ReadLog* current();  // this thread's open log, or nullptr
  bool nested() const { return prev_ != nullptr; }  // closing it hands its reads on
  std::vector<FileRead> reads;
  std::vector<PathResolved> resolved;

 private:
  ReadLog* prev_;
};
// For loaders that resolve a path through the file system (symbolic links, ..): logged so a
// later check can tell the same spelling now resolves elsewhere.
void record_resolved(const std::string& path, const std::string& resolved);
// read_whole_file without the log (the cache's own entries; the checks of a log's reads).
bool read_file_unlogged(const std::filesystem::path& file, std::string& out, std::uint64_t max_bytes,
                        std::uint64_t* size = nullptr);

// A 64-bit hash of `bytes` (names entries; equality is checked byte for byte, not by it).
std::uint64_t hash64(std::string_view bytes);

// Appending and reading back the payload's fields, native byte order (an entry is for this
// machine; its header records the byte order and sizes, so a foreign one is ignored).
class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) { raw(&v, sizeof v); }
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void i32(std::int32_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(std::string_view s) {
    u64(s.size());
    out_.append(s);
  }
  void raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

// Reads fields in Writer's order; any read past the end sets failed() and returns zeros.
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  std::uint8_t u8() {
    std::uint8_t v = 0;
    get(&v, 1);
    return v;
  }
  std::uint32_t u32() { return pod<std::uint32_t>(); }
  std::uint64_t u64() { return pod<std::uint64_t>(); }
  std::int32_t i32() { return pod<std::int32_t>(); }
  double f64() { return pod<double>(); }
  std::string str() {
    const std::uint64_t n = u64();
    if (n > in_.size() - at_) {
      failed_ = true;
      return {};
    }
    std::string s(in_.substr(at_, n));
    at_ += n;
    return s;
  }
  bool get(void* p, std::size_t n) {
    if (failed_ || n > in_.size() - at_) {
      failed_ = true;
      return false;
    }
    if (n) std::memcpy(p, in_.data() + at_, n);
    at_ += n;
    return true;
  }
  std::size_t remaining() const { return in_.size() - at_; }
  bool failed() const { return failed_; }
  void fail() { failed_ = true; }
  bool done() const { return !failed_ && at_ == in_.size(); }

 private:
  template <class T>
  T pod() {
    T v{};
    get(&v, sizeof v);
    return v;
  }
  std::string_view in_;
  std::size_t at_ = 0;
  bool failed_ = false;
};

}  // namespace arfds::input_cache
