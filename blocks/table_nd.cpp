#include "blocks/table_nd.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "engine/kernel/error.hpp"
#include "engine/kernel/input_cache.hpp"

namespace arfds {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// The comma-separated fields of `line`, trimmed, into `out` (reused line after line, so a
// table's rows cost no allocation each).
void split_commas(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (;;) {
    std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

// The payload layout's name and version (TableND::cache_payload).
constexpr std::string_view kCacheKind = "csv-table/1";

[[noreturn]] void fail_at(const std::string& file, int line, const std::string& msg, int column = 1) {
  throw LoadError(SourceLocation{file, line, line > 0 ? column : 0}, "", msg);
}

}  // namespace

TableND TableND::from_grid(std::vector<std::string> names,
                           std::vector<std::vector<double>> breakpoints,
                           std::vector<double> values) {
  TableND t;
  t.bp_ = std::move(breakpoints);
  t.values_ = std::move(values);
  if (names.empty())
    for (std::size_t k = 0; k < t.bp_.size(); ++k) names.push_back("x" + std::to_string(k));
  t.names_ = std::move(names);
  t.finish();
  return t;
}

void TableND::finish() {
  const std::size_t d = bp_.size();
  if (d == 0) throw std::invalid_argument("table has no independent variable");
  if (d > kMaxDims)
    throw std::invalid_argument("table has " + std::to_string(d) + " dimensions; at most " +
                                std::to_string(kMaxDims) + " are supported");
  if (names_.size() != d)
    throw std::invalid_argument("table has " + std::to_string(names_.size()) +
                                " axis names for " + std::to_string(d) + " axes");
  std::size_t count = 1;
  for (std::size_t k = 0; k < d; ++k) {
    const auto& b = bp_[k];
    if (b.empty()) throw std::invalid_argument("axis '" + names_[k] + "' has no breakpoints");
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (!std::isfinite(b[i]))
        throw std::invalid_argument("axis '" + names_[k] + "' has a non-finite breakpoint");
      if (i > 0 && !(b[i] > b[i - 1]))
        throw std::invalid_argument("axis '" + names_[k] +
                                    "': breakpoints must be strictly increasing (" +
                                    std::to_string(b[i - 1]) + " then " + std::to_string(b[i]) +
                                    ")");
    }
    // Interpolation divides by breakpoint differences: their span must be a double.
    if (!std::isfinite(b.back() - b.front()))
      throw std::invalid_argument("axis '" + names_[k] + "': the breakpoints span more than a double holds");
    // 256^8 wrapped to 0 unchecked, and a table of no values was read past its end.
    if (__builtin_mul_overflow(count, b.size(), &count))
      throw std::invalid_argument("the grid has more than 2^64 points");
  }
  if (values_.size() != count)
    throw std::invalid_argument("table has " + std::to_string(values_.size()) +
                                " values; the grid needs " + std::to_string(count));
  // Each interpolation is lo + f (hi - lo): finite when every value is, and their span too
  // (-1e308 and 1e308 gave inf between them).
  double vmin = 0.0, vmax = 0.0;
  for (std::size_t i = 0; i < values_.size(); ++i) {
    const double v = values_[i];
    if (!std::isfinite(v)) throw std::invalid_argument("table value " + std::to_string(i + 1) + " is not finite");
    vmin = i ? std::min(vmin, v) : v;
    vmax = i ? std::max(vmax, v) : v;
  }
  if (!std::isfinite(vmax - vmin)) throw std::invalid_argument("the table's values span more than a double holds");
  dims_ = d;
  stride_[d - 1] = 1;
  for (std::size_t k = d - 1; k-- > 0;) stride_[k] = stride_[k + 1] * bp_[k + 1].size();
  for (std::size_t k = 0; k < d; ++k) step_[k] = bp_[k].size() > 1 ? stride_[k] : 0;
}

TableND TableND::load_csv(const std::string& path) {
  const std::string text = input_cache::read_input_file(path, kMaxInputFileBytes, "table");
  TableND t;
  if (auto payload = input_cache::find(kCacheKind, text); payload && t.from_cache_payload(*payload)) {
    t.file_ = path;
    return t;
  }
  t = TableND();
  t.file_ = path;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  // Rows stored flat, ncol numbers each (d coordinates then the value): 8 ncol
  // bytes a row, where a vector per row cost ~76 (docs/hardening.md).
  std::vector<double> rows;
  std::vector<int> row_line;
  std::vector<std::string_view> cells;
  std::size_t ncol = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::string_view sv = trim(line);
    if (sv.empty()) continue;
    if (sv.front() == '#') {
      sv.remove_prefix(1);
      sv = trim(sv);
      auto meta = [&](std::string_view key, std::string& dst) {
        if (sv.substr(0, key.size()) == key && dst.empty())
          dst = std::string(trim(sv.substr(key.size())));
      };
      meta("name:", t.name_);
      meta("units:", t.units_);
      continue;
    }
    split_commas(sv, cells);
    if (ncol == 0) {  // header
      if (cells.size() < 2 || cells.back() != "value")
        fail_at(path, lineno,
                "header must name the independent variables and end with 'value'");
      ncol = cells.size();
      for (std::size_t k = 0; k + 1 < ncol; ++k) {
        if (cells[k].empty()) fail_at(path, lineno, "empty column name in header");
        if (std::find(t.names_.begin(), t.names_.end(), cells[k]) != t.names_.end())
          fail_at(path, lineno, "column name '" + std::string(cells[k].substr(0, 60)) + "' appears twice in the header");
        t.names_.emplace_back(cells[k]);
      }
      continue;
    }
    if (cells.size() != ncol)
      fail_at(path, lineno,
              "row has " + std::to_string(cells.size()) + " fields, header has " +
                  std::to_string(ncol));
    const std::size_t at = rows.size();
    rows.resize(at + ncol);
    double* row = rows.data() + at;
    for (std::size_t k = 0; k < ncol; ++k) {
      const char* b = cells[k].data();
      const char* e = b + cells[k].size();
      if (b != e && *b == '+') ++b;
      auto [p, ec] = std::from_chars(b, e, row[k]);
      if (ec != std::errc() || p != e || !std::isfinite(row[k]))
        fail_at(path, lineno, "field " + std::to_string(k + 1) + " ('" +
                                  (cells[k].size() > 40 ? std::string(cells[k].substr(0, 40)) + "...' of " +
                                                              std::to_string(cells[k].size()) + " characters"
                                                        : std::string(cells[k]) + "'") +
                                  ") is not a finite number",
                static_cast<int>(cells[k].data() - line.data()) + 1);  // the field's column
    }
    row_line.push_back(lineno);
  }
  if (ncol == 0) fail_at(path, lineno, "no header row");
  if (rows.empty()) fail_at(path, lineno, "no data rows");
  const std::size_t nrows = rows.size() / ncol;
  const std::size_t d = ncol - 1;
  if (d > kMaxDims) fail_at(path, 0, "too many independent variables");
  // Breakpoints: the sorted distinct values of each column; then every row must
  // be the grid point its position implies (full grid, lexicographic, last fastest).
  t.bp_.resize(d);
  std::size_t count = 1;
  std::vector<double> column;  // one scratch buffer for every axis
  column.reserve(nrows);
  for (std::size_t k = 0; k < d; ++k) {
    column.clear();
    for (std::size_t r = 0; r < nrows; ++r) column.push_back(rows[r * ncol + k]);
    std::sort(column.begin(), column.end());
    column.erase(std::unique(column.begin(), column.end()), column.end());
    t.bp_[k].assign(column.begin(), column.end());
    count *= t.bp_[k].size();
    if (count > nrows) break;  // already more grid points than rows
  }
  std::vector<double>().swap(column);
  if (nrows != count)
    fail_at(path, row_line.back(),
            "incomplete grid: " + std::to_string(nrows) + " rows, but the breakpoints "
            "found need " + (count > nrows ? "more" : std::to_string(count)) +
            " (every combination exactly once)");
  t.values_.resize(count);
  std::vector<std::size_t> idx(d, 0);
  for (std::size_t r = 0; r < nrows; ++r) {
    const double* row = rows.data() + r * ncol;
    for (std::size_t k = 0; k < d; ++k)
      if (row[k] != t.bp_[k][idx[k]])
        fail_at(path, row_line[r],
                "row out of grid order: column '" + t.names_[k] + "' should be " +
                    std::to_string(t.bp_[k][idx[k]]) +
                    " (rows in lexicographic order, last variable fastest)");
    t.values_[r] = row[d];
    for (std::size_t k = d; k-- > 0;) {  // odometer increment, last axis fastest
      if (++idx[k] < t.bp_[k].size()) break;
      idx[k] = 0;
    }
  }
  try {
    t.finish();
  } catch (const std::invalid_argument& e) {
    fail_at(path, 0, e.what());
  }
  if (!input_cache::directory().empty()) input_cache::store(kCacheKind, text, t.cache_payload());
  return t;
}

