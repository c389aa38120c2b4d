#include "models/physics/frames.hpp"

#include <cmath>
#include <numbers>

namespace arfds::physics {

Dcm dcm_from_euler(double phi, double theta, double psi) {
  return dcm_from_euler_trig(std::sin(phi), std::cos(phi), std::sin(theta), std::cos(theta),
                             std::sin(psi), std::cos(psi));
}

Dcm dcm_from_euler_trig(double sf, double cf, double st, double ct, double ss, double cs) {
  Dcm c;
  c.l1 = cs * ct;
  c.l2 = ss * ct;
  c.l3 = -st;
  c.m1 = cs * st * sf - ss * cf;
  c.m2 = ss * st * sf + cs * cf;
  c.m3 = ct * sf;
  c.n1 = cs * st * cf + ss * sf;
  c.n2 = ss * st * cf - cs * sf;
  c.n3 = ct * cf;
  return c;
}

Vec3 rg_to_body(const Dcm& c, const Vec3& v) {
  return {v.x * c.l1 + v.y * c.l2 + v.z * c.l3, v.x * c.m1 + v.y * c.m2 + v.z * c.m3,
          v.x * c.n1 + v.y * c.n2 + v.z * c.n3};
}
Vec3 body_to_rg(const Dcm& c, const Vec3& v) {
  return {c.l1 * v.x + c.m1 * v.y + c.n1 * v.z, c.l2 * v.x + c.m2 * v.y + c.n2 * v.z,
          c.l3 * v.x + c.m3 * v.y + c.n3 * v.z};
}

Euler euler_from_dcm(const Dcm& c) {
  const double s = std::fmax(-1.0, std::fmin(1.0, -c.l3));
  return {std::atan2(c.m3, c.n3), std::asin(s), std::atan2(c.l2, c.l1)};
}

Vec3 inertial_to_rg(double lat, double lon, const Vec3& v) {
  return inertial_to_rg({std::sin(lat), std::cos(lat), std::sin(lon), std::cos(lon)}, v);
}
Vec3 rg_to_inertial(double lat, double lon, const Vec3& v) {
  return rg_to_inertial({std::sin(lat), std::cos(lat), std::sin(lon), std::cos(lon)}, v);
}
Vec3 inertial_to_rg(const LatLonTrig& t, const Vec3& v) {
  const double sl = t.sin_lat, cl = t.cos_lat, so = t.sin_lon, co = t.cos_lon;
  return {-v.x * sl * co - v.y * sl * so + v.z * cl, -v.x * so + v.y * co,
          -v.x * cl * co - v.y * cl * so - v.z * sl};
}
Vec3 rg_to_inertial(const LatLonTrig& t, const Vec3& v) {
  const double sl = t.sin_lat, cl = t.cos_lat, so = t.sin_lon, co = t.cos_lon;
  return {-v.x * sl * co - v.y * so - v.z * cl * co, -v.x * sl * so + v.y * co - v.z * cl * so,
          v.x * cl - v.z * sl};
}

Geocentric geocentric_from_inertial(const Vec3& r) {
  const double reh = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  return {reh, std::asin(r.z / reh), std::atan2(r.y, r.x)};
}
GeocentricTrig geocentric_trig_from_inertial(const Vec3& r) {
  GeocentricTrig g;
  g.radius_ft = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  g.rho_ft = std::sqrt(r.x * r.x + r.y * r.y);
  g.trig.sin_lat = r.z / g.radius_ft;  // the asin argument itself
  g.trig.cos_lat = g.rho_ft / g.radius_ft;
  if (g.rho_ft > 0.0) {
    g.trig.sin_lon = r.y / g.rho_ft;
    g.trig.cos_lon = r.x / g.rho_ft;
  } else {  // on the polar axis
    g.trig.sin_lon = 0.0;
    g.trig.cos_lon = std::copysign(1.0, r.x);
  }
  return g;
}

double surface_radius_ft(const EarthModel& e, double lat_gc) {
  return surface_radius_from_sin_ft(e, std::sin(lat_gc));
}
double surface_radius_from_sin_ft(const EarthModel& e, double s) {
  return e.equatorial_radius_ft / std::sqrt(1.0 + e.rerpmi() * s * s);
}
double listing_altitude_ft(const EarthModel& e, double radius_ft, double lat_gc) {
  return radius_ft - surface_radius_ft(e, lat_gc);
}

Geodetic geodetic_from_ecef(const EarthModel& e, const Vec3& r) {
  const double a = e.equatorial_radius_ft;
  const double e2 = e.e2();
  const double rho = std::hypot(r.x, r.y);
  const double lon = std::atan2(r.y, r.x);
  // Newton iteration on f(phi) = rho*sin(phi) - z*cos(phi) - a*e2*sin(phi)*cos(phi)/W = 0
  // (the point lies on the normal through the surface point at phi); it starts from the
  // geocentric-corrected guess and converges in 2-3 steps at any height above ~-a/2.
  double phi = std::atan2(r.z, rho * (1.0 - e2));
  for (int i = 0; i < 8; ++i) {
    const double s = std::sin(phi), c = std::cos(phi);
    const double w = std::sqrt(1.0 - e2 * s * s);
    const double f = rho * s - r.z * c - a * e2 * s * c / w;
    const double df = rho * c + r.z * s -
                      a * e2 * ((c * c - s * s) / w + e2 * s * s * c * c / (w * w * w));
    const double step = f / df;
    phi -= step;
    if (std::abs(step) < 1e-15) break;
  }
  const double s = std::sin(phi), c = std::cos(phi);
  const double n = a / std::sqrt(1.0 - e2 * s * s);
  // Height along the normal; the form below is well conditioned at every latitude.
  const double h = rho * c + r.z * s - a * a / n;
  return {phi, lon, h};
}

Vec3 ecef_from_geodetic(const EarthModel& e, double lat, double lon, double h) {
  const double e2 = e.e2();
  const double s = std::sin(lat), c = std::cos(lat);
  const double n = e.equatorial_radius_ft / std::sqrt(1.0 - e2 * s * s);
  return {(n + h) * c * std::cos(lon), (n + h) * c * std::sin(lon), (n * (1.0 - e2) + h) * s};
}

double geocentric_latitude_of_surface(const EarthModel& e, double lat_gd) {
  return std::atan2((1.0 - e.e2()) * std::sin(lat_gd), std::cos(lat_gd));
}

Vec3 inertial_to_ecef(const Vec3& v, double ang) {
  const double c = std::cos(ang), s = std::sin(ang);
  return {c * v.x + s * v.y, -s * v.x + c * v.y, v.z};
}
Vec3 ecef_to_inertial(const Vec3& v, double ang) {
  const double c = std::cos(ang), s = std::sin(ang);
  return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}

// N(lat+d) = cos d N + sin d D and D(lat+d) = cos d D - sin d N (d/dlat N = D).
Vec3 rg_to_geodetic_ned(const Vec3& v, double d) {
  const double c = std::cos(d), s = std::sin(d);
  return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}
Vec3 geodetic_ned_to_rg(const Vec3& v, double d) { return rg_to_geodetic_ned(v, -d); }

namespace {
Dcm rotate_rows(const Dcm& c, double d) {
  // Each body axis (a row l, m, n) is re-expressed in the rotated local axes.
  const Vec3 l = rg_to_geodetic_ned({c.l1, c.l2, c.l3}, d);
  const Vec3 m = rg_to_geodetic_ned({c.m1, c.m2, c.m3}, d);
  const Vec3 n = rg_to_geodetic_ned({c.n1, c.n2, c.n3}, d);
  return {l.x, l.y, l.z, m.x, m.y, m.z, n.x, n.y, n.z};
}
}  // namespace
Dcm dcm_rg_to_geodetic(const Dcm& c, double d) { return rotate_rows(c, d); }
Dcm dcm_geodetic_to_rg(const Dcm& c, double d) { return rotate_rows(c, -d); }

double wrap_pi(double a) {
  constexpr double pi = std::numbers::pi;
  if (std::abs(a) <= pi) return a;
  a = std::remainder(a, 2.0 * pi);  // exact in floating point
  return a;
}

}  // namespace arfds::physics
