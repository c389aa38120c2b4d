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
  void evaluate(const FlightCondition& fc, AeroCoefficients& out) const {
    for (std::size_t c = 0; c < kAeroCoefCount; ++c) {
      const Entry& e = entries_[c];
      double x[TableND::kMaxDims];
      for (std::size_t k = 0; k < e.dims; ++k) x[k] = fc.v[e.var[k]];
      out.v[c] = e.table.eval(x);
    }
  }
  // One coefficient (tests, tools).
  double evaluate(AeroCoef c, const FlightCondition& fc) const {
    const Entry& e = entries_[static_cast<std::size_t>(c)];
    double x[TableND::kMaxDims];
    for (std::size_t k = 0; k < e.dims; ++k) x[k] = fc.v[e.var[k]];
    return e.table.eval(x);
  }

  const TableND& table(AeroCoef c) const { return entries_[static_cast<std::size_t>(c)].table; }
  // The flight variable bound to axis `axis` of coefficient `c`'s table.
  FlightVar axis_var(AeroCoef c, std::size_t axis) const {
    return static_cast<FlightVar>(entries_[static_cast<std::size_t>(c)].var[axis]);
  }

 private:
  struct Entry {
    TableND table;
    std::array<std::uint8_t, TableND::kMaxDims> var{};  // FlightVar of each axis
    std::size_t dims = 0;
  };
  std::array<Entry, kAeroCoefCount> entries_;
};

}  // namespace arfds
