// Earth constants, gravity and frame conversions against hand calculations.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "models/physics/earth.hpp"
#include "models/physics/frames.hpp"
#include "models/physics/gravity.hpp"

using namespace arfds::physics;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

TEST_CASE("earth presets hold the listing and WGS-84 constants", "[physics][earth]") {
  const EarthModel o = earth_preset("arfds_oblate");
  CHECK(o.equatorial_radius_ft == 20925662.73);
  CHECK(o.polar_radius_ft == 20855024.2);
  CHECK(o.mu_ft3_s2 == 1.407645794e16);
  CHECK(o.j_coef() == Approx(1.5 * 1.082639e-3).epsilon(1e-15));
  CHECK(o.omega_rad_s == 0.729211515e-4);
  const EarthModel s = earth_preset("arfds_spherical");
  CHECK(s.equatorial_radius_ft == 20902910.0);
  CHECK(s.polar_radius_ft == s.equatorial_radius_ft);
  CHECK(s.j_coef() == 0.0);
  CHECK(s.mu_ft3_s2 == 1.407662686e16);
  const EarthModel w = earth_preset("wgs84");
  // b = a (1 - f) = 6356752.314245 m = 20855486.5951 ft.
  CHECK(w.polar_radius_ft * 0.3048 == Approx(6356752.314245).epsilon(1e-12));
  CHECK_THROWS_WITH(earth_preset("mars"), Catch::Contains("unknown earth preset 'mars'"));

  const arfds::YamlNode n = arfds::parse_yaml("{preset: arfds_oblate, j2: 0.0, omega_rad_s: 0.0}");
  const EarthModel c = earth_from_yaml(n, "test.yaml");
  CHECK(c.j2 == 0.0);
  CHECK(c.equatorial_radius_ft == 20925662.73);
  CHECK_THROWS_WITH(earth_from_yaml(arfds::parse_yaml("{preset: wgs84, radius: 3}"), "v.yaml"),
                    Catch::Contains("v.yaml:1:") && Catch::Contains("unknown key 'radius'"));
  CHECK_THROWS_WITH(earth_from_yaml(arfds::parse_yaml("{preset: wgs84, mu_ft3_s2: -1}"), "v.yaml"),
                    Catch::Contains("mu_ft3_s2 must be positive"));
}

