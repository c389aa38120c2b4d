// Axis systems of appendix C and the conversions between them.
//  inertial (I):          X, Y in the equator, X through longitude 0 at t = 0, Z north pole.
//  Earth-fixed (ECEF):    the inertial axes turned by omega*t about Z.
//  relative geocentric (RG): local north, east, down along the geocentric radius at the
//                         vehicle (the listing's XRG, YRG, ZRG); Euler angles phi, theta,
//                         psi of the state are body relative to these axes.
//  geodetic NED:          north, east, down along the ellipsoid normal (NESC check cases).
//  body:                  x forward, y right, z down.
#pragma once

#include "models/physics/earth.hpp"

namespace arfds::physics {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// Direction cosines of the body axes in RG axes (001475-001517): l = body x, m = body y,
// n = body z, each as (north, east, down) components. Row form of the RG->body matrix.
struct Dcm {
  double l1, l2, l3, m1, m2, m3, n1, n2, n3;
};
Dcm dcm_from_euler(double phi_rad, double theta_rad, double psi_rad);
// The same from sines and cosines the caller already has (the equations of motion need
// those of phi and theta for the Euler rates too).
Dcm dcm_from_euler_trig(double sin_phi, double cos_phi, double sin_theta, double cos_theta,
                        double sin_psi, double cos_psi);
Vec3 rg_to_body(const Dcm& c, const Vec3& v);  // u_b = V.l, v_b = V.m, w_b = V.n
Vec3 body_to_rg(const Dcm& c, const Vec3& v);
struct Euler {
  double phi_rad, theta_rad, psi_rad;
};
Euler euler_from_dcm(const Dcm& c);  // 3-2-1, theta in [-pi/2, pi/2]

// Inertial <-> RG for a point at geocentric latitude lat_gc and inertial longitude lon_i
// (001447-001461 and their inverse 001131-001146).
Vec3 inertial_to_rg(double lat_gc_rad, double lon_inertial_rad, const Vec3& v);
Vec3 rg_to_inertial(double lat_gc_rad, double lon_inertial_rad, const Vec3& v);
// The same from the sines and cosines of the latitude and longitude.
struct LatLonTrig {
  double sin_lat, cos_lat, sin_lon, cos_lon;
};
Vec3 inertial_to_rg(const LatLonTrig& t, const Vec3& v);
Vec3 rg_to_inertial(const LatLonTrig& t, const Vec3& v);

// Geocentric position from inertial coordinates (001342, 001404, 001416).
struct Geocentric {
  double radius_ft, lat_gc_rad, lon_inertial_rad;
};
Geocentric geocentric_from_inertial(const Vec3& r_ft);
// The sines and cosines of lat_gc and lon_i, taken from the position vector (sin lat =
// z/r, cos lat = rho/r, sin lon = y/rho, cos lon = x/rho with rho = |(x, y)|): the same
// values as sin/cos of the angles but for rounding, without four libm calls. On the polar
// axis the longitude is atan2's there: 0 for x = +0, pi for x = -0.
struct GeocentricTrig {
  double radius_ft;  // REH
  double rho_ft;     // |(x, y)|
  LatLonTrig trig;
};
GeocentricTrig geocentric_trig_from_inertial(const Vec3& r_ft);

// Radius of the ellipsoid at geocentric latitude (R_s, 001436) and the listing's altitude
// HA = REH - R_s, measured along the geocentric radius (001445).
double surface_radius_ft(const EarthModel& e, double lat_gc_rad);
double surface_radius_from_sin_ft(const EarthModel& e, double sin_lat_gc);
double listing_altitude_ft(const EarthModel& e, double radius_ft, double lat_gc_rad);

// Geodetic latitude and height above the ellipsoid from Earth-fixed coordinates (exact to
// well below a micrometre: Newton iteration on the geodetic latitude), and the inverse.
struct Geodetic {
  double lat_gd_rad, lon_rad, height_ft;
};
Geodetic geodetic_from_ecef(const EarthModel& e, const Vec3& r_ft);
Vec3 ecef_from_geodetic(const EarthModel& e, double lat_gd_rad, double lon_rad, double height_ft);

// Geocentric latitude of the surface point at geodetic latitude (tan lat_gc = (1-e2) tan lat_gd).
double geocentric_latitude_of_surface(const EarthModel& e, double lat_gd_rad);

// Inertial <-> Earth-fixed: the Earth has turned omega*t since t = 0.
Vec3 inertial_to_ecef(const Vec3& v, double earth_angle_rad);
Vec3 ecef_to_inertial(const Vec3& v, double earth_angle_rad);

// RG (geocentric NED) <-> geodetic NED at the same point: a rotation about east by
// delta = lat_gd - lat_gc.
Vec3 rg_to_geodetic_ned(const Vec3& v, double delta_rad);
Vec3 geodetic_ned_to_rg(const Vec3& v, double delta_rad);
// Body attitude relative to geodetic NED from the RG direction cosines, and back.
Dcm dcm_rg_to_geodetic(const Dcm& body_in_rg, double delta_rad);
Dcm dcm_geodetic_to_rg(const Dcm& body_in_gd, double delta_rad);

// Angle wrapping of the state angles (001265-001315).
double wrap_pi(double a_rad);

}  // namespace arfds::physics