std::string TableND::cache_payload() const {
  input_cache::Writer w;
  w.str(name_);
  w.str(units_);
  w.u64(names_.size());
  for (const auto& n : names_) w.str(n);
  w.u64(bp_.size());
  for (const auto& b : bp_) {
    w.u64(b.size());
    w.raw(b.data(), b.size() * sizeof(double));
  }
  w.u64(values_.size());
  w.raw(values_.data(), values_.size() * sizeof(double));
  return w.bytes();
}

bool TableND::from_cache_payload(const std::string& payload) {
  input_cache::Reader r(payload);
  auto doubles = [&r](std::vector<double>& v) {
    const std::uint64_t n = r.u64();
    if (r.failed() || n > r.remaining() / sizeof(double)) return false;
    v.resize(n);
    return r.get(v.data(), n * sizeof(double));
  };
  name_ = r.str();
  units_ = r.str();
  const std::uint64_t d = r.u64();
  if (r.failed() || d > kMaxDims) return false;
  names_.resize(d);
  for (auto& n : names_) n = r.str();
  if (r.u64() != d) return false;
  bp_.resize(d);
  for (auto& b : bp_)
    if (!doubles(b)) return false;
  if (!doubles(values_) || !r.done()) return false;
  for (const auto& n : names_)
    if (n.empty()) return false;
  for (double v : values_)
    if (!std::isfinite(v)) return false;
  try {
    finish();  // the same checks as a parsed table: a damaged payload is refused here
  } catch (const std::invalid_argument&) {
    return false;
  }
  return true;
}

