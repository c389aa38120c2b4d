// Output files that appear whole or not at all (AtomicFile: written under `<final>.partial`,
// renamed into place by commit()), and the byte budget every write into an output folder
// is counted against (OutputBudget).
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

namespace arfds {

// Bytes a script (or one Monte Carlo case) may write into its output folder, counted by
// every AtomicFile::write and the sandbox's io writes on the thread that set it
// (OutputBudgetScope). Past the limit the write throws RunError(output_limit_message).
struct OutputBudget {
  std::uint64_t limit = 0;  // 0 = none
  std::uint64_t used = 0;
  void charge(std::size_t n);  // throws RunError past the limit
};
OutputBudget* current_output_budget();
std::string output_limit_message(std::uint64_t limit);
class OutputBudgetScope {
 public:
  explicit OutputBudgetScope(OutputBudget* b);
  ~OutputBudgetScope();
  OutputBudgetScope(const OutputBudgetScope&) = delete;
  OutputBudgetScope& operator=(const OutputBudgetScope&) = delete;

 private:
  OutputBudget* prev_;
};

// A file written under `<final>.partial` and renamed to `<final>` by commit().
// Destroyed without commit(), it removes the partial file.
class AtomicFile {
 public:
  AtomicFile() = default;
  explicit AtomicFile(std::filesystem::path final_path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&& o) noexcept { *this = std::move(o); }
  AtomicFile& operator=(AtomicFile&& o) noexcept;
  ~AtomicFile() { abandon(); }

  bool is_open() const { return f_ != nullptr; }
  void write(const char* data, std::size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  void commit();   // flush, close, rename into place; throws RunError on I/O failure
  void abandon();  // close and remove the partial file
  const std::filesystem::path& path() const { return final_; }

 private:
  std::FILE* f_ = nullptr;
  std::filesystem::path final_, partial_;
};

// The folder a live run writes its files into, held from the first file opened until the
// last is committed or abandoned: a second live run in this process claiming the same
// folder is refused (two runs with one out= wrote each other's record.csv, manifest and
// event log). A folder is named by its absolute, lexically normal path.
class OutputDirClaim {
 public:
  OutputDirClaim() = default;
  OutputDirClaim(const std::filesystem::path& dir, const std::string& run);  // throws RunError
  OutputDirClaim(const OutputDirClaim&) = delete;
  OutputDirClaim& operator=(const OutputDirClaim&) = delete;
  OutputDirClaim(OutputDirClaim&& o) noexcept : key_(std::exchange(o.key_, {})) {}
  OutputDirClaim& operator=(OutputDirClaim&& o) noexcept;
  ~OutputDirClaim() { release(); }
  void release();

 private:
  std::string key_;  // empty: nothing held
};

}  // namespace arfds
