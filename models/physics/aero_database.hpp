// The orbiter aerodynamic data base (the listing's DATAFUN, called at 001725):
// one TableND per named coefficient, each axis bound to a DRIVER-common flight
// variable at load, so evaluate() is index arithmetic and table lookups only.
//
// The vehicle file's `aero:` section lists name -> {file, args}; see
// models/orbiter/data/vehicle.yaml. Every coefficient of AeroCoef is required
// (the force and moment equations use them all), and an unknown name is an error.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "blocks/table_nd.hpp"
#include "models/physics/aero_coefficients.hpp"

namespace arfds {

class AeroDatabase {
 public:
  // Loads the `aero:` section of a vehicle YAML file. Throws LoadError.
  static AeroDatabase load(const std::string& vehicle_yaml);
  // `aero` is the section node; CSV files are relative to `vehicle_dir`/<directory>.
  static AeroDatabase from_node(const YAML::Node& aero, const std::string& vehicle_dir,
                                const std::string& file);

  // Every coefficient at `fc` (clamped multilinear interpolation). No allocation.
  // Each distinct (flight variable, breakpoints) axis is located once, then every
  // table interpolates with the located axes: 15 binary searches for 36 tables.
  void evaluate(const FlightCondition& fc, AeroCoefficients& out) const {
    TableND::AxisPoint at[kMaxSharedAxes];
    for (std::size_t a = 0; a < axes_.size(); ++a)
      TableND::locate(axes_[a].breakpoints, fc.v[axes_[a].var], at[a]);
    interpolate(at, out);
  }
  // The same, and clamped[a] (a < shared_axis_count()) tells whether shared axis a lay
  // outside its breakpoints (so every table on it was clamped). Returns whether any did.
  bool evaluate(const FlightCondition& fc, AeroCoefficients& out, bool* clamped) const {
    TableND::AxisPoint at[kMaxSharedAxes];
    bool any = false;
    for (std::size_t a = 0; a < axes_.size(); ++a) {
      clamped[a] = TableND::locate(axes_[a].breakpoints, fc.v[axes_[a].var], at[a]);
      any |= clamped[a];
    }
    interpolate(at, out);
    return any;
  }
  // At most every axis of every table distinct.
  static constexpr std::size_t kMaxSharedAxes = kAeroCoefCount * TableND::kMaxDims;

  // One coefficient (tests, tools): the table's own eval, independent of the shared axes.
  double evaluate(AeroCoef c, const FlightCondition& fc) const {
    const Entry& e = entries_[static_cast<std::size_t>(c)];
    double x[TableND::kMaxDims];
    for (std::size_t k = 0; k < e.dims; ++k) x[k] = fc.v[e.var[k]];
    return e.table.eval(x);
  }
  // Number of distinct axes located per evaluate().
  std::size_t shared_axis_count() const { return axes_.size(); }
  // The shared axis that axis `axis` of coefficient `c`'s table is located on.
  std::size_t shared_axis(AeroCoef c, std::size_t axis) const {
    return entries_[static_cast<std::size_t>(c)].axis[axis];
  }

  const TableND& table(AeroCoef c) const { return entries_[static_cast<std::size_t>(c)].table; }
  // The flight variable bound to axis `axis` of coefficient `c`'s table.
  FlightVar axis_var(AeroCoef c, std::size_t axis) const {
    return static_cast<FlightVar>(entries_[static_cast<std::size_t>(c)].var[axis]);
  }

 private:
  void interpolate(const TableND::AxisPoint* at, AeroCoefficients& out) const {
    for (std::size_t c = 0; c < kAeroCoefCount; ++c) {
      const Entry& e = entries_[c];
      if (e.dims == 2) {
        out.v[c] = e.table.eval_located_2d(at[e.axis[0]], at[e.axis[1]]);
      } else if (e.dims == 3) {
        out.v[c] = e.table.eval_located_3d(at[e.axis[0]], at[e.axis[1]], at[e.axis[2]]);
      } else {
        TableND::AxisPoint p[TableND::kMaxDims];
        for (std::size_t k = 0; k < e.dims; ++k) p[k] = at[e.axis[k]];
        out.v[c] = e.table.eval_located(p);
      }
    }
  }
  struct SharedAxis {
    std::uint8_t var = 0;             // FlightVar
    std::vector<double> breakpoints;  // equal to those of every table axis mapped here
  };
  struct Entry {
    TableND table;
    std::array<std::uint8_t, TableND::kMaxDims> var{};    // FlightVar of each axis
    std::array<std::uint16_t, TableND::kMaxDims> axis{};  // index into axes_ of each axis
    std::size_t dims = 0;
  };
  std::array<Entry, kAeroCoefCount> entries_;
  std::vector<SharedAxis> axes_;
};

}  // namespace arfds