std::size_t TableND::axis(const std::string& name) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name) return k;
  std::string have;
  for (const auto& n : names_) have += (have.empty() ? "" : ", ") + n;
  throw std::out_of_range("table '" + (name_.empty() ? file_ : name_) + "' has no axis '" +
                          name + "' (axes: " + have + ")");
}

double TableND::eval_located(const AxisPoint* at) const {
  const std::size_t d = dims_;
  const double* v = values_.data();
  // Specialised 1-, 2- and 3-D paths: the aero tables are (mach, alpha[, deflection]).
  // step_[k] is 0 on a one-breakpoint axis, so its "upper" corner is the lower one.
  if (d == 1) {
    const double* p = v + at[0].index;
    return p[0] + at[0].frac * (p[step_[0]] - p[0]);
  }
  if (d == 2) {
    const std::size_t s0 = step_[0], s1 = step_[1];
    const double f1 = at[1].frac;
    const double* p = v + at[0].index * stride_[0] + at[1].index;
    const double a = p[0] + f1 * (p[s1] - p[0]);
    const double b = p[s0] + f1 * (p[s0 + s1] - p[s0]);
    return a + at[0].frac * (b - a);
  }
  if (d == 3) {
    const std::size_t s0 = step_[0], s1 = step_[1], s2 = step_[2];
    const double f1 = at[1].frac, f2 = at[2].frac;
    const double* p = v + at[0].index * stride_[0] + at[1].index * stride_[1] + at[2].index;
    auto lerp2 = [&](const double* q) {
      const double a = q[0] + f2 * (q[s2] - q[0]);
      const double b = q[s1] + f2 * (q[s1 + s2] - q[s1]);
      return a + f1 * (b - a);
    };
    const double a = lerp2(p), b = lerp2(p + s0);
    return a + at[0].frac * (b - a);
  }
  // General case: interpolate the 2^d corners, reducing one axis at a time
  // (last axis first) in a fixed-size stack buffer.
  std::size_t base = 0;
  for (std::size_t k = 0; k < d; ++k) base += at[k].index * stride_[k];
  double corner[1u << kMaxDims];
  const std::size_t nc = std::size_t{1} << d;
  for (std::size_t c = 0; c < nc; ++c) {
    std::size_t off = base;
    for (std::size_t k = 0; k < d; ++k)
      if (c & (std::size_t{1} << (d - 1 - k))) off += step_[k];
    corner[c] = v[off];
  }
  // Bit (d-1-k) of the corner index selects the upper point of axis k.
  std::size_t n = nc;
  for (std::size_t k = d; k-- > 0;) {
    n >>= 1;
    const double f = at[k].frac;
    for (std::size_t c = 0; c < n; ++c) {
      const double lo = corner[2 * c], hi = corner[2 * c + 1];
      corner[c] = lo + f * (hi - lo);
    }
  }
  return corner[0];
}

template <bool kCount>
double TableND::eval_impl(const double* x, std::uint64_t* out_of_range) const {
  const std::size_t d = dims_;
  AxisPoint at[kMaxDims];
  bool clamped = false;
  for (std::size_t k = 0; k < d; ++k)
    clamped |= locate(bp_[k], x[k], at[k]);
  if constexpr (kCount) *out_of_range += clamped;
  return eval_located(at);
}

double TableND::eval(const double* x) const { return eval_impl<false>(x, nullptr); }

double TableND::eval_counted(const double* x, std::uint64_t& out_of_range) const {
  return eval_impl<true>(x, &out_of_range);
}

