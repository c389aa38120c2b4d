// The vehicle's mass properties as block parameters: WEIGHT and the inertia EX..EYZ (listing
// TABLE 5-11, 000422-000440), declared, documented and turned into physics::MassProperties the
// same way by every block that needs them (rigid_body_6dof, angular_acceleration), from one
// table. Load and run start only.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/context.hpp"
#include "engine/kernel/registry.hpp"
#include "models/physics/eom.hpp"

namespace arfds {

struct MassParamSpec {
  const char* name;
  const char* unit;
  const char* meaning;
  bool required;  // otherwise 0
};
// In MassProperties::from's argument order.
inline constexpr std::array<MassParamSpec, 7> kMassParams{{
    {"WEIGHT", "lb", "vehicle weight; mass = WEIGHT/32.174 slug (000667)", true},
    {"EX", "slug-ft^2", "Ixx", true},
    {"EY", "slug-ft^2", "Iyy", true},
    {"EZ", "slug-ft^2", "Izz", true},
    {"EXY", "slug-ft^2", "Ixy; [I] = [[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],[-Ixz,-Iyz,Izz]]", false},
    {"EXZ", "slug-ft^2", "Ixz (product of inertia)", false},
    {"EYZ", "slug-ft^2", "Iyz (product of inertia)", false},
}};

using MassParamIds = std::array<std::uint32_t, kMassParams.size()>;

// `optional_all`: the block takes its mass properties from inputs this run (rigid_body_6dof's
// mass_slug...), so none of the parameters is required (they default to 0, unused).
// `inputs_allowed`: the block's registration used mass_param_docs(true).
inline MassParamIds declare_mass_params(BlockSetup& s, bool optional_all = false, bool inputs_allowed = false) {
  MassParamIds ids{};
  for (std::size_t i = 0; i < kMassParams.size(); ++i) {
    const MassParamSpec& p = kMassParams[i];
    if (!p.required) {
      ids[i] = s.param(p.name);
    } else if (!inputs_allowed) {
      ids[i] = s.param(p.name);
    } else {
      // Declared with pd::run_from (mass_param_docs(true)): required unless the mass
      // properties come from inputs this run.
      if (!optional_all && !s.has(p.name))
        s.fail(std::string("missing parameter '") + p.name + "' (" + p.meaning + ", " + p.unit +
               "; or connect mass_slug and the moments of inertia)");
      ids[i] = s.param(p.name, 0.0);
    }
  }
  return ids;
}

// Throws std::invalid_argument (MassProperties::from) for a non-positive mass or an inertia
// that is not positive definite.
inline physics::MassProperties mass_properties(const Context& c, const MassParamIds& m) {
  const auto p = [&](std::size_t i) { return c.params[m[i]]; };
  return physics::MassProperties::from(p(0) / physics::kLbmPerSlug, p(1), p(2), p(3), p(4), p(5), p(6));
}

// `inputs_allowed`: the block can take its mass properties from inputs instead, so the
// required ones are required only when those inputs are not connected.
inline std::vector<ParamDoc> mass_param_docs(bool inputs_allowed = false) {
  std::vector<ParamDoc> v;
  for (const MassParamSpec& p : kMassParams) {
    if (!p.required) v.push_back(pd::run(p.name, p.unit, p.meaning, 0.0));
    else if (inputs_allowed)
      v.push_back(pd::run_from(p.name, p.unit, p.meaning, "required unless mass_slug and the inertias are inputs"));
    else v.push_back(pd::run(p.name, p.unit, p.meaning));
  }
  return v;
}

}  // namespace arfds
