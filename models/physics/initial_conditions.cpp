#include "models/physics/initial_conditions.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace arfds::physics {
namespace {
constexpr double kDtr = std::numbers::pi / 180.0;
}

RigidBodyState state_from_listing_ic(const EarthModel& e, const ListingInitialConditions& ic) {
  RigidBodyState x{};
  x[kP] = kDtr * ic.p_deg_s;
  x[kQ] = kDtr * ic.q_deg_s;
  x[kR] = kDtr * ic.r_deg_s;
  x[kPhi] = kDtr * ic.phi_deg;
  const double gclat = kDtr * ic.lat_gc_deg, rlon = kDtr * ic.lon_deg;
  const double gamma = kDtr * ic.gamma_deg, psie = kDtr * ic.psi_e_deg;
  const double alpha = kDtr * ic.alpha_deg, beta = kDtr * ic.beta_deg;
  const double vr = ic.v_relative_ft_s;

  // Position, 001066-001116.
  const double singcl = std::sin(gclat), cosgcl = std::cos(gclat);
  const double reh = surface_radius_ft(e, gclat) + ic.altitude_ft;
  const double rloni = rlon + e.omega_rad_s * ic.t_s;
  x[kX] = reh * cosgcl * std::cos(rloni);
  x[kY] = reh * cosgcl * std::sin(rloni);
  x[kZ] = reh * singcl;

  // Inertial velocity, 001120-001146.
  const Vec3 vig{vr * std::cos(gamma) * std::cos(psie),
                 vr * std::cos(gamma) * std::sin(psie) + reh * e.omega_rad_s * cosgcl,
                 -vr * std::sin(gamma)};
  const Vec3 vi = rg_to_inertial(gclat, rloni, vig);
  x[kVx] = vi.x;
  x[kVy] = vi.y;
  x[kVz] = vi.z;

  // Attitude from alpha, beta, phi and the air-relative flight path, 001151-001255.
  const Vec3 vw{vig.x - ic.wind_rg_ft_s.x, vig.y - reh * e.omega_rad_s * cosgcl - ic.wind_rg_ft_s.y,
                vig.z - ic.wind_rg_ft_s.z};
  const double gammaa = std::atan2(-vw.z, std::hypot(vw.x, vw.y));
  const double psia = std::atan2(vw.y, vw.x);
  const double sinphi = std::sin(x[kPhi]), cosphi = std::cos(x[kPhi]);
  const double sinalp = std::sin(alpha), cosalp = std::cos(alpha);
  const double sinbet = std::sin(beta), cosbet = std::cos(beta);
  const double singama = std::sin(gammaa);
  // -sin(gamma_a) = down component of the air-velocity direction = -A sin(theta) +
  // B11 cos(theta), A = cos(alpha)cos(beta): solved for theta (root with the + sign).
  const double b11 = sinphi * sinbet + cosphi * sinalp * cosbet;
  const double b3 = cosalp * cosalp * cosbet * cosbet + b11 * b11;
  const double disc = b3 - singama * singama;
  if (disc < 0.0)
    throw std::invalid_argument(
        "initial conditions: no pitch attitude gives alpha=" + std::to_string(ic.alpha_deg) +
        ", beta=" + std::to_string(ic.beta_deg) + ", phi=" + std::to_string(ic.phi_deg) +
        " deg with an air-relative flight-path angle of " + std::to_string(gammaa / kDtr) + " deg");
  const double b13 = cosalp * cosbet * singama + b11 * std::sqrt(disc);
  x[kTheta] = std::asin(std::fmax(-1.0, std::fmin(1.0, b13 / b3)));
  const double sinthe = std::sin(x[kTheta]), costhe = std::cos(x[kTheta]);
  const double b17 = cosphi * sinbet - sinphi * cosbet * sinalp;
  const double b18 = costhe * cosalp * cosbet + sinthe * b11;
  const double zt = b18 * std::sin(psia) - b17 * std::cos(psia);
  const double zb = b18 * std::cos(psia) + b17 * std::sin(psia);
  x[kPsi] = std::atan2(zt, zb);
  return x;
}

RigidBodyState state_from_geodetic_ic(const EarthModel& e, const GeodeticInitialConditions& ic) {
  RigidBodyState x{};
  const double lat = kDtr * ic.lat_gd_deg, lon = kDtr * ic.lon_deg;
  const double ang = e.omega_rad_s * ic.t_s;
  const Vec3 ecef = ecef_from_geodetic(e, lat, lon, ic.height_ft);
  const Vec3 r = ecef_to_inertial(ecef, ang);
  x[kX] = r.x;
  x[kY] = r.y;
  x[kZ] = r.z;
  const Geocentric gc = geocentric_from_inertial(r);
  const double delta = lat - gc.lat_gc_rad;
  // Earth-relative velocity to RG, add the Earth's rotation, then to inertial axes.
  Vec3 vrg = geodetic_ned_to_rg(ic.v_ned_ft_s, delta);
  vrg.y += gc.radius_ft * e.omega_rad_s * std::cos(gc.lat_gc_rad);
  const Vec3 vi = rg_to_inertial(gc.lat_gc_rad, gc.lon_inertial_rad, vrg);
  x[kVx] = vi.x;
  x[kVy] = vi.y;
  x[kVz] = vi.z;
  const Dcm gd = dcm_from_euler(kDtr * ic.roll_deg, kDtr * ic.pitch_deg, kDtr * ic.yaw_deg);
  const Euler eu = euler_from_dcm(dcm_geodetic_to_rg(gd, delta));
  x[kPhi] = eu.phi_rad;
  x[kTheta] = eu.theta_rad;
  x[kPsi] = eu.psi_rad;
  x[kP] = kDtr * ic.p_deg_s;
  x[kQ] = kDtr * ic.q_deg_s;
  x[kR] = kDtr * ic.r_deg_s;
  return x;
}

}  // namespace arfds::physics
