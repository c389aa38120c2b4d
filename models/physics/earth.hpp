// Earth model constants (appendix C "Earth Model and Gravitational Equations"; listing
// 000747-000772). One small struct, filled from data: named presets are YAML text in
// earth.cpp, and a vehicle/scenario file may give its own mapping (earth_from_yaml).
#pragma once

#include "engine/kernel/yaml_tree.hpp"

#include <string>
#include <vector>

namespace arfds::physics {

struct EarthModel {
  std::string name;
  double equatorial_radius_ft = 0;  // RE
  double polar_radius_ft = 0;       // RP
  double mu_ft3_s2 = 0;             // OMU
  double j2 = 0;                    // second zonal harmonic; the listing's OJ = 1.5*J2
  double omega_rad_s = 0;           // OMEGA

  double j_coef() const { return 1.5 * j2; }  // appendix C "J = 1.5(J2)"
  // RERPMI = (RE/RP)^2 - 1 (000767-000772), the "k - 1" of appendix C's R_s formula.
  double rerpmi() const {
    const double k = equatorial_radius_ft / polar_radius_ft;
    return k * k - 1.0;
  }
  // First eccentricity squared of the meridian ellipse, e^2 = 1 - (RP/RE)^2.
  double e2() const {
    const double k = polar_radius_ft / equatorial_radius_ft;
    return 1.0 - k * k;
  }
  void validate() const;  // throws std::invalid_argument naming the bad constant
};

// Presets: "arfds_oblate" (listing default, LOGIC(2) false), "arfds_spherical" (LOGIC(2)
// true), "wgs84" (NESC check cases, TM-2015-218675 Table 73), "nesc_round_nonrotating"
// (NESC case 4 sphere), "nesc_round_rotating" (NESC case 5 sphere).
EarthModel earth_preset(const std::string& name);
std::vector<std::string> earth_preset_names();

// A scalar node names a preset; a mapping gives `preset:` (optional base) and any of
// equatorial_radius_ft, polar_radius_ft, flattening_inverse (instead of the polar radius),
// mu_ft3_s2, j2, omega_rad_s. `where` labels error messages.
EarthModel earth_from_yaml(const YamlNode& node, const std::string& where);

}  // namespace arfds::physics
