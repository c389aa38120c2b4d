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
  // Same as eval_counted, and per axis k keeps the largest distance x[k] lay
  // below the first breakpoint (below[k]) or above the last (above[k]), in the
  // axis's units: below[k] = max(below[k], b_min - x[k]) when x[k] < b_min.
  // The caller zeroes below/above once; nothing is allocated.
  double eval_counted_excess(const double* x, std::uint64_t& out_of_range, double* below, double* above) const;

  // One axis located: segment `index` (breakpoints index, index+1) and fraction
  // `frac` in [0, 1] along it.
  // (No default member initialisers: arrays of them live uninitialised on the
  // stack of the per-pass path.)
  struct AxisPoint {
    std::size_t index;
    double frac;
  };
  // Locates x on strictly increasing breakpoints `b`, clamped at both ends.
  // Returns true when x lay outside [b.front(), b.back()] (so was clamped).
  static bool locate(const std::vector<double>& b, double x, AxisPoint& at) {
    const double* p = b.data();
    const std::size_t n = b.size();
    if (n == 1) {
      at = {0, 0.0};
      return x != p[0];
    }
    if (x <= p[0]) {
      at = {0, 0.0};
      return x < p[0];
    }
    if (x >= p[n - 1]) {
      at = {n - 2, 1.0};
      return x > p[n - 1];
    }
    // Binary search on the interior; x is strictly inside (p[0], p[n-1]) or NaN.
    std::size_t lo = 0, hi = n - 1;  // invariant p[lo] < x < p[hi] (for non-NaN x)
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) >> 1;
      if (x < p[mid]) hi = mid;
      else lo = mid;
    }
    at = {lo, (x - p[lo]) / (p[lo + 1] - p[lo])};  // NaN stays NaN
    return false;
  }
  // Multilinear interpolation with every axis already located (at[0..dims()-1],
  // each on this table's own breakpoints). Tables that share an axis locate it
  // once and interpolate many times (AeroDatabase); eval() is locate + this.
  double eval_located(const AxisPoint* at) const;
  // The same for a table known to have 2 or 3 axes, inline (the aero data base's
  // per-pass path: no dispatch, no call).
  double eval_located_2d(const AxisPoint& a0, const AxisPoint& a1) const {
    const double* p = values_.data() + a0.index * stride_[0] + a1.index;
    const std::size_t s0 = step_[0], s1 = step_[1];
    const double a = p[0] + a1.frac * (p[s1] - p[0]);
    const double b = p[s0] + a1.frac * (p[s0 + s1] - p[s0]);
    return a + a0.frac * (b - a);
  }
  double eval_located_3d(const AxisPoint& a0, const AxisPoint& a1, const AxisPoint& a2) const {
    const double* p = values_.data() + a0.index * stride_[0] + a1.index * stride_[1] + a2.index;
    const std::size_t s0 = step_[0], s1 = step_[1], s2 = step_[2];
    const double f1 = a1.frac, f2 = a2.frac;
    const double* q = p;
    const double qa = q[0] + f2 * (q[s2] - q[0]);
    const double qb = q[s1] + f2 * (q[s1 + s2] - q[s1]);
    const double lo = qa + f1 * (qb - qa);
    q = p + s0;
    const double ra = q[0] + f2 * (q[s2] - q[0]);
    const double rb = q[s1] + f2 * (q[s1 + s2] - q[s1]);
    const double hi = ra + f1 * (rb - ra);
    return lo + a0.frac * (hi - lo);
  }

  std::size_t dims() const { return dims_; }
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
  // Per-pass path: fixed arrays, no vector indirection.
  std::size_t dims_ = 0;
  std::size_t stride_[kMaxDims] = {};
  std::size_t step_[kMaxDims] = {};  // stride_, or 0 on a one-breakpoint axis
  std::string name_, units_, file_;
};

}  // namespace arfds
