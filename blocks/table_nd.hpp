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
    return locate(b.data(), b.size(), x, at);
  }
  // The same on breakpoints p[0..n-1] (n >= 1).
  static bool locate(const double* p, std::size_t n, double x, AxisPoint& at) {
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
  // locate() starting from `hint`, the segment found last time on these
  // breakpoints (any value is safe; it becomes at.index). A flight condition
  // moves little between passes, so two comparisons usually replace the search.
  // Result and return value are locate()'s bit for bit: the shortcut takes only
  // x strictly inside the segment, or on its lower breakpoint when that is not
  // p[0] (locate answers x == p[0] with frac +0.0, which (x - p[0]) / ... is not
  // for x = -0.0 on a breakpoint +0.0). NaN and the ends go to locate().
  static bool locate_hinted(const double* p, std::size_t n, double x, std::uint32_t& hint,
                            AxisPoint& at) {
    const std::size_t h = hint;
    if (h < n - 1) [[likely]] {
      const double* q = p + h;
      const double lo = q[0], hi = q[1];
      if (x < hi && (lo < x || (h != 0 && lo == x))) [[likely]] {
        at = {h, (x - lo) / (hi - lo)};  // the binary search's expression
        return false;
      }
    }
    const bool clamped = locate(p, n, x, at);
    hint = static_cast<std::uint32_t>(at.index);
    return clamped;
  }
  // Multilinear interpolation with every axis already located (at[0..dims()-1],
  // each on this table's own breakpoints). Tables that share an axis locate it
  // once and interpolate many times (AeroDatabase); eval() is locate + this.
  double eval_located(const AxisPoint* at) const;
  // The same for a table known to have 2 or 3 axes, inline (no dispatch, no call);
  // eval_located's 2-D / 3-D arithmetic, which TableGroup repeats for many tables.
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
  // The parsed table as the input cache (engine/kernel/input_cache.hpp) stores it, and back
  // (false: a payload that is not a whole, valid table).
  std::string cache_payload() const;
  bool from_cache_payload(const std::string& payload);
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

// 2-D or 3-D tables on one grid (the same breakpoints on every axis), laid out
// for a model that evaluates them all at one point on every pass (the aero data
// base): one address computation serves all of them, and the arithmetic runs on
// two numbers at a time (a two-double vector: SSE2 on x86-64, plain code
// elsewhere). It is TableND::eval_located_2d / _3d's arithmetic, the same
// expressions in the same order on the same doubles -- only the differences
// along the last axis, (q[s_last] - q[0]), are formed once at load -- so every
// result equals its table's own bit for bit (tests/blocks/test_table_nd.cpp).
// The values come in units of four numbers, two values then their last-axis
// differences (to the next breakpoint; 0 at the last):
//  2-D: the lanes are two tables, a and b of eval_located_2d for both at once;
//       grid point (i0, i1) holds one unit per pair of tables. An odd count is
//       padded with a copy of the last table, which computes its value again.
//  3-D: the lanes are one table's rows i0 and i0+1, lo and hi of
//       eval_located_3d; point (i1, i2, i0) holds one unit per table.
// Axes are evaluated at points the caller located, by the caller's number for
// each (index[id] and frac[id] at evaluation are that TableND::AxisPoint), so
// groups on a common axis share one search. Immutable, like TableND.
class TableGroup {
 public:
  TableGroup() = default;  // empty: assign a build() before evaluating
  // `tables` have the same breakpoints on every axis, two or three axes; axis[a]
  // is the caller's number for axis a. Throws std::invalid_argument otherwise.
  static TableGroup build(const std::vector<const TableND*>& tables,
                          const std::vector<std::uint32_t>& axis);

  std::size_t size() const { return k_; }  // tables
  std::size_t dims() const { return dims_; }
  // Results evaluated: size(), or a 2-D group of odd size one more (its
  // padding lane, the last table again).
  std::size_t lanes() const { return lanes_; }

  // Every lane at the located points: lane l's result goes to dst[slot[l]]. No allocation.
  void eval_located(const std::uint32_t* index, const double* frac, double* dst,
                    const std::uint32_t* slot) const {
    if (dims_ == 2) eval_located_2d(index, frac, dst, slot);
    else eval_located_3d(index, frac, dst, slot);
  }
  // The same for a group known to be 2-D, or 3-D.
  void eval_located_2d(const std::uint32_t* index, const double* frac, double* dst,
                       const std::uint32_t* slot) const {
    run_2d(index, frac, [dst, slot](std::size_t l, V2 r) {
      dst[slot[l]] = r[0];
      dst[slot[l + 1]] = r[1];
    });
  }
  void eval_located_3d(const std::uint32_t* index, const double* frac, double* dst,
                       const std::uint32_t* slot) const {
    run_3d(index, frac, [dst, slot](std::size_t l, double r) { dst[slot[l]] = r; });
  }
  // The same into out[0 .. lanes()-1].
  void eval_located(const std::uint32_t* index, const double* frac, double* out) const;

 private:
  // GCC/Clang lower the operators to SSE2 packed-double instructions on x86-64,
  // each lane rounded exactly as the scalar operation would be.
  typedef double V2 __attribute__((vector_size(16)));
  static V2 load2(const double* p) {
    V2 v;
    __builtin_memcpy(&v, p, sizeof v);  // unaligned load
    return v;
  }
  static V2 both(double x) { return V2{x, x}; }

  // Lanes l, l+1 (tables), then store(l, both results).
  template <class Store>
  void run_2d(const std::uint32_t* index, const double* frac, Store&& store) const {
    const double* p = values_.data() + index[axis_[0]] * stride_[0] + index[axis_[1]] * stride_[1];
    const std::size_t s0 = step_[0];
    const V2 f0 = both(frac[axis_[0]]), f1 = both(frac[axis_[1]]);
    std::size_t l = 0;
    do {  // lanes_ >= 2
      const V2 a = load2(p) + f1 * load2(p + 2);
      const V2 b = load2(p + s0) + f1 * load2(p + s0 + 2);
      store(l, a + f0 * (b - a));
      p += 4;
    } while ((l += 2) < lanes_);
  }
  // Lane l (a table): (qa, ra), (qb, rb), (lo, hi), then store(l, result).
  template <class Store>
  void run_3d(const std::uint32_t* index, const double* frac, Store&& store) const {
    const double* p = values_.data() + index[axis_[0]] * stride_[0] +
                      index[axis_[1]] * stride_[1] + index[axis_[2]] * stride_[2];
    const std::size_t s1 = step_[1];
    const double f0 = frac[axis_[0]];
    const V2 f1 = both(frac[axis_[1]]), f2 = both(frac[axis_[2]]);
    std::size_t l = 0;
    do {  // lanes_ >= 1
      const V2 a = load2(p) + f2 * load2(p + 2);
      const V2 b = load2(p + s1) + f2 * load2(p + s1 + 2);
      const V2 lohi = a + f1 * (b - a);
      store(l, lohi[0] + f0 * (lohi[1] - lohi[0]));
      p += 4;
    } while (++l < lanes_);
  }

  std::vector<double> values_;
  std::size_t k_ = 0, lanes_ = 0, dims_ = 0;
  std::uint32_t axis_[3] = {};
  // A point's offset in values_ is the sum of index * stride_; step_ is stride_,
  // or 0 on a one-breakpoint axis (2-D: axis 0; 3-D: axis 1).
  std::size_t stride_[3] = {};
  std::size_t step_[3] = {};
};

}  // namespace arfds
