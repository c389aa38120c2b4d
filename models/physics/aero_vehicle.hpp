// Orbiter mass, reference geometry, c.g. offsets and hinge-moment references, as
// the aero force and moment equations use them (vehicle.yaml; table I and listing
// 000410-000563). Units are in the member names.
#pragma once

#include <string>

#include "engine/kernel/yaml_tree.hpp"

namespace arfds {

struct AeroVehicle {
  double weight_lb = 0.0;     // 000422 WEIGHT
  double g0_ftps2 = 32.174;   // 000251 PTS = 1/g0
  double ixx_slugft2 = 0.0, iyy_slugft2 = 0.0, izz_slugft2 = 0.0;  // EX, EY, EZ
  double ixz_slugft2 = 0.0, ixy_slugft2 = 0.0, iyz_slugft2 = 0.0;  // EXZ, EXY, EYZ
  double s_ft2 = 0.0;         // 000417 S
  double chord_ft = 0.0;      // 000411 CHORD
  double span_ft = 0.0;       // 000414 SPAN
  double rnref_ft = 0.0;      // 000421 RNREF
  double xoff_ft = 0.0, yoff_ft = 0.0, zoff_ft = 0.0;  // 000433-000435
  double delbf_deg = 0.0;     // 000436 DELBF
  double elevon_hinge_ref_ft2in = 0.0;  // 005275 19047 = S_e [ft^2] * c_e [in]
  double rudder_hinge_ref_ft2in = 0.0;  // 005071 7331  = S_r [ft^2] * c_r [in]

  double mass_slug() const { return weight_lb / g0_ftps2; }  // 000667 OMASS=WEIGHT*PTS

  // Reads the vehicle file's mass_properties, reference_geometry, cg_offsets and
  // control_surfaces sections. Throws LoadError (file:line: what).
  static AeroVehicle load(const std::string& vehicle_yaml);
  static AeroVehicle from_node(const YamlNode& root, const std::string& file);
};

}  // namespace arfds
