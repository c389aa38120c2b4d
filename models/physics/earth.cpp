#include "models/physics/earth.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/kernel/yaml_cache.hpp"

namespace arfds::physics {
namespace {

// The preset data. Sources: listing 000750-000765 (ARFDS); /work/shared/reference/nesc/
// CASES.md section 2.4 (WGS-84 and the NESC spheres; a = 6378137 m = 20925646.32546 ft,
// 1/f = 298.257223563, sphere 6371007.1809 m = 20902254.5305 ft, mu 3.986004418e14 m^3/s^2).
constexpr const char* kPresetsYaml = R"(
arfds_oblate:            # LOGIC(2) false (000760-000765)
  equatorial_radius_ft: 20925662.73
  polar_radius_ft: 20855024.2
  mu_ft3_s2: 1.407645794e16
  j2: 1.082639e-3
  omega_rad_s: 0.729211515e-4
arfds_spherical:         # LOGIC(2) true (000752-000756): RP = RE, OJ = 0
  equatorial_radius_ft: 20902910.0
  polar_radius_ft: 20902910.0
  mu_ft3_s2: 1.407662686e16
  j2: 0.0
  omega_rad_s: 0.729211515e-4
wgs84:
  equatorial_radius_ft: 20925646.32546
  flattening_inverse: 298.257223563
  mu_ft3_s2: 1.407644175720511e16
  j2: 1.08262982e-3
  omega_rad_s: 7.292115e-5
nesc_round_nonrotating:
  equatorial_radius_ft: 20902254.5305
  polar_radius_ft: 20902254.5305
  mu_ft3_s2: 1.407644175720511e16
  j2: 0.0
  omega_rad_s: 0.0
nesc_round_rotating:
  equatorial_radius_ft: 20902254.5305
  polar_radius_ft: 20902254.5305
  mu_ft3_s2: 1.407644175720511e16
  j2: 0.0
  omega_rad_s: 7.292115e-5
)";

const YamlNode& presets() {
  // Through the input cache like any model file: parsing the text was 5 % of a first load.
  static const YamlNode n = load_yaml_cached(kPresetsYaml);
  return n;
}

std::string mark(const YamlNode& n, const std::string& where) {
  const auto m = n.Mark();
  if (m.line < 0) return where;
  return where + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

double number(const YamlNode& n, const std::string& key, const std::string& where) {
  try {
    return n[key].as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(mark(n[key], where) + ": earth model: '" + key +
                                "' must be a number");
  }
}

EarthModel from_map(const YamlNode& n, EarthModel e, const std::string& where) {
  for (const auto& kv : n) {
    const auto key = kv.first.as<std::string>();
    if (key == "preset") continue;
    if (key == "equatorial_radius_ft") e.equatorial_radius_ft = number(n, key, where);
    else if (key == "polar_radius_ft") e.polar_radius_ft = number(n, key, where);
    else if (key == "flattening_inverse") {
      const double inv_f = number(n, key, where);
      if (!(inv_f > 1.0))
        throw std::invalid_argument(mark(kv.second, where) + ": earth model: flattening_inverse must be > 1");
      e.polar_radius_ft = e.equatorial_radius_ft * (1.0 - 1.0 / inv_f);
    } else if (key == "mu_ft3_s2") e.mu_ft3_s2 = number(n, key, where);
    else if (key == "j2") e.j2 = number(n, key, where);
    else if (key == "omega_rad_s") e.omega_rad_s = number(n, key, where);
    else
      throw std::invalid_argument(mark(kv.first, where) + ": earth model: unknown key '" + key +
                                  "'");
  }
  return e;
}

}  // namespace

void EarthModel::validate() const {
  auto bad = [&](const char* what) {
    throw std::invalid_argument("earth model '" + name + "': " + what);
  };
  if (!(equatorial_radius_ft > 0) || !std::isfinite(equatorial_radius_ft))
    bad("equatorial_radius_ft must be positive");
  if (!(polar_radius_ft > 0) || polar_radius_ft > equatorial_radius_ft)
    bad("polar_radius_ft must be positive and not above the equatorial radius");
  if (!(mu_ft3_s2 > 0) || !std::isfinite(mu_ft3_s2)) bad("mu_ft3_s2 must be positive");
  if (!std::isfinite(j2) || std::abs(j2) > 0.1) bad("j2 out of range");
  if (!std::isfinite(omega_rad_s)) bad("omega_rad_s must be finite");
}

EarthModel earth_preset(const std::string& name) {
  const YamlNode n = presets()[name];
  if (!n || !n.IsMap()) {
    std::string known;
    for (const auto& k : earth_preset_names()) known += (known.empty() ? "" : ", ") + k;
    throw std::invalid_argument("unknown earth preset '" + name + "' (known: " + known + ")");
  }
  EarthModel e;
  e.name = name;
  // Radii first so that flattening_inverse has its equatorial radius.
  e.equatorial_radius_ft = n["equatorial_radius_ft"].as<double>();
  e = from_map(n, e, "earth preset " + name);
  e.validate();
  return e;
}

std::vector<std::string> earth_preset_names() {
  std::vector<std::string> v;
  for (const auto& kv : presets()) v.push_back(kv.first.as<std::string>());
  return v;
}

EarthModel earth_from_yaml(const YamlNode& node, const std::string& where) {
  if (!node) throw std::invalid_argument(where + ": earth model: missing");
  if (node.IsScalar()) return earth_preset(node.as<std::string>());
  if (!node.IsMap())
    throw std::invalid_argument(mark(node, where) + ": earth model: give a preset name or a mapping");
  EarthModel e;
  if (node["preset"]) e = earth_preset(node["preset"].as<std::string>());
  else e.name = "custom";
  if (node["equatorial_radius_ft"]) e.equatorial_radius_ft = number(node, "equatorial_radius_ft", where);
  e = from_map(node, e, where);
  try {
    e.validate();
  } catch (const std::invalid_argument& ex) {
    throw std::invalid_argument(mark(node, where) + ": " + ex.what());
  }
  return e;
}

}  // namespace arfds::physics
