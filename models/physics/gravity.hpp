// Gravitation with the second zonal harmonic, inertial axes (appendix C; listing
// 001341-001374). Centrifugal terms are not included: the equations of motion are written
// in inertial axes.
#pragma once

#include "models/physics/earth.hpp"

namespace arfds::physics {

struct GravityInertial {
  double gx_ft_s2 = 0, gy_ft_s2 = 0, gz_ft_s2 = 0;  // GXI, GYI, GZI
};

// G_X = -mu X/REH^3 [1 + J (RE/REH)^2 (1 - 5 Z^2/REH^2)], the same with Y, and
// G_Z = -mu Z/REH^3 [1 + J (RE/REH)^2 (3 - 5 Z^2/REH^2)], J = 1.5 J2.
// (The listing forms GZI as OMPR*Z/PZR*(...) -- the same value, 001374.)
GravityInertial gravity_inertial(const EarthModel& e, double x_ft, double y_ft, double z_ft);

}  // namespace arfds::physics
