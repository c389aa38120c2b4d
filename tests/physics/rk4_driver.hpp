// A small fixed-step RK4 driver for the rigid-body core (test helper; the engine's
// Simulator runs the blocks). loads(t, x, kinematics) -> BodyLoads.
#pragma once

#include <functional>

#include "models/physics/eom.hpp"

namespace arfds::test {

using physics::BodyLoads;
using physics::Kinematics;
using physics::RigidBodyState;

struct Rk4Model {
  physics::EarthModel earth;
  physics::MassProperties mass;
  physics::Vec3 wind{};
  const physics::WindProfile* profile = nullptr;
  std::function<BodyLoads(double, const RigidBodyState&, const Kinematics&)> loads;

  RigidBodyState f(double t, const RigidBodyState& x) const {
    Kinematics k;
    physics::compute_kinematics(earth, x, t, wind, profile, k);
    const BodyLoads l = loads ? loads(t, x, k) : BodyLoads{};
    RigidBodyState xd;
    physics::compute_derivatives(mass, x, k, l, xd);
    return xd;
  }
  void step(double t, double h, RigidBodyState& x) const {
    auto axpy = [](const RigidBodyState& a, double s, const RigidBodyState& b) {
      RigidBodyState r;
      for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] + s * b[i];
      return r;
    };
    const RigidBodyState k1 = f(t, x);
    const RigidBodyState k2 = f(t + h / 2, axpy(x, h / 2, k1));
    const RigidBodyState k3 = f(t + h / 2, axpy(x, h / 2, k2));
    const RigidBodyState k4 = f(t + h, axpy(x, h, k3));
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    physics::wrap_angles(x);
  }
};

}  // namespace arfds::test