TEST_CASE("J2 gravity against hand-computed values", "[physics][gravity]") {
  const EarthModel e = earth_preset("arfds_oblate");
  const double mu = 1.407645794e16, re = 20925662.73, j = 1.5 * 1.082639e-3;
  SECTION("equator, 400 000 ft") {
    const double r = re + 400000.0;
    const auto g = gravity_inertial(e, r, 0, 0);
    // -mu/r^2 (1 + J (RE/r)^2): 1.407645794e16/2.132566273e7^2 = 30.95199..., times
    // 1 + 0.0016239585*(0.98124...)^2.
    const double expected = -mu / (r * r) * (1.0 + j * std::pow(re / r, 2));
    CHECK(g.gx_ft_s2 == Approx(expected).epsilon(1e-14));
    CHECK(g.gx_ft_s2 == Approx(-31.000368).epsilon(1e-7));
    CHECK(g.gy_ft_s2 == 0.0);
    CHECK(g.gz_ft_s2 == 0.0);
  }
  SECTION("north pole surface") {
    const double rp = 20855024.2;
    const auto g = gravity_inertial(e, 0, 0, rp);
    CHECK(g.gz_ft_s2 == Approx(-mu / (rp * rp) * (1.0 - 2.0 * j * std::pow(re / rp, 2))).epsilon(1e-14));
    // mu/RP^2 = 32.364730, 1 - 2 J (RE/RP)^2 = 0.99673004: 32.258899 ft/s^2.
    CHECK(g.gz_ft_s2 == Approx(-32.258899).epsilon(1e-7));
  }
  SECTION("gradient of the J2 potential at 37 deg latitude") {
    // U = -mu/r [1 - J2 (RE/r)^2 (3 sin^2 lat - 1)/2]; g = -grad U, by central differences.
    const double j2 = 1.082639e-3;
    auto U = [&](double x, double y, double z) {
      const double r = std::sqrt(x * x + y * y + z * z);
      const double s = z / r;
      return -mu / r * (1.0 - j2 * (re / r) * (re / r) * (3.0 * s * s - 1.0) / 2.0);
    };
    const double r = re + 250000.0, lat = 37 * kDeg, lon = 20 * kDeg;
    const double x = r * std::cos(lat) * std::cos(lon), y = r * std::cos(lat) * std::sin(lon),
                 z = r * std::sin(lat);
    const double d = 10.0;
    const auto g = gravity_inertial(e, x, y, z);
    CHECK(g.gx_ft_s2 == Approx(-(U(x + d, y, z) - U(x - d, y, z)) / (2 * d)).epsilon(1e-7));
    CHECK(g.gy_ft_s2 == Approx(-(U(x, y + d, z) - U(x, y - d, z)) / (2 * d)).epsilon(1e-7));
    CHECK(g.gz_ft_s2 == Approx(-(U(x, y, z + d) - U(x, y, z - d)) / (2 * d)).epsilon(1e-7));
  }
  SECTION("NESC case 1 local gravity (CASES.md 2.5): 32.10653595 ft/s^2") {
    const EarthModel w = earth_preset("wgs84");
    const auto g = gravity_inertial(w, w.equatorial_radius_ft + 30000.0, 0, 0);
    CHECK(-g.gx_ft_s2 == Approx(32.1065359519).epsilon(1e-10));
  }
  SECTION("spherical earth: inverse square") {
    const EarthModel s = earth_preset("arfds_spherical");
    const auto g = gravity_inertial(s, 3e6, 4e6, 2.0e7);
    const double r = std::sqrt(9e12 + 16e12 + 4e14);
    CHECK(g.gz_ft_s2 == Approx(-1.407662686e16 * 2.0e7 / (r * r * r)).epsilon(1e-14));
  }
}

TEST_CASE("direction cosines and Euler angles", "[physics][frames]") {
  // psi = 90 deg: body x points east, body y south, z down.
  const Dcm c = dcm_from_euler(0, 0, 90 * kDeg);
  CHECK(c.l1 == Approx(0).margin(1e-15));
  CHECK(c.l2 == Approx(1));
  CHECK(c.m1 == Approx(-1));
  CHECK(c.n3 == Approx(1));
  // theta = 30 deg nose up: body x = (cos30, 0, -sin30) in NED.
  const Dcm t = dcm_from_euler(0, 30 * kDeg, 0);
  CHECK(t.l1 == Approx(std::sqrt(3) / 2));
  CHECK(t.l3 == Approx(-0.5));
  // A general attitude: orthonormal, and the Euler angles come back.
  const Dcm g = dcm_from_euler(-15 * kDeg, 40 * kDeg, 156 * kDeg);
  CHECK(g.l1 * g.m1 + g.l2 * g.m2 + g.l3 * g.m3 == Approx(0).margin(1e-15));
  CHECK(g.n1 * g.n1 + g.n2 * g.n2 + g.n3 * g.n3 == Approx(1).epsilon(1e-15));
  const Euler e = euler_from_dcm(g);
  CHECK(e.phi_rad == Approx(-15 * kDeg).epsilon(1e-14));
  CHECK(e.theta_rad == Approx(40 * kDeg).epsilon(1e-14));
  CHECK(e.psi_rad == Approx(156 * kDeg).epsilon(1e-14));
  const Vec3 v{100, -20, 7};
  const Vec3 b = body_to_rg(g, rg_to_body(g, v));
  CHECK(b.x == Approx(100).epsilon(1e-14));
  CHECK(b.y == Approx(-20).epsilon(1e-14));
  CHECK(b.z == Approx(7).epsilon(1e-13));
}

