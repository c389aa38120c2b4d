// Winds in relative geocentric axes (north, east, down; ft/s): constant components
// (the listing's WXRG, WYRG, WZRG, TABLE(36-38)) plus an optional profile in altitude.
#pragma once

#include <cstddef>
#include <vector>

#include "models/physics/frames.hpp"

namespace arfds::physics {

// Piecewise-linear wind profile against the listing altitude HA (ft), held constant
// outside the tabulated range. Breakpoints must increase strictly.
class WindProfile {
 public:
  WindProfile() = default;
  WindProfile(std::vector<double> altitude_ft, std::vector<double> wx_ft_s,
              std::vector<double> wy_ft_s, std::vector<double> wz_ft_s);
  bool empty() const { return h_.empty(); }
  Vec3 at(double altitude_ft) const;  // no allocation

 private:
  std::vector<double> h_, wx_, wy_, wz_;
};

}  // namespace arfds::physics
