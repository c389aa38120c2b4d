#include "models/physics/aero_vehicle.hpp"

#include "models/physics/aero_yaml.hpp"

namespace arfds {

AeroVehicle AeroVehicle::load(const std::string& vehicle_yaml) {
  return from_node(aero_yaml::load_file(vehicle_yaml), vehicle_yaml);
}

AeroVehicle AeroVehicle::from_node(const YamlNode& root, const std::string& file) {
  using aero_yaml::quantity;
  using aero_yaml::section;
  AeroVehicle v;
  const YamlNode mp = section(root, "mass_properties", file);
  v.weight_lb = quantity(mp, "WEIGHT", "lb", file);
  v.g0_ftps2 = quantity(mp, "G0", "ft/s^2", file);
  v.ixx_slugft2 = quantity(mp, "EX", "slug-ft^2", file);
  v.iyy_slugft2 = quantity(mp, "EY", "slug-ft^2", file);
  v.izz_slugft2 = quantity(mp, "EZ", "slug-ft^2", file);
  v.ixz_slugft2 = quantity(mp, "EXZ", "slug-ft^2", file);
  v.ixy_slugft2 = quantity(mp, "EXY", "slug-ft^2", file);
  v.iyz_slugft2 = quantity(mp, "EYZ", "slug-ft^2", file);
  const YamlNode rg = section(root, "reference_geometry", file);
  v.s_ft2 = quantity(rg, "S", "ft^2", file);
  v.chord_ft = quantity(rg, "CHORD", "ft", file);
  v.span_ft = quantity(rg, "SPAN", "ft", file);
  v.rnref_ft = quantity(rg, "RNREF", "ft", file);
  const YamlNode cg = section(root, "cg_offsets", file);
  v.xoff_ft = quantity(cg, "XOFF", "ft", file);
  v.yoff_ft = quantity(cg, "YOFF", "ft", file);
  v.zoff_ft = quantity(cg, "ZOFF", "ft", file);
  const YamlNode cs = section(root, "control_surfaces", file);
  v.delbf_deg = quantity(cs, "DELBF", "deg", file);
  v.elevon_hinge_ref_ft2in = quantity(cs, "elevon_hinge_ref", "ft^2-in", file);
  v.rudder_hinge_ref_ft2in = quantity(cs, "rudder_hinge_ref", "ft^2-in", file);
  if (!(v.weight_lb > 0.0) || !(v.g0_ftps2 > 0.0) || !(v.s_ft2 > 0.0) || !(v.chord_ft > 0.0) ||
      !(v.span_ft > 0.0) || !(v.rnref_ft > 0.0))
    aero_yaml::fail(root, file, "WEIGHT, G0, S, CHORD, SPAN and RNREF must be positive");
  return v;
}

}  // namespace arfds
