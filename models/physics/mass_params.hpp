// The vehicle's mass properties as block parameters: WEIGHT and the inertia EX..EYZ (listing
// TABLE 5-11, 000422-000440), declared and turned into physics::MassProperties the same way by
// every block that needs them (rigid_body_6dof, angular_acceleration). Load and run start only.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/block_setup.hpp"
#include "engine/context.hpp"
#include "engine/registry.hpp"
#include "models/physics/eom.hpp"

namespace arfds {

struct MassParamIds {
  std::uint32_t weight, ex, ey, ez, exy, exz, eyz;
};

inline MassParamIds declare_mass_params(BlockSetup& s) {
  MassParamIds m{};
  m.weight = s.param("WEIGHT", "lb", "vehicle weight (mass = WEIGHT/32.174 slug, 000667)");
  m.ex = s.param("EX", "slug-ft^2", "Ixx");
  m.ey = s.param("EY", "slug-ft^2", "Iyy");
  m.ez = s.param("EZ", "slug-ft^2", "Izz");
  m.exy = s.param("EXY", "slug-ft^2", "Ixy (product of inertia)", 0.0);
  m.exz = s.param("EXZ", "slug-ft^2", "Ixz (product of inertia)", 0.0);
  m.eyz = s.param("EYZ", "slug-ft^2", "Iyz (product of inertia)", 0.0);
  return m;
}

// Throws std::invalid_argument (MassProperties::from) for a non-positive mass or an inertia
// that is not positive definite.
inline physics::MassProperties mass_properties(const Context& c, const MassParamIds& m) {
  const auto p = [&](std::uint32_t id) { return c.params[id]; };
  return physics::MassProperties::from(p(m.weight) / physics::kLbmPerSlug, p(m.ex), p(m.ey),
                                       p(m.ez), p(m.exy), p(m.exz), p(m.eyz));
}

inline std::vector<ParamDoc> mass_param_docs() {
  return {{"WEIGHT", "lb", "vehicle weight; mass = WEIGHT/32.174 slug (000667)", "required"},
          {"EX", "slug-ft^2", "Ixx", "required"},
          {"EY", "slug-ft^2", "Iyy", "required"},
          {"EZ", "slug-ft^2", "Izz", "required"},
          {"EXY", "slug-ft^2", "Ixy; [I] = [[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],[-Ixz,-Iyz,Izz]]", "0"},
          {"EXZ", "slug-ft^2", "Ixz", "0"},
          {"EYZ", "slug-ft^2", "Iyz", "0"}};
}

}  // namespace arfds
