// Rigid-body six-degree-of-freedom equations of motion over a rotating oblate Earth
// (appendix C; listing 001260-001717 for the kinematics, 005352-005420 for the Euler
// rates, 005515-005556 for translation, 005676-005760 for rotation). English units.
//
// State (listing DERINT order, 12 values):
//   p, q, r        inertial body rates, rad/s
//   phi, theta, psi Euler angles of body relative to the RG axes (north, east, down along
//                  the geocentric radius), rad
//   vx, vy, vz     inertial velocity, inertial axes, ft/s
//   x, y, z        inertial position, ft
// Loads: total non-gravitational force at the CG in body axes (lbf) -- aerodynamic,
// thrust and RCS together -- and the moment about the CG in body axes (ft-lbf). The
// specific force is F/m (the listing's AX, AY, AZ with FX = m*AX).
#pragma once

#include <array>
#include <cstddef>

#include "models/physics/earth.hpp"
#include "models/physics/frames.hpp"
#include "models/physics/gravity.hpp"
#include "models/physics/wind.hpp"

namespace arfds::physics {

inline constexpr std::size_t kRigidBodyStates = 12;
enum StateIndex : std::size_t { kP, kQ, kR, kPhi, kTheta, kPsi, kVx, kVy, kVz, kX, kY, kZ };
using RigidBodyState = std::array<double, kRigidBodyStates>;

// Mass and inertia, with the inverse-inertia terms of 000667-000721.
// Inertia matrix [I] = [[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],[-Ixz,-Iyz,Izz]] (appendix C).
struct MassProperties {
  double mass_slug = 0;
  double ixx = 0, iyy = 0, izz = 0, ixy = 0, ixz = 0, iyz = 0;  // slug ft^2 (EX..EYZ)
  double terma = 0, termb = 0, termc = 0, termd = 0, terme = 0, termf = 0, deti = 0;
  // Throws std::invalid_argument if mass <= 0 or the inertia is not positive definite.
  static MassProperties from(double mass_slug, double ixx, double iyy, double izz, double ixy,
                             double ixz, double iyz);
};
// The listing's OMASS = WEIGHT/32.174 (000667, PTS = 1/32.174).
inline constexpr double kLbmPerSlug = 32.174;

struct BodyLoads {
  double fx_lbf = 0, fy_lbf = 0, fz_lbf = 0;
  double l_ftlbf = 0, m_ftlbf = 0, n_ftlbf = 0;
};

// Everything derived from the state (and time and wind) that does not need the atmosphere.
struct Kinematics {
  Dcm dcm{};                                     // EL1..EN3
  double sin_phi, cos_phi, sin_theta, cos_theta, tan_theta;
  double radius_ft;                              // REH
  double lat_gc_rad;                             // GCLAT (geocentric)
  double lon_inertial_rad;                       // RLONI
  LatLonTrig lat_lon_trig;                       // sin, cos of GCLAT and RLONI (from x, y, z)
  double lon_rad;                                // RLON = RLONI - omega t, wrapped to [-pi, pi]
  double altitude_ft;                            // HA = REH - R_s (listing altitude)
  GravityInertial gravity;                       // GXI, GYI, GZI
  Vec3 v_rg_ft_s;                                // VXRG, VYRG, VZRG (Earth-relative)
  Vec3 wind_rg_ft_s;                             // WXRG.. plus the profile at HA
  Vec3 v_air_rg_ft_s;                            // VWXRG, VWYRG, VWZRG
  Vec3 v_air_body_ft_s;                          // UB, VB, WB
  double airspeed_ft_s;                          // V
  double v_relative_ft_s;                        // VR
  double v_inertial_ft_s;                        // VINERT
  double alpha_rad, beta_rad;                    // ALPHA, BETA (air-relative)
  double gamma_rad, psi_e_rad;                   // GAMMA, PSIE (Earth-relative)
  double altitude_rate_ft_s;                     // HADOT = -VZRG
  double lon_rate_inertial_rad_s;                // THECDOT (includes omega)
  double lat_rate_rad_s;                         // VXRG/REH
  double p_rel, q_rel, r_rel;                    // BIGP, BIGQ, BIGR: body rates relative to RG axes
  double phi_dot, theta_dot, psi_dot;            // rad/s
};

// profile may be null (constant wind only).
void compute_kinematics(const EarthModel& e, const RigidBodyState& x, double t_s,
                        const Vec3& wind_const_rg_ft_s, const WindProfile* profile,
                        Kinematics& k);

// xdot from the state, its kinematics and the loads.
// pdot, qdot, rdot (rad/s^2) from the moments about the CG: [I]^-1 (M - w x [I] w).
Vec3 angular_acceleration(const MassProperties& mp, double p, double q, double r, const BodyLoads& f);

void compute_derivatives(const MassProperties& mp, const RigidBodyState& x, const Kinematics& k,
                         const BodyLoads& loads, RigidBodyState& xdot);

// Air data from the kinematics and the atmosphere (001671-001711).
struct AirData {
  double qbar_lbf_ft2, mach, reynolds;
};
AirData air_data(double airspeed_ft_s, double density_slug_ft3, double speed_of_sound_ft_s,
                 double viscosity_slug_ft_s, double reference_length_ft);

// Quantities in the NESC check-case conventions (geodetic, Earth-fixed).
struct GeodeticOutputs {
  double lat_gd_rad, lon_rad, height_ft;         // above the ellipsoid, along the normal
  Vec3 ecef_ft;
  Vec3 v_ned_ft_s;                               // Earth-relative, geodetic NED
  double roll_rad, pitch_rad, yaw_rad;           // body relative to geodetic NED, 3-2-1
  double gravity_magnitude_ft_s2;
};
GeodeticOutputs compute_geodetic(const EarthModel& e, const RigidBodyState& x, double t_s,
                                 const Kinematics& k);

// 001265-001315: keep phi, psi in [-pi, pi] and theta in [-pi/2, pi/2]. The listing
// reflects theta alone when |theta| > pi/2; that alone would change the attitude, so phi
// and psi are turned by pi as well (same attitude). Euler-angle integration cannot carry
// theta through +-pi/2 (the rates are singular there), so the branch is a guard only.
void wrap_angles(RigidBodyState& x);

}  // namespace arfds::physics
