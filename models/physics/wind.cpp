#include "models/physics/wind.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace arfds::physics {

WindProfile::WindProfile(std::vector<double> h, std::vector<double> wx, std::vector<double> wy,
                         std::vector<double> wz)
    : h_(std::move(h)), wx_(std::move(wx)), wy_(std::move(wy)), wz_(std::move(wz)) {
  if (h_.empty()) throw std::invalid_argument("wind profile: no altitude breakpoints");
  if (wx_.size() != h_.size() || wy_.size() != h_.size() || wz_.size() != h_.size())
    throw std::invalid_argument("wind profile: " + std::to_string(h_.size()) +
                                " altitudes but wind columns of " + std::to_string(wx_.size()) +
                                "/" + std::to_string(wy_.size()) + "/" +
                                std::to_string(wz_.size()) + " values");
  for (std::size_t i = 1; i < h_.size(); ++i)
    if (!(h_[i] > h_[i - 1]))
      throw std::invalid_argument("wind profile: altitudes must increase (entry " +
                                  std::to_string(i) + ")");
}

Vec3 WindProfile::at(double h) const {
  if (h_.empty()) return {};
  if (h <= h_.front()) return {wx_.front(), wy_.front(), wz_.front()};
  if (h >= h_.back()) return {wx_.back(), wy_.back(), wz_.back()};
  const auto it = std::upper_bound(h_.begin(), h_.end(), h);
  const std::size_t i = static_cast<std::size_t>(it - h_.begin()) - 1;
  const double f = (h - h_[i]) / (h_[i + 1] - h_[i]);
  return {wx_[i] + f * (wx_[i + 1] - wx_[i]), wy_[i] + f * (wy_[i + 1] - wy_[i]),
          wz_[i] + f * (wz_[i + 1] - wz_[i])};
}

}  // namespace arfds::physics
