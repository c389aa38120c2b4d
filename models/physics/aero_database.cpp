#include "models/physics/aero_database.hpp"

#include <algorithm>
#include <filesystem>

#include "engine/kernel/error.hpp"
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
  return from_document(aero_yaml::load_file(vehicle_yaml), vehicle_yaml);
}

AeroDatabase AeroDatabase::from_document(const YamlNode& root, const std::string& vehicle_yaml) {
  const std::string dir = std::filesystem::path(vehicle_yaml).parent_path().string();
  return from_node(aero_yaml::section(root, "aero", vehicle_yaml), dir, vehicle_yaml);
}

AeroDatabase AeroDatabase::from_node(const YamlNode& aero, const std::string& vehicle_dir,
                                     const std::string& file) {
  using aero_yaml::fail;
  std::filesystem::path dir = vehicle_dir;
  if (aero["directory"]) dir /= aero["directory"].as<std::string>();
  const YamlNode coefs = aero_yaml::section(aero, "coefficients", file);

  AeroDatabase db;
  std::array<bool, kAeroCoefCount> seen{};
  for (const auto& kv : coefs) {
    const std::string name = kv.first.as<std::string>();
    const auto id = aero_coef_from_name(name);
    if (!id) fail(kv.first, file, "unknown aerodynamic coefficient '" + name + "'");
    const auto c = static_cast<std::size_t>(*id);
    if (seen[c]) fail(kv.first, file, "coefficient '" + name + "' listed twice");
    seen[c] = true;
    const YamlNode spec = kv.second;
    if (!spec.IsMap() || !spec["file"] || !spec["args"] || !spec["args"].IsSequence())
      fail(spec, file, "coefficient '" + name + "' must be written {file: NAME.csv, args: [...]}");

    Entry& e = db.entries_[c];
    e.table = TableND::load_csv((dir / spec["file"].as<std::string>()).string());
    const YamlNode args = spec["args"];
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
      auto same = [&](const SharedAxis& s) {
        return s.var == e.var[k] && s.n == bp.size() &&
               std::equal(bp.begin(), bp.end(), db.axis_bp_.begin() + s.offset);
      };
      while (shared < db.axes_.size() && !same(db.axes_[shared])) ++shared;
      if (shared == db.axes_.size()) {
        db.axes_.push_back({e.var[k], static_cast<std::uint32_t>(bp.size()),
                            static_cast<std::uint32_t>(db.axis_bp_.size())});
        db.axis_bp_.insert(db.axis_bp_.end(), bp.begin(), bp.end());
      }
      e.axis[k] = static_cast<std::uint16_t>(shared);
    }
  }
  for (std::size_t c = 0; c < kAeroCoefCount; ++c)
    if (!seen[c])
      fail(coefs, file, "missing aerodynamic coefficient '" + std::string(kAeroCoefNames[c]) + "'");
  db.group_tables();
  return db;
}

// 2-D and 3-D tables whose every axis is the same shared axis form one TableGroup
// (a shared axis is one breakpoint list, so they are on one grid). Groups in order
// of their first coefficient, lanes group after group; the other tables last, one
// lane each.
void AeroDatabase::group_tables() {
  std::vector<std::vector<std::size_t>> members;  // coefficients of each group
  for (std::size_t c = 0; c < kAeroCoefCount; ++c) {
    const Entry& e = entries_[c];
    if (e.dims != 2 && e.dims != 3) {
      other_.push_back(c);
      continue;
    }
    std::size_t g = 0;
    while (g < members.size() && !(entries_[members[g][0]].dims == e.dims &&
                                   entries_[members[g][0]].axis == e.axis))
      ++g;
    if (g == members.size()) members.emplace_back();
    members[g].push_back(c);
  }
  std::size_t lane = 0;
  for (const auto& m : members) {
    std::vector<const TableND*> tables;
    for (std::size_t c : m) tables.push_back(&entries_[c].table);
    const Entry& e = entries_[m[0]];
    Group g;
    g.tables = TableGroup::build(tables, std::vector<std::uint32_t>(e.axis.begin(), e.axis.begin() + e.dims));
    g.first = lane;
    for (std::size_t k = 0; k < g.tables.lanes(); ++k)  // the padding lane: the last again
      lane_coef_[lane++] = static_cast<std::uint32_t>(m[std::min(k, m.size() - 1)]);
    (e.dims == 2 ? groups2_ : groups3_).push_back(std::move(g));
  }
  other_first_ = lane;
  for (std::size_t c : other_) lane_coef_[lane++] = static_cast<std::uint32_t>(c);
  lane_count_ = lane;
}

}  // namespace arfds
