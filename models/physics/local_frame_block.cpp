// local_frame_kinematics: frames and rates a vehicle engineer reads off a 6-DOF run, from the
// rigid body's inertial body rates and its geodetic outputs (NESC convention, CASES.md 2.3:
// geodetic latitude, longitude, height, Earth-relative velocity in geodetic north-east-down,
// Euler angles 3-2-1 from geodetic NED to body).
//   transport rate   w_n/e (NED)  = (lon_dot cos(lat), -lat_dot, -lon_dot sin(lat)),
//                    lat_dot = vN/(M + h), lon_dot = vE/((N + h) cos(lat)) (M, N: the
//                    ellipsoid's meridian and prime-vertical radii)
//   Earth rate       w_e/i (NED)  = (Omega cos(lat), 0, -Omega sin(lat))
//   body rates       w_b/e = w_b/i - C_bn w_e/i;  w_b/n = w_b/i - C_bn (w_e/i + w_n/e)
//   flight path      gamma = atan2(-vD, hypot(vN, vE)), heading chi = atan2(vE, vN), in the
//                    geodetic NED and in the geocentric one (down toward the Earth's centre)
// Ellipsoid and rotation rate are parameters (default WGS-84, the NESC cases' Earth).
#include <cmath>
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
namespace {
constexpr double kDtr = M_PI / 180.0;
constexpr const char* kIn[] = {"p_rad_s", "q_rad_s", "r_rad_s", "lat_gd_deg", "lon_deg", "height_ft",
                               "vn_ft_s", "ve_ft_s", "vd_ft_s", "roll_deg", "pitch_deg", "yaw_deg"};
constexpr const char* kOut[] = {"p_e_rad_s", "q_e_rad_s", "r_e_rad_s",      // body rel. Earth, body axes
                                "p_n_rad_s", "q_n_rad_s", "r_n_rad_s",      // body rel. local geodetic NED
                                "wne_n_rad_s", "wne_e_rad_s", "wne_d_rad_s",  // NED rel. Earth, in NED
                                "wni_n_rad_s", "wni_e_rad_s", "wni_d_rad_s",  // NED rel. inertial, in NED
                                "gamma_gd_deg", "chi_gd_deg", "gamma_gc_deg", "chi_gc_deg", "lat_gc_deg"};
constexpr const char* kOutUnit[] = {"rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s",
                                    "rad/s", "rad/s", "rad/s", "deg", "deg", "deg", "deg", "deg"};

class LocalFrameKinematics final : public Block {
 public:
  explicit LocalFrameKinematics(BlockSetup& s) {
    for (std::size_t i = 0; i < 12; ++i) in_[i] = s.input(kIn[i]);
    for (std::size_t i = 0; i < 17; ++i) out_[i] = s.output(kOut[i], SigType::Real, kOutUnit[i]);
    a_ = s.param("equatorial_radius_ft");
    finv_ = s.param("flattening_inverse");
    omega_ = s.param("omega_rad_s");
    s.output_depends_on(OutputDependence::InputsOnly);
  }
  void output(Context& c) const override {
    double u[12];
    for (std::size_t i = 0; i < 12; ++i) u[i] = in(c, in_[i]);
    const double lat = u[3] * kDtr, h = u[5], vn = u[6], ve = u[7], vd = u[8];
    const double finv = param(c, finv_), a = param(c, a_), om = param(c, omega_);
    const double f = finv > 0.0 ? 1.0 / finv : 0.0, e2 = f * (2.0 - f);
    const double sl = std::sin(lat), cl = std::cos(lat);
    const double w = 1.0 - e2 * sl * sl;
    const double rn = a / std::sqrt(w), rm = a * (1.0 - e2) / (w * std::sqrt(w));
    // At a pole longitude is undefined and its rate unbounded: taken as 0 there (the
    // NESC Euler angles are singular there too).
    const double lat_dot = vn / (rm + h), lon_dot = std::fabs(cl) > 1e-12 ? ve / ((rn + h) * cl) : 0.0;
    const double wne[3] = {lon_dot * cl, -lat_dot, -lon_dot * sl};
    const double wei[3] = {om * cl, 0.0, -om * sl};
    // C_bn: 3-2-1 Euler angles from NED to body.
    const double ph = u[9] * kDtr, th = u[10] * kDtr, ps = u[11] * kDtr;
    const double sp = std::sin(ph), cp = std::cos(ph), st = std::sin(th), ct = std::cos(th), ss = std::sin(ps), cs = std::cos(ps);
    const double C[3][3] = {{ct * cs, ct * ss, -st},
                            {sp * st * cs - cp * ss, sp * st * ss + cp * cs, sp * ct},
                            {cp * st * cs + sp * ss, cp * st * ss - sp * cs, cp * ct}};
    double ye[3], yn[3];
    for (int i = 0; i < 3; ++i) {
      double be = 0, bn = 0;
      for (int j = 0; j < 3; ++j) {
        be += C[i][j] * wei[j];
        bn += C[i][j] * (wei[j] + wne[j]);
      }
      ye[i] = u[i] - be;
      yn[i] = u[i] - bn;
    }
    // Geocentric latitude of the point, and the velocity in geocentric NED: the two frames
    // differ by a rotation about East by d = lat_gd - lat_gc.
    const double zr = (rn * (1.0 - e2) + h) * sl, rr = (rn + h) * cl;
    const double lat_gc = std::atan2(zr, rr), d = lat - lat_gc;
    const double vn_gc = vn * std::cos(d) - vd * std::sin(d), vd_gc = vn * std::sin(d) + vd * std::cos(d);
    const double v[17] = {ye[0], ye[1], ye[2], yn[0], yn[1], yn[2], wne[0], wne[1], wne[2],
                          wne[0] + wei[0], wne[1] + wei[1], wne[2] + wei[2],
                          std::atan2(-vd, std::hypot(vn, ve)) / kDtr, std::atan2(ve, vn) / kDtr,
                          std::atan2(-vd_gc, std::hypot(vn_gc, ve)) / kDtr, std::atan2(ve, vn_gc) / kDtr, lat_gc / kDtr};
    for (std::size_t i = 0; i < 17; ++i) out(c, out_[i], v[i]);
  }
 private:
  std::uint32_t in_[12] = {}, out_[17] = {};
  std::uint32_t a_ = 0, finv_ = 0, omega_ = 0;
};
}  // namespace
ARFDS_REGISTER_BLOCK(LocalFrameKinematics, "local_frame_kinematics",
    "Earth-relative and local-geodetic body rates, the local frame's rotation rates, geodetic and geocentric "
    "flight-path angle and heading, from the rigid body's inertial rates and geodetic outputs",
    (std::vector<ParamDoc>{pd::run("equatorial_radius_ft", "ft", "ellipsoid equatorial radius (WGS-84)", 20925646.32546),
                           pd::run("flattening_inverse", "-", "1/f of the ellipsoid (WGS-84; 0 = sphere)", 298.257223563),
                           pd::run("omega_rad_s", "rad/s", "Earth's rotation rate (WGS-84)", 7.292115e-5)}),
    (std::vector<std::string>{"p_rad_s", "q_rad_s", "r_rad_s (inertial body rates)", "lat_gd_deg", "lon_deg", "height_ft",
                              "vn_ft_s", "ve_ft_s", "vd_ft_s (Earth-relative, geodetic NED)",
                              "roll_deg", "pitch_deg", "yaw_deg (Euler 3-2-1 from geodetic NED)"}),
    (std::vector<std::string>{"p_e_rad_s, q_e_rad_s, r_e_rad_s (body rel. Earth)", "p_n_rad_s, q_n_rad_s, r_n_rad_s (body rel. local NED)",
                              "wne_{n,e,d}_rad_s (NED rel. Earth, in NED)", "wni_{n,e,d}_rad_s (NED rel. inertial)",
                              "gamma_gd_deg, chi_gd_deg, gamma_gc_deg, chi_gc_deg, lat_gc_deg"}))
}  // namespace arfds