TEST_CASE("inertial, RG, Earth-fixed and geodetic conversions", "[physics][frames]") {
  // At lat 0, lon 0 the inertial X axis (outward) is RG "up": down = -X; east = +Y.
  Vec3 v = inertial_to_rg(0, 0, {1, 0, 0});
  CHECK(v.z == Approx(-1));
  v = inertial_to_rg(0, 0, {0, 1, 0});
  CHECK(v.y == Approx(1));
  // At the north pole (lat 90), north is -X for lon 0 and down is -Z.
  v = inertial_to_rg(90 * kDeg, 0, {-1, 0, 0});
  CHECK(v.x == Approx(1));
  v = inertial_to_rg(90 * kDeg, 0, {0, 0, -1});
  CHECK(v.z == Approx(1));
  const Vec3 w = rg_to_inertial(0.3, -2.1, inertial_to_rg(0.3, -2.1, {3, -4, 5}));
  CHECK(w.x == Approx(3));
  CHECK(w.y == Approx(-4));
  CHECK(w.z == Approx(5));

  const EarthModel e = earth_preset("wgs84");
  // Geocentric latitude of the 45 deg geodetic surface point: atan((1-e2) tan 45) =
  // atan(0.99330562) = 44.80757 deg (WGS-84, e2 = 0.00669438).
  CHECK(geocentric_latitude_of_surface(e, 45 * kDeg) / kDeg == Approx(44.807576).epsilon(1e-7));
  // Surface point at 45 deg: N = a / sqrt(1 - e2/2); x = N cos45, z = N (1-e2) sin45.
  const double e2 = 0.00669437999014;
  const double a = 6378137.0 / 0.3048;
  const double n = a / std::sqrt(1 - e2 / 2);
  const Vec3 p = ecef_from_geodetic(e, 45 * kDeg, 0, 0);
  CHECK(p.x == Approx(n * std::sqrt(0.5)).epsilon(1e-12));
  CHECK(p.z == Approx(n * (1 - e2) * std::sqrt(0.5)).epsilon(1e-11));
  for (double lat : {-89.9, -60.0, -1.0, 0.0, 12.0, 47.84, 89.99}) {
    for (double h : {-1000.0, 0.0, 30000.0, 400000.0, 1e7}) {
      const Vec3 r = ecef_from_geodetic(e, lat * kDeg, 17.2 * kDeg, h);
      const Geodetic g = geodetic_from_ecef(e, r);
      CHECK(g.lat_gd_rad / kDeg == Approx(lat).margin(1e-12));
      CHECK(g.height_ft == Approx(h).margin(1e-6));
      CHECK(g.lon_rad / kDeg == Approx(17.2).epsilon(1e-13));
    }
  }
  // Listing altitude: on the ellipsoid surface at geocentric latitude 60 deg, HA = 0.
  const EarthModel o = earth_preset("arfds_oblate");
  const double rs = surface_radius_ft(o, 60 * kDeg);
  // R_s = RE / sqrt(1 + ((RE/RP)^2 - 1) sin^2 60) with (RE/RP)^2 - 1 =
  // 0.0067846: 20925662.73 / sqrt(1.0050884) = 20872616.75 ft.
  CHECK(rs == Approx(20872616.75).epsilon(1e-9));
  CHECK(listing_altitude_ft(o, rs + 1234.5, 60 * kDeg) == Approx(1234.5).epsilon(1e-9));
  // Earth rotation: after a quarter turn, inertial Y is Earth-fixed -X... (x_e = R(-ang) x_i).
  const Vec3 q = inertial_to_ecef({0, 1, 0}, kPi / 2);
  CHECK(q.x == Approx(1));
  CHECK(q.y == Approx(0).margin(1e-15));
  // Geocentric -> geodetic NED: down rotated toward north by delta.
  const Vec3 d = rg_to_geodetic_ned({0, 0, 1}, 0.01);
  CHECK(d.x == Approx(std::sin(0.01)));
  CHECK(d.z == Approx(std::cos(0.01)));
  CHECK(wrap_pi(3 * kPi + 0.1) == Approx(-kPi + 0.1));
  CHECK(wrap_pi(-0.5) == -0.5);
}

