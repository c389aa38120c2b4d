// N-dimensional tabulated function: multilinear interpolation on a full tensor
// grid, clamped at the table ends (no extrapolation), as the orbiter aero data
// (DATAFUN, listing 005424-005672) and the `lookup` block use it.
//
// A TableND is immutable after construction and may be shared between runs and
// threads. eval() does not allocate; a 2-D lookup is a few tens of ns.
//
// File format: the long CSV of /work/shared/reference/orbiter-aero/README.md:
//   '#' comment lines (`# name:`, `# units:`...), one header row naming the
//   independent variables then `value`, then every grid point exactly once in
//   lexicographic order, last variable fastest, breakpoints strictly increasing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace arfds {

class TableND {
 public:
  static constexpr std::size_t kMaxDims = 8;

  TableND() = default;

  // Reads and validates a long-format CSV. Throws LoadError (file:line: what)
  // on a missing file, bad number, incomplete grid or out-of-order rows.
  static TableND load_csv(const std::string& path);

  // Builds from breakpoints and values in row-major order (last axis fastest).
  // Throws std::invalid_argument on inconsistent sizes or non-increasing
  // breakpoints. `names` may be empty (axes are then called x0, x1, ...).
  static TableND from_grid(std::vector<std::string> names,
                           std::vector<std::vector<double>> breakpoints,
                           std::vector<double> values);

  // Clamped multilinear interpolation at x[0..dims()-1]. A NaN coordinate gives NaN.
  double eval(const double* x) const;
  // Same, and adds 1 to `out_of_range` when any coordinate lies outside its
  // breakpoint range (so was clamped).
  double eval_counted(const double* x, std::uint64_t& out_of_range) const;

  std::size_t dims() const { return bp_.size(); }
  const std::vector<std::string>& axis_names() const { return names_; }
  // Index of the axis called `name`; throws std::out_of_range naming the table if absent.
  std::size_t axis(const std::string& name) const;
  const std::vector<double>& breakpoints(std::size_t axis) const { return bp_[axis]; }
  const std::vector<double>& values() const { return values_; }
  // Metadata from the CSV comment lines (`# name:`, `# units:`); empty if absent.
  const std::string& name() const { return name_; }
  const std::string& units() const { return units_; }
  const std::string& source_file() const { return file_; }

 private:
  void finish();  // validates and computes strides
  template <bool kCount>
  double eval_impl(const double* x, std::uint64_t* out_of_range) const;

  std::vector<std::string> names_;
  std::vector<std::vector<double>> bp_;
  std::vector<double> values_;
  std::vector<std::size_t> stride_;
  std::string name_, units_, file_;
};

}  // namespace arfds
