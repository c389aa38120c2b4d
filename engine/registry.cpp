#include "engine/registry.hpp"

#include <stdexcept>

namespace arfds {

BlockRegistry& BlockRegistry::instance() {
  static BlockRegistry r;
  return r;
}

void BlockRegistry::add(BlockTypeInfo info) {
  const std::string t = info.type;
  if (!types_.emplace(t, std::move(info)).second)
    throw std::logic_error("block type registered twice: " + t);
}

const BlockTypeInfo* BlockRegistry::find(const std::string& type) const {
  auto it = types_.find(type);
  return it == types_.end() ? nullptr : &it->second;
}

}  // namespace arfds
