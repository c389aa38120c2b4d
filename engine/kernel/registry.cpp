#include "engine/kernel/registry.hpp"

#include <cstdio>
#include <stdexcept>

namespace arfds {

const ParamDoc* BlockTypeInfo::param(const std::string& name) const {
  for (const ParamDoc& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

BlockRegistry& BlockRegistry::instance() {
  static BlockRegistry r;
  return r;
}

void BlockRegistry::add(BlockTypeInfo info) noexcept {
  try {
    const std::string t = info.type;
    if (!types_.emplace(t, std::move(info)).second) duplicates_.push_back(t);
  } catch (...) {  // bad_alloc before main: reported at first use like a duplicate
    out_of_memory_ = true;
  }
}

void BlockRegistry::check() const {
  if (out_of_memory_) throw std::logic_error("block registry: out of memory while registering block types");
  if (duplicates_.empty()) return;
  std::string names;
  for (const auto& d : duplicates_) names += (names.empty() ? "" : ", ") + ("'" + d + "'");
  throw std::logic_error("block type registered twice: " + names +
                         " (two ARFDS_REGISTER_BLOCK use one type name; rename one)");
}

const BlockTypeInfo* BlockRegistry::find(const std::string& type) const {
  check();
  auto it = types_.find(type);
  return it == types_.end() ? nullptr : &it->second;
}

const std::map<std::string, BlockTypeInfo>& BlockRegistry::all() const {
  check();
  return types_;
}

}  // namespace arfds
