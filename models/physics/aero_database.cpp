#include "models/physics/aero_database.hpp"

#include <filesystem>

#include "engine/error.hpp"
#include "models/physics/aero_yaml.hpp"

namespace arfds {

namespace {

// A CSV axis name matches a flight variable when they are equal, or when the
// CSV says `dpanel_deg` (one elevon panel) and the binding is del_deg or der_deg.
bool axis_matches(const std::string& csv_axis, FlightVar v) {
  if (csv_axis == "dpanel_deg") return v == FlightVar::DelDeg || v == FlightVar::DerDeg;
  return csv_axis == kFlightVarNames[static_cast<std::size_t>(v)];
}

}  // namespace

AeroDatabase AeroDatabase::load(const std::string& vehicle_yaml) {
  const YAML::Node root = aero_yaml::load_file(vehicle_yaml);
  const std::string dir = std::filesystem::path(vehicle_yaml).parent_path().string();
  return from_node(aero_yaml::section(root, "aero", vehicle_yaml), dir, vehicle_yaml);
}

AeroDatabase AeroDatabase::from_node(const YAML::Node& aero, const std::string& vehicle_dir,
                                     const std::string& file) {
  using aero_yaml::fail;
  std::filesystem::path dir = vehicle_dir;
  if (aero["directory"]) dir /= aero["directory"].as<std::string>();
  const YAML::Node coefs = aero_yaml::section(aero, "coefficients", file);

  AeroDatabase db;
  std::array<bool, kAeroCoefCount> seen{};
  for (const auto& kv : coefs) {
    const std::string name = kv.first.as<std::string>();
    const auto id = aero_coef_from_name(name);
    if (!id) fail(kv.first, file, "unknown aerodynamic coefficient '" + name + "'");
    const auto c = static_cast<std::size_t>(*id);
    if (seen[c]) fail(kv.first, file, "coefficient '" + name + "' listed twice");
    seen[c] = true;
    const YAML::Node spec = kv.second;
    if (!spec.IsMap() || !spec["file"] || !spec["args"] || !spec["args"].IsSequence())
      fail(spec, file, "coefficient '" + name + "' must be written {file: NAME.csv, args: [...]}");

    Entry& e = db.entries_[c];
    e.table = TableND::load_csv((dir / spec["file"].as<std::string>()).string());
    const YAML::Node args = spec["args"];
    if (args.size() != e.table.dims())
      fail(args, file, "coefficient '" + name + "': " + std::to_string(args.size()) +
                           " args for a table of " + std::to_string(e.table.dims()) + " axes");
    e.dims = e.table.dims();
    for (std::size_t k = 0; k < e.dims; ++k) {
      const std::string a = args[k].as<std::string>();
      const auto v = flight_var_from_name(a);
      if (!v) fail(args[k], file, "coefficient '" + name + "': unknown flight variable '" + a + "'");
      const std::string& csv_axis = e.table.axis_names()[k];
      if (!axis_matches(csv_axis, *v))
        fail(args[k], file, "coefficient '" + name + "': arg '" + a + "' bound to CSV axis '" +
                                csv_axis + "'");
      e.var[k] = static_cast<std::uint8_t>(*v);
      // Share the axis with any earlier table on the same variable and breakpoints.
      const std::vector<double>& bp = e.table.breakpoints(k);
      std::size_t shared = 0;
      while (shared < db.axes_.size() &&
             !(db.axes_[shared].var == e.var[k] && db.axes_[shared].breakpoints == bp))
        ++shared;
      if (shared == db.axes_.size()) db.axes_.push_back({e.var[k], bp});
      e.axis[k] = static_cast<std::uint16_t>(shared);
    }
  }
  for (std::size_t c = 0; c < kAeroCoefCount; ++c)
    if (!seen[c])
      fail(coefs, file, "missing aerodynamic coefficient '" + std::string(kAeroCoefNames[c]) + "'");
  return db;
}

}  // namespace arfds
