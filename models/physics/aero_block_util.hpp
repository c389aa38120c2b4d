// Shared by the aero blocks: load a vehicle-file part, reporting problems as a
// LoadError of the block (its YAML location and path) that quotes the vehicle
// file's own file:line message. Load time only.
#pragma once

#include <string>
#include <utility>

#include "engine/block_setup.hpp"
#include "engine/error.hpp"

namespace arfds {

// The block's `vehicle` parameter resolved against the diagram file.
inline std::string aero_vehicle_path(BlockSetup& s) {
  return s.resolve_path(s.text("vehicle")).string();
}

template <class F>
auto aero_load_for_block(BlockSetup& s, F&& load) -> decltype(load()) {
  try {
    return std::forward<F>(load)();
  } catch (const LoadError& e) {
    s.fail(std::string("vehicle data: ") + e.what());
  } catch (const std::exception& e) {
    s.fail(std::string("vehicle data: ") + e.what());
  }
}

}  // namespace arfds
