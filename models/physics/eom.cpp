#include "models/physics/eom.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/kernel/batch_math.hpp"

namespace arfds::physics {

MassProperties MassProperties::from(double mass, double ex, double ey, double ez, double exy,
                                    double exz, double eyz) {
  if (!(mass > 0) || !std::isfinite(mass))
    throw std::invalid_argument("rigid body: mass must be positive, got " + std::to_string(mass));
  MassProperties m;
  m.mass_slug = mass;
  m.ixx = ex; m.iyy = ey; m.izz = ez; m.ixy = exy; m.ixz = exz; m.iyz = eyz;
  // 000672-000721. TERMC is garbled in the scan ("TERM=EXY*EZ+EXZ*EXZ"); it is the (1,3)
  // cofactor of [I], EXY*EYZ + EXZ*EY, the only value that makes DET*[I]^-1 the adjugate.
  m.terma = ey * ez - eyz * eyz;
  m.termb = exy * ez + exz * eyz;
  m.termc = exy * eyz + exz * ey;
  m.termd = ex * ez - exz * exz;
  m.terme = ex * eyz + exz * exy;
  m.termf = ex * ey - exy * exy;
  const double det = ex * m.terma - exy * m.termb - exz * m.termc;
  // Positive definite: leading principal minors ex, termf, det all > 0.
  if (!(ex > 0) || !(m.termf > 0) || !(det > 0) || !std::isfinite(det))
    throw std::invalid_argument("rigid body: inertia matrix is not positive definite (Ixx=" +
                                std::to_string(ex) + ", Iyy=" + std::to_string(ey) +
                                ", Izz=" + std::to_string(ez) + ", Ixy=" + std::to_string(exy) +
                                ", Ixz=" + std::to_string(exz) + ", Iyz=" + std::to_string(eyz) +
                                " slug ft^2)");
  m.deti = 1.0 / det;
  return m;
}

void compute_kinematics(const EarthModel& e, const RigidBodyState& x, double t,
                        const Vec3& wind_const, const WindProfile* profile, Kinematics& k) {
  // The angles of a pass in three batches of four (engine/kernel/batch_math.hpp): sin and cos of
  // the Euler angles; then GCLAT, RLONI, GAMMA, PSIE from the position and Earth-relative
  // velocity; then ALPHA and BETA from the body-axis air velocity.
  batch_math::Lanes euler{x[kPhi], x[kTheta], x[kPsi], 0.0}, se, ce;
  batch_math::sincos(euler, se, ce);
  k.sin_phi = se[0];
  k.cos_phi = ce[0];
  k.sin_theta = se[1];
  k.cos_theta = ce[1];
  // Guard (docs/hardening.md): theta = 90 deg, the Euler singularity, keeps
  // |cos theta| >= 1e-10 as a divisor so the run stays finite.
  const double cos_theta_d = k.cos_theta >= 0.0 ? std::fmax(k.cos_theta, 1e-10) : std::fmin(k.cos_theta, -1e-10);
  k.tan_theta = k.sin_theta / cos_theta_d;
  k.dcm = dcm_from_euler_trig(k.sin_phi, k.cos_phi, k.sin_theta, k.cos_theta, se[2],
                              ce[2]);  // 001475-001517

  const Vec3 r{x[kX], x[kY], x[kZ]};
  // 001342-001416. sin/cos of GCLAT and RLONI come from the position vector (z/REH, ...),
  // not from the angles: equal but for rounding, four libm calls fewer.
  const GeocentricTrig gc = geocentric_trig_from_inertial(r);
  k.radius_ft = gc.radius_ft;
  k.lat_lon_trig = gc.trig;
  const LatLonTrig& tr = k.lat_lon_trig;
  const double cosgcl = tr.cos_lat, singcl = tr.sin_lat;
  k.altitude_ft = k.radius_ft - surface_radius_from_sin_ft(e, singcl);  // 001436-001445
  k.gravity = gravity_inertial(e, r.x, r.y, r.z);

  const Vec3 vig = inertial_to_rg(tr, {x[kVx], x[kVy], x[kVz]});
  k.v_rg_ft_s = {vig.x, vig.y - k.radius_ft * e.omega_rad_s * cosgcl, vig.z};  // 001466-001474
  const Vec3& vr = k.v_rg_ft_s;
  // GCLAT = ASIN(Z*REHI) (001404) as ATAN2(Z, |(X, Y)|), the same angle; RLONI (001416);
  // GAMMA (001613); 001625 prints ATAN2(VYRG,VXIG) for PSIE, and VXIG = VXRG (001466).
  // |(VXRG, VYRG)| by sqrt: no overflow or underflow to guard against at these magnitudes.
  const double v_horizontal = std::sqrt(vr.x * vr.x + vr.y * vr.y);
  batch_math::Lanes ay{r.z, r.y, -vr.z, vr.y}, ax{gc.rho_ft, r.x, v_horizontal, vr.x}, ang;
  batch_math::atan2(ay, ax, ang);
  k.lat_gc_rad = ang[0];
  k.lon_inertial_rad = ang[1];
  k.gamma_rad = ang[2];
  k.psi_e_rad = ang[3];
  k.lon_rad = wrap_pi(k.lon_inertial_rad - e.omega_rad_s * t);  // 001425

  k.wind_rg_ft_s = wind_const;
  if (profile != nullptr && !profile->empty()) {
    const Vec3 w = profile->at(k.altitude_ft);
    k.wind_rg_ft_s = {wind_const.x + w.x, wind_const.y + w.y, wind_const.z + w.z};
  }
  k.v_air_rg_ft_s = {k.v_rg_ft_s.x - k.wind_rg_ft_s.x, k.v_rg_ft_s.y - k.wind_rg_ft_s.y,
                     k.v_rg_ft_s.z - k.wind_rg_ft_s.z};                      // 001521-001525
  k.v_air_body_ft_s = rg_to_body(k.dcm, k.v_air_rg_ft_s);                    // 001527-001543
  const Vec3& b = k.v_air_body_ft_s;
  k.airspeed_ft_s = std::sqrt(b.x * b.x + b.y * b.y + b.z * b.z);
  k.v_relative_ft_s = std::sqrt(vr.x * vr.x + vr.y * vr.y + vr.z * vr.z);
  k.v_inertial_ft_s = std::sqrt(x[kVx] * x[kVx] + x[kVy] * x[kVy] + x[kVz] * x[kVz]);
  // 001565 ALPHA = ATAN2(WB, UB); 001600 BETA = ASIN(VB/V) as ATAN2(VB, |(UB, WB)|), the
  // same angle (and 0 at zero airspeed, which the listing never meets).
  const double v_xz = std::sqrt(b.x * b.x + b.z * b.z);
  batch_math::Lanes by{b.z, b.y, 0.0, 0.0}, bx{b.x, v_xz, 1.0, 1.0}, ab;
  batch_math::atan2(by, bx, ab);
  k.alpha_rad = ab[0];
  k.beta_rad = ab[1];
  k.altitude_rate_ft_s = -vr.z;                                             // 001713

  // 005352-005420: body rates relative to the RG axes and the Euler angle rates. The
  // angular velocity of the RG axes is ((thecdot) cos lat, -latdot, -(thecdot) sin lat)
  // in RG axes, with thecdot the inertial longitude rate.
  const double rehi = 1.0 / k.radius_ft;
  // Guard: a polar pass (latitude 90 deg) keeps cos(lat) >= 1e-10 as a divisor.
  k.lon_rate_inertial_rad_s = vr.y * rehi / std::fmax(cosgcl, 1e-10) + e.omega_rad_s;
  k.lat_rate_rad_s = vr.x * rehi;
  const double t1 = k.lon_rate_inertial_rad_s * cosgcl;
  const double t2 = -k.lat_rate_rad_s;
  const double t3 = -k.lon_rate_inertial_rad_s * singcl;
  const Dcm& c = k.dcm;
  k.p_rel = x[kP] - c.l1 * t1 - c.l2 * t2 - c.l3 * t3;
  k.q_rel = x[kQ] - c.m1 * t1 - c.m2 * t2 - c.m3 * t3;
  k.r_rel = x[kR] - c.n1 * t1 - c.n2 * t2 - c.n3 * t3;
  const double qs_rc = k.q_rel * k.sin_phi + k.r_rel * k.cos_phi;
  k.phi_dot = k.p_rel + k.tan_theta * qs_rc;
  k.theta_dot = k.q_rel * k.cos_phi - k.r_rel * k.sin_phi;
  k.psi_dot = qs_rc / cos_theta_d;
}

Vec3 angular_acceleration(const MassProperties& mp, double p, double q, double r, const BodyLoads& f) {
  // Rotation, 005676-005752.
  const double rot1 = mp.ixx * p - mp.ixy * q - mp.ixz * r;
  const double rot2 = -mp.ixy * p + mp.iyy * q - mp.iyz * r;
  const double rot3 = -mp.ixz * p - mp.iyz * q + mp.izz * r;
  const double rotl = f.l_ftlbf - q * rot3 + r * rot2;
  const double rotm = f.m_ftlbf - r * rot1 + p * rot3;
  const double rotn = f.n_ftlbf - p * rot2 + q * rot1;
  return Vec3{mp.deti * (mp.terma * rotl + mp.termb * rotm + mp.termc * rotn),
              mp.deti * (mp.termb * rotl + mp.termd * rotm + mp.terme * rotn),
              mp.deti * (mp.termc * rotl + mp.terme * rotm + mp.termf * rotn)};
}

void compute_derivatives(const MassProperties& mp, const RigidBodyState& x, const Kinematics& k,
                         const BodyLoads& f, RigidBodyState& xd) {
  const Vec3 w_dot = angular_acceleration(mp, x[kP], x[kQ], x[kR], f);
  xd[kP] = w_dot.x;
  xd[kQ] = w_dot.y;
  xd[kR] = w_dot.z;
  xd[kPhi] = k.phi_dot;
  xd[kTheta] = k.theta_dot;
  xd[kPsi] = k.psi_dot;
  // Translation, 005515-005556 (the scan's first "VZDOT=" at 005536 is VXDOT).
  const double mi = 1.0 / mp.mass_slug;
  const Vec3 a_rg = body_to_rg(k.dcm, {f.fx_lbf * mi, f.fy_lbf * mi, f.fz_lbf * mi});
  const Vec3 a_i = rg_to_inertial(k.lat_lon_trig, a_rg);
  xd[kVx] = a_i.x + k.gravity.gx_ft_s2;
  xd[kVy] = a_i.y + k.gravity.gy_ft_s2;
  xd[kVz] = a_i.z + k.gravity.gz_ft_s2;
  xd[kX] = x[kVx];
  xd[kY] = x[kVy];
  xd[kZ] = x[kVz];
}

AirData air_data(double v, double rho, double cs, double mu, double lref) {
  AirData a;
  a.qbar_lbf_ft2 = 0.5 * rho * v * v;               // 001671
  a.mach = cs > 0 ? v / cs : 0.0;                   // 001711
  a.reynolds = mu > 0 ? rho * v * lref / mu : 0.0;  // 001705
  return a;
}

GeodeticOutputs compute_geodetic(const EarthModel& e, const RigidBodyState& x, double t,
                                 const Kinematics& k) {
  GeodeticOutputs g;
  const double ang = e.omega_rad_s * t;
  g.ecef_ft = inertial_to_ecef({x[kX], x[kY], x[kZ]}, ang);
  const Geodetic gd = geodetic_from_ecef(e, g.ecef_ft);
  g.lat_gd_rad = gd.lat_gd_rad;
  g.lon_rad = gd.lon_rad;
  g.height_ft = gd.height_ft;
  const double delta = gd.lat_gd_rad - k.lat_gc_rad;
  g.v_ned_ft_s = rg_to_geodetic_ned(k.v_rg_ft_s, delta);
  const Euler eu = euler_from_dcm(dcm_rg_to_geodetic(k.dcm, delta));
  g.roll_rad = eu.phi_rad;
  g.pitch_rad = eu.theta_rad;
  g.yaw_rad = eu.psi_rad;
  const GravityInertial& gi = k.gravity;
  g.gravity_magnitude_ft_s2 =
      std::sqrt(gi.gx_ft_s2 * gi.gx_ft_s2 + gi.gy_ft_s2 * gi.gy_ft_s2 + gi.gz_ft_s2 * gi.gz_ft_s2);
  return g;
}

void wrap_angles(RigidBodyState& x) {
  constexpr double pi = std::numbers::pi;
  if (std::abs(x[kTheta]) > 0.5 * pi) {  // 001275-001301
    x[kTheta] = std::copysign(pi, x[kTheta]) - x[kTheta];
    x[kPhi] += pi;
    x[kPsi] += pi;
  }
  x[kPhi] = wrap_pi(x[kPhi]);  // 001265-001271
  x[kPsi] = wrap_pi(x[kPsi]);  // 001305-001311
}

}  // namespace arfds::physics
