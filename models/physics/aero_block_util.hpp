// Shared by the aero blocks: load a vehicle-file part, reporting problems as a
// LoadError of the block (its YAML location and path) that quotes the vehicle
// file's own file:line message (load time); and the optional SINALP/COSALP inputs.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/context.hpp"
#include "engine/kernel/error.hpp"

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

// The optional inputs sin_alpha and cos_alpha: the listing's SINALP, COSALP, computed once
// per pass at 001572-001574 and used by the viscous interaction and the force equations.
// A diagram that wires them (two `trig` blocks on alpha) saves each block its own sin and
// cos, bit for bit the same values; one without them gets sin/cos(alpha_rad) here, on
// every pass (the viscous block then forms them even where its increments are zero).
constexpr const char* kSinAlphaInputDoc = "sin_alpha (optional: sin(alpha_rad), SINALP 001572)";
constexpr const char* kCosAlphaInputDoc = "cos_alpha (optional: cos(alpha_rad), COSALP 001574)";
struct SinCosAlphaInputs {
  std::uint32_t sin_alpha, cos_alpha;
};
inline std::optional<SinCosAlphaInputs> optional_sin_cos_alpha(BlockSetup& s) {
  const auto si = s.optional_input("sin_alpha");
  const auto co = s.optional_input("cos_alpha");
  if (si.has_value() != co.has_value())
    s.fail("inputs sin_alpha and cos_alpha go together: connect both or neither");
  if (!si) return std::nullopt;
  return SinCosAlphaInputs{*si, *co};
}
inline void sin_cos_alpha(const Context& c, const std::optional<SinCosAlphaInputs>& wired,
                          std::uint32_t alpha_rad, double& sin_alpha, double& cos_alpha) {
  if (wired) {
    sin_alpha = c.sig[wired->sin_alpha];
    cos_alpha = c.sig[wired->cos_alpha];
  } else {
    sin_alpha = std::sin(c.sig[alpha_rad]);
    cos_alpha = std::cos(c.sig[alpha_rad]);
  }
}

}  // namespace arfds