TEST_CASE("latitude and longitude trigonometry from the position vector", "[physics][frames]") {
  // The sines and cosines geocentric_trig_from_inertial takes from x, y, z agree with sin/cos
  // of the angles geocentric_from_inertial returns, to rounding (a few 1e-16), at every
  // octant and on the polar axis.
  constexpr double kUlps = 4e-16;
  for (double lat : {-90.0, -89.999, -47.84, -1e-9, 0.0, 12.0, 47.84, 89.9999, 90.0}) {
    for (double lon : {-180.0, -135.0, -90.0, -17.2, 0.0, 17.2, 90.0, 120.5, 179.99}) {
      const double r = 21.0e6;
      const Vec3 p{r * std::cos(lat * kDeg) * std::cos(lon * kDeg),
                   r * std::cos(lat * kDeg) * std::sin(lon * kDeg), r * std::sin(lat * kDeg)};
      const GeocentricTrig gt = geocentric_trig_from_inertial(p);
      const LatLonTrig& t = gt.trig;
      const Geocentric g = geocentric_from_inertial(p);
      INFO("lat " << lat << " lon " << lon);
      CHECK(gt.radius_ft == g.radius_ft);
      CHECK(gt.rho_ft == Approx(r * std::cos(lat * kDeg)).margin(1e-8));
      CHECK(t.sin_lat == Approx(std::sin(g.lat_gc_rad)).margin(kUlps));
      CHECK(t.cos_lat == Approx(std::cos(g.lat_gc_rad)).margin(kUlps));
      CHECK(t.sin_lon == Approx(std::sin(g.lon_inertial_rad)).margin(kUlps));
      CHECK(t.cos_lon == Approx(std::cos(g.lon_inertial_rad)).margin(kUlps));
      // The conversions with the trigonometry given agree with those from the angles.
      const Vec3 v{7000.0, -2500.0, 300.0};
      const Vec3 a = inertial_to_rg(t, v), b = inertial_to_rg(g.lat_gc_rad, g.lon_inertial_rad, v);
      const Vec3 c = rg_to_inertial(t, v), d = rg_to_inertial(g.lat_gc_rad, g.lon_inertial_rad, v);
      constexpr double kFt = 1e-11;  // a few ulps of |v| = 7.4e3 ft/s
      CHECK(a.x == Approx(b.x).margin(kFt));
      CHECK(a.y == Approx(b.y).margin(kFt));
      CHECK(a.z == Approx(b.z).margin(kFt));
      CHECK(c.x == Approx(d.x).margin(kFt));
      CHECK(c.y == Approx(d.y).margin(kFt));
      CHECK(c.z == Approx(d.z).margin(kFt));
    }
  }
  // On the polar axis the longitude is atan2's: 0 for x = +0, pi for x = -0.
  const LatLonTrig t = geocentric_trig_from_inertial({0.0, 0.0, 2.0e7}).trig;
  CHECK(t.sin_lat == 1.0);
  CHECK(t.cos_lat == 0.0);
  CHECK(t.sin_lon == 0.0);
  CHECK(t.cos_lon == 1.0);
  CHECK(geocentric_trig_from_inertial({-0.0, 0.0, -2.0e7}).trig.cos_lon == -1.0);
  // The surface radius from sin(lat) is the one from the angle (same sine, same value).
  const EarthModel o = earth_preset("arfds_oblate");
  CHECK(surface_radius_from_sin_ft(o, std::sin(60 * kDeg)) == surface_radius_ft(o, 60 * kDeg));
  // The direction cosines from given sines and cosines are those of dcm_from_euler.
  const double f = -15 * kDeg, th = 40 * kDeg, ps = 156 * kDeg;
  const Dcm x = dcm_from_euler(f, th, ps);
  const Dcm y = dcm_from_euler_trig(std::sin(f), std::cos(f), std::sin(th), std::cos(th),
                                    std::sin(ps), std::cos(ps));
  CHECK(x.l1 == y.l1);
  CHECK(x.m2 == y.m2);
  CHECK(x.n1 == y.n1);
  CHECK(x.n3 == y.n3);
}
