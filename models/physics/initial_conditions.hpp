// Initial state from the listing's run parameters (reset section 000775-001255).
#pragma once

#include "models/physics/eom.hpp"

namespace arfds::physics {

// Angles in degrees, as the listing's TABLE entries; rates in deg/s.
struct ListingInitialConditions {
  double t_s = 0;            // TIC
  double altitude_ft = 0;    // HAIC: listing altitude (geocentric radius minus R_s)
  double lat_gc_deg = 0;     // GCLDGIC (geocentric latitude)
  double lon_deg = 0;        // RLONDIC (Earth-relative longitude)
  double v_relative_ft_s = 0;  // VIC: Earth-relative speed VR
  double gamma_deg = 0;      // GAMDGIC: Earth-relative flight-path angle
  double psi_e_deg = 0;      // PSIEDIC: Earth-relative heading
  double alpha_deg = 0;      // ALPDGIC (air-relative)
  double beta_deg = 0;       // BETDGIC (air-relative)
  double phi_deg = 0;        // PHIDGIC: Euler roll angle
  double p_deg_s = 0, q_deg_s = 0, r_deg_s = 0;  // PDGIC, QDGIC, RDGIC: inertial body rates
  Vec3 wind_rg_ft_s{};       // WXRG, WYRG, WZRG (constant winds are accounted for)
};

// Throws std::invalid_argument when the attitude cannot be solved (the air-relative
// flight path is steeper than the body geometry allows: B3 < sin^2(gamma_a)).
RigidBodyState state_from_listing_ic(const EarthModel& e, const ListingInitialConditions& ic);

// NESC convention (CASES.md 2.3): geodetic latitude/longitude/height, Earth-relative
// velocity in geodetic NED, Euler angles from geodetic NED, inertial body rates.
struct GeodeticInitialConditions {
  double t_s = 0;
  double lat_gd_deg = 0, lon_deg = 0, height_ft = 0;
  Vec3 v_ned_ft_s{};
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
  double p_deg_s = 0, q_deg_s = 0, r_deg_s = 0;
};
RigidBodyState state_from_geodetic_ic(const EarthModel& e, const GeodeticInitialConditions& ic);

}  // namespace arfds::physics
