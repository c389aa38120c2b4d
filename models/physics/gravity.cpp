#include "models/physics/gravity.hpp"

#include <cmath>

namespace arfds::physics {

GravityInertial gravity_inertial(const EarthModel& e, double x, double y, double z) {
  const double zs = z * z;                           // ZS      001341
  const double reh = std::sqrt(x * x + y * y + zs);  // REH     001342
  const double rehi = 1.0 / reh;                     // REHI
  const double rehis = rehi * rehi;
  const double reoreh = e.equatorial_radius_ft * rehi;
  const double reorehs = reoreh * reoreh;
  const double zorehs = zs * rehis;
  const double jr = e.j_coef() * reorehs;
  const double ompr = -e.mu_ft3_s2 * rehis * rehi;   // OMPR without PZR (001364)
  GravityInertial g;
  const double pzr = 1.0 + jr * (1.0 - 5.0 * zorehs);  // PZR 001357
  g.gx_ft_s2 = ompr * pzr * x;
  g.gy_ft_s2 = ompr * pzr * y;
  g.gz_ft_s2 = ompr * (1.0 + jr * (3.0 - 5.0 * zorehs)) * z;
  return g;
}

}  // namespace arfds::physics
