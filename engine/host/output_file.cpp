#include "engine/host/output_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>

#include "engine/kernel/error.hpp"
#include "engine/kernel/input_file.hpp"

namespace arfds {

// ---- AtomicFile -------------------------------------------------------------

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path)) {
  // The rename replaces what is at the path: through a symbolic link its target is written
  // (not the link replaced by a file), and only a regular file is ever replaced. Run as
  // root, `arfds diagram -o /dev/full` replaced the device with a text file.
  std::error_code ec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(final_, ec))) {
    const auto target = std::filesystem::weakly_canonical(final_, ec);
    if (!ec) final_ = target;
  }
  const auto st = std::filesystem::status(final_, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw RunError("cannot write '" + final_.string() + "': " + input_file_problem(final_.string()) +
                   " (only a regular file is replaced)");
  partial_ = final_;
  partial_ += ".partial";
  f_ = std::fopen(partial_.c_str(), "wb");
  if (!f_)
    throw RunError("cannot write '" + partial_.string() + "': " + std::strerror(errno));
}

AtomicFile& AtomicFile::operator=(AtomicFile&& o) noexcept {
  if (this != &o) {
    abandon();
    f_ = std::exchange(o.f_, nullptr);
    final_ = std::move(o.final_);
    partial_ = std::move(o.partial_);
  }
  return *this;
}

namespace {
thread_local OutputBudget* t_output_budget = nullptr;
}

void OutputBudget::charge(std::size_t n) {
  if (limit > 0 && (n > limit || used > limit - n)) throw RunError(output_limit_message(limit));
  used += n;
}

OutputBudget* current_output_budget() { return t_output_budget; }

std::string output_limit_message(std::uint64_t limit) {
  return "output limit of " + std::to_string(limit >> 20) + " MB reached (" + std::to_string(limit) +
         " bytes written into the output folder; raise it with --output-limit MB, 0 = none)";
}

OutputBudgetScope::OutputBudgetScope(OutputBudget* b) : prev_(t_output_budget) { t_output_budget = b; }
OutputBudgetScope::~OutputBudgetScope() { t_output_budget = prev_; }

void AtomicFile::write(const char* data, std::size_t n) {
  if (!f_) throw RunError("write to a closed output file '" + final_.string() + "'");
  if (t_output_budget) t_output_budget->charge(n);
  if (std::fwrite(data, 1, n, f_) != n)
    throw RunError("cannot write '" + partial_.string() + "': " + std::strerror(errno));
}

void AtomicFile::commit() {
  if (!f_) return;
  // A full disk shows at the flush or the close: either failing, the file is removed.
  bool ok = std::fflush(f_) == 0;
  int err = ok ? 0 : errno;
  if (std::fclose(f_) != 0 && ok) ok = false, err = errno;
  f_ = nullptr;
  std::error_code ec;
  if (ok) std::filesystem::rename(partial_, final_, ec);
  if (!ok || ec) {
    std::error_code ignored;  // ec keeps the rename's reason for the message ("Success" otherwise)
    std::filesystem::remove(partial_, ignored);
    throw RunError("cannot finish '" + final_.string() + "': " + (ok ? ec.message() : std::string(std::strerror(err))));
  }
}

void AtomicFile::abandon() {
  if (!f_) return;
  std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

// ---- OutputDirClaim ---------------------------------------------------------

namespace {
std::mutex g_claims_mutex;
std::map<std::string, std::string>& claims() {  // folder -> the run writing there
  static std::map<std::string, std::string> m;
  return m;
}
}  // namespace

OutputDirClaim::OutputDirClaim(const std::filesystem::path& dir, const std::string& run) {
  std::error_code ec;
  std::filesystem::path abs = std::filesystem::absolute(dir, ec);
  if (ec) abs = dir;
  std::string key = abs.lexically_normal().string();
  while (key.size() > 1 && key.back() == '/') key.pop_back();
  const std::lock_guard<std::mutex> lk(g_claims_mutex);
  const auto [it, fresh] = claims().emplace(key, run);
  if (!fresh)
    throw RunError("run '" + run + "' cannot write into '" + key + "': run '" + it->second +
                   "' is writing there (give each run its own folder)");
  key_ = std::move(key);
}

OutputDirClaim& OutputDirClaim::operator=(OutputDirClaim&& o) noexcept {
  if (this != &o) {
    release();
    key_ = std::exchange(o.key_, {});
  }
  return *this;
}

void OutputDirClaim::release() {
  if (key_.empty()) return;
  const std::lock_guard<std::mutex> lk(g_claims_mutex);
  claims().erase(key_);
  key_.clear();
}

}  // namespace arfds