// Appended for the end-of-run clamp summary (Block::summarize); the same
// locate + eval_located as eval_impl, so the value is eval()'s.
double TableND::eval_counted_excess(const double* x, std::uint64_t& out_of_range, double* below,
                                    double* above) const {
  AxisPoint at[kMaxDims];
  bool clamped = false;
  for (std::size_t k = 0; k < dims(); ++k) {
    const std::vector<double>& b = bp_[k];
    if (locate(b, x[k], at[k])) {
      clamped = true;
      if (x[k] < b.front()) {
        if (b.front() - x[k] > below[k]) below[k] = b.front() - x[k];
      } else if (x[k] - b.back() > above[k]) {
        above[k] = x[k] - b.back();
      }
    }
  }
  out_of_range += clamped;
  return eval_located(at);
}

TableGroup TableGroup::build(const std::vector<const TableND*>& tables,
                             const std::vector<std::uint32_t>& axis) {
  if (tables.empty()) throw std::invalid_argument("table group has no table");
  const TableND& first = *tables.front();
  const std::size_t d = first.dims();
  if ((d != 2 && d != 3) || axis.size() != d)
    throw std::invalid_argument("table group: '" + first.name() +
                                "' must have 2 or 3 axes, one number for each");
  for (const TableND* t : tables) {
    bool same = t->dims() == d;
    for (std::size_t a = 0; same && a < d; ++a) same = t->breakpoints(a) == first.breakpoints(a);
    if (!same)
      throw std::invalid_argument("table group: '" + t->name() + "' is not on the grid of '" +
                                  first.name() + "'");
  }
  TableGroup g;
  g.k_ = tables.size();
  g.dims_ = d;
  for (std::size_t a = 0; a < d; ++a) g.axis_[a] = axis[a];
  std::size_t n[3] = {1, 1, 1};
  for (std::size_t a = 0; a < d; ++a) n[a] = first.breakpoints(a).size();
  const std::size_t n_last = n[d - 1];
  // Table t's value at TableND index i, and the last-axis difference eval_located
  // forms there: to the next breakpoint (itself on a one-breakpoint axis); at the
  // last breakpoint, never a lower corner, 0.
  auto value = [&](std::size_t t, std::size_t i) { return tables[t]->values()[i]; };
  auto diff = [&](std::size_t t, std::size_t i) {
    if (n_last == 1) return value(t, i) - value(t, i);
    return i % n_last + 1 < n_last ? value(t, i + 1) - value(t, i) : 0.0;
  };
  if (d == 2) {
    g.lanes_ = (g.k_ + 1) / 2 * 2;
    g.stride_[1] = 2 * g.lanes_;  // lanes_ / 2 units of 4 numbers
    g.stride_[0] = n[1] * g.stride_[1];
    g.step_[0] = n[0] > 1 ? g.stride_[0] : 0;
    g.values_.resize(n[0] * g.stride_[0]);
    for (std::size_t i0 = 0; i0 < n[0]; ++i0)
      for (std::size_t i1 = 0; i1 < n[1]; ++i1)
        for (std::size_t l = 0; l < g.lanes_; ++l) {
          const std::size_t t = std::min(l, g.k_ - 1);  // the padding lane: the last again
          const std::size_t i = i0 * n[1] + i1;         // TableND's index
          double* u = g.values_.data() + i0 * g.stride_[0] + i1 * g.stride_[1] + l / 2 * 4 + l % 2;
          u[0] = value(t, i);
          u[2] = diff(t, i);
        }
    return g;
  }
  g.lanes_ = g.k_;
  const std::size_t m0 = n[0] > 1 ? n[0] - 1 : 1;  // rows i0 that can be lower corners
  const std::size_t up = n[0] > 1 ? n[1] * n[2] : 0;  // TableND's step along axis 0
  g.stride_[0] = 4 * g.k_;
  g.stride_[2] = m0 * g.stride_[0];
  g.stride_[1] = n[2] * g.stride_[2];
  g.step_[1] = n[1] > 1 ? g.stride_[1] : 0;
  g.values_.resize(n[1] * g.stride_[1]);
  for (std::size_t i1 = 0; i1 < n[1]; ++i1)
    for (std::size_t i2 = 0; i2 < n[2]; ++i2)
      for (std::size_t i0 = 0; i0 < m0; ++i0)
        for (std::size_t t = 0; t < g.k_; ++t) {
          const std::size_t i = (i0 * n[1] + i1) * n[2] + i2;  // TableND's index
          double* u = g.values_.data() + i0 * g.stride_[0] + i1 * g.stride_[1] +
                      i2 * g.stride_[2] + 4 * t;
          u[0] = value(t, i);
          u[1] = value(t, i + up);
          u[2] = diff(t, i);
          u[3] = diff(t, i + up);
        }
  return g;
}

void TableGroup::eval_located(const std::uint32_t* index, const double* frac, double* out) const {
  if (dims_ == 2)
    run_2d(index, frac, [out](std::size_t l, V2 r) {
      out[l] = r[0];
      out[l + 1] = r[1];
    });
  else
    run_3d(index, frac, [out](std::size_t l, double r) { out[l] = r; });
}

}  // namespace arfds
