// The orbiter aerodynamic data base (the listing's DATAFUN, called at 001725):
// one TableND per named coefficient, each axis bound to a DRIVER-common flight
// variable at load, so evaluate() is index arithmetic and table lookups only.
// For the per-pass path the tables on one grid are also copied into a TableGroup
// (the TableNDs stay the reference: evaluate(c, fc), table(), the clamp summary).
//
// The vehicle file's `aero:` section lists name -> {file, args}; see
// models/orbiter/data/vehicle.yaml. Every coefficient of AeroCoef is required
// (the force and moment equations use them all), and an unknown name is an error.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/kernel/yaml_tree.hpp"

#include "blocks/table_nd.hpp"
#include "models/physics/aero_coefficients.hpp"

namespace arfds {

class AeroDatabase {
 public:
  // Loads the `aero:` section of a vehicle YAML file. Throws LoadError.
  static AeroDatabase load(const std::string& vehicle_yaml);
  // The same from the vehicle file's parsed document (`root`), read from `vehicle_yaml`.
  static AeroDatabase from_document(const YamlNode& root, const std::string& vehicle_yaml);
  // `aero` is the section node; CSV files are relative to `vehicle_dir`/<directory>.
  static AeroDatabase from_node(const YamlNode& aero, const std::string& vehicle_dir,
                                const std::string& file);

  // At most every axis of every table distinct.
  static constexpr std::size_t kMaxSharedAxes = kAeroCoefCount * TableND::kMaxDims;

  // Every coefficient at `fc` (clamped multilinear interpolation). No allocation.
  // Each distinct (flight variable, breakpoints) axis is located once, then each
  // group of tables on one grid interpolates at the located points (TableGroup):
  // for the orbiter 15 searches and 12 groups for 36 tables.
  void evaluate(const FlightCondition& fc, AeroCoefficients& out) const {
    Located at;  // a fresh search on every axis
    locate_all<false, false>(fc, at, nullptr);
    interpolate(at, out.v.data(), lane_coef_.data());
  }
  // The same, and clamped[a] (a < shared_axis_count()) tells whether shared axis a lay
  // outside its breakpoints (so every table on it was clamped). Returns whether any did.
  bool evaluate(const FlightCondition& fc, AeroCoefficients& out, bool* clamped) const {
    Located at;
    const bool any = locate_all<false, true>(fc, at, clamped);
    interpolate(at, out.v.data(), lane_coef_.data());
    return any;
  }

  // The located point of each shared axis. Kept per run for the path below, its
  // index is the next pass's search hint (TableND::locate_hinted): any values are
  // safe, so zero-fill it at the start of a run.
  struct Located {
    std::uint32_t index[kMaxSharedAxes];
    double frac[kMaxSharedAxes];
  };
  // The aero_database block's per-pass path: evaluate(fc, out, clamped) with each
  // axis located from `at`'s hints (the same segment and fraction as the search),
  // and lane i (coefficient lane_coef(i)) written straight to dst[slot[i]],
  // i < lane_count(). `clamped` may be null (not wanted); then it returns false.
  bool evaluate(const FlightCondition& fc, Located& at, double* dst, const std::uint32_t* slot,
                bool* clamped) const {
    const bool any = clamped ? locate_all<true, true>(fc, at, clamped)
                             : locate_all<true, false>(fc, at, nullptr);
    interpolate(at, dst, slot);
    return any;
  }
  // The order in which evaluate() computes the coefficients, group after group
  // (TableGroup lanes): lane i is coefficient lane_coef(i), i < lane_count(). A
  // 2-D group of odd size has a padding lane that repeats its last coefficient
  // (the same value written to the same place again), so kAeroCoefCount <=
  // lane_count() <= kMaxLanes.
  static constexpr std::size_t kMaxLanes = 2 * kAeroCoefCount;
  std::size_t lane_count() const { return lane_count_; }
  AeroCoef lane_coef(std::size_t i) const { return static_cast<AeroCoef>(lane_coef_[i]); }
  // Number of TableGroups (tables on one grid: one address computation each).
  std::size_t group_count() const { return groups2_.size() + groups3_.size(); }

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
  void group_tables();  // load time: fills the groups and lane_coef_
  // Locates every shared axis into `at`: from its hints when kHinted, else by a
  // fresh search. Returns whether any axis was clamped (when kClamped).
  template <bool kHinted, bool kClamped>
  bool locate_all(const FlightCondition& fc, Located& at, bool* clamped) const {
    bool any = false;
    const std::size_t n = axes_.size();
    for (std::size_t a = 0; a < n; ++a) {
      const SharedAxis& ax = axes_[a];
      const double* p = axis_bp_.data() + ax.offset;
      const double x = fc.v[ax.var];
      TableND::AxisPoint pt;
      bool c;
      if constexpr (kHinted) {
        c = TableND::locate_hinted(p, ax.n, x, at.index[a], pt);
      } else {
        c = TableND::locate(p, ax.n, x, pt);
        at.index[a] = static_cast<std::uint32_t>(pt.index);
      }
      at.frac[a] = pt.frac;
      if constexpr (kClamped) {
        clamped[a] = c;
        any |= c;
      }
    }
    return any;
  }
  // Group by group, lane i straight to dst[slot[i]].
  void interpolate(const Located& at, double* dst, const std::uint32_t* slot) const {
    for (const Group& g : groups2_) g.tables.eval_located_2d(at.index, at.frac, dst, slot + g.first);
    for (const Group& g : groups3_) g.tables.eval_located_3d(at.index, at.frac, dst, slot + g.first);
    for (std::size_t i = 0; i < other_.size(); ++i) {  // neither 2 nor 3 axes: one at a time
      const Entry& e = entries_[other_[i]];
      TableND::AxisPoint p[TableND::kMaxDims];
      for (std::size_t k = 0; k < e.dims; ++k) p[k] = {at.index[e.axis[k]], at.frac[e.axis[k]]};
      dst[slot[other_first_ + i]] = e.table.eval_located(p);
    }
  }

  struct SharedAxis {
    std::uint32_t var = 0;     // FlightVar
    std::uint32_t n = 0;       // breakpoints: axis_bp_[offset .. offset + n - 1], equal to
    std::uint32_t offset = 0;  // those of every table axis mapped here
  };
  struct Entry {
    TableND table;
    std::array<std::uint8_t, TableND::kMaxDims> var{};    // FlightVar of each axis
    std::array<std::uint16_t, TableND::kMaxDims> axis{};  // index into axes_ of each axis
    std::size_t dims = 0;
  };
  // 2-D or 3-D tables on the same shared axes.
  struct Group {
    TableGroup tables;
    std::size_t first = 0;  // lanes first .. first + tables.lanes() - 1
  };
  std::array<Entry, kAeroCoefCount> entries_;
  std::vector<SharedAxis> axes_;
  std::vector<double> axis_bp_;  // every shared axis's breakpoints, one after another
  std::vector<Group> groups2_, groups3_;  // 2-D, 3-D
  std::vector<std::size_t> other_;  // coefficients of the other tables: lanes other_first_...
  std::size_t other_first_ = 0;
  std::array<std::uint32_t, kMaxLanes> lane_coef_{};
  std::size_t lane_count_ = 0;
};

}  // namespace arfds
