// Diagrams this process has built, reused by Diagram::load when nothing they were built
// from has changed (docs/architecture.md, "Loaded models"). A Diagram is immutable and
// serves many runs at once, so a console or a Python session that loads the same model again
// gets the one already built, in the time it takes to read its files.
//
// An entry is used only when the same path (with the same working directory) is loaded and
// every file its build read still reads as exactly the same bytes (compared byte for byte,
// not by a hash), every file it could not read still cannot be read, and every path it
// resolved through the file system still resolves to the same place; otherwise the model is
// built again and the entry replaced. Loads that fail are not kept. ARFDS_CACHE=0 turns this
// off with the input cache. At most kMaxModels entries holding at most kMaxKeptBytes of
// recorded files, the least recently used dropped; a model whose files alone are more is
// not kept.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>

#include "engine/kernel/input_cache.hpp"

namespace arfds {

class Diagram;

namespace loaded_models {

inline constexpr std::size_t kMaxModels = 8;
inline constexpr std::uint64_t kMaxKeptBytes = std::uint64_t{64} << 20;

// The diagram built from `file` before, when it may be reused (above); else nullptr. Inside
// another load (a ReadLog open), what that diagram was built from is added to its log.
std::shared_ptr<const Diagram> find(const std::filesystem::path& file);
// Keeps `d`, built from `file` while `read` was open. What `read` recorded is moved into the
// entry (no second copy of the files' bytes), unless it is nested and its outer log needs it.
void keep(const std::filesystem::path& file, const std::shared_ptr<const Diagram>& d,
          input_cache::ReadLog& read);
// Drops every entry (the diagrams live on while runs hold them).
void clear();
// Entries kept now.
std::size_t size();

}  // namespace loaded_models
}  // namespace arfds
