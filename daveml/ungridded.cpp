// Ungridded DAVE-ML tables: the Delaunay triangulation of the points (Bowyer-Watson, at
// load), then linear interpolation in the triangle holding the input, or along the nearest
// hull edge outside. Each axis is scaled to the points' range before triangulating, so the
// triangles do not depend on the inputs' units (alpha in deg against Mach...).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "daveml/model.hpp"

namespace arfds::daveml {
namespace {

struct Tri {
  std::array<std::uint32_t, 3> v;
  double cx, cy, r2;  // circumcircle
};

bool circumcircle(const std::vector<double>& p, Tri& t) {
  const double ax = p[2 * t.v[0]], ay = p[2 * t.v[0] + 1], bx = p[2 * t.v[1]], by = p[2 * t.v[1] + 1];
  const double cx = p[2 * t.v[2]], cy = p[2 * t.v[2] + 1];
  const double d = 2.0 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
  if (d == 0.0) return false;
  const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  t.cx = (a2 * (by - cy) + b2 * (cy - ay) + c2 * (ay - by)) / d;
  t.cy = (a2 * (cx - bx) + b2 * (ax - cx) + c2 * (bx - ax)) / d;
  t.r2 = (ax - t.cx) * (ax - t.cx) + (ay - t.cy) * (ay - t.cy);
  return true;
}

}  // namespace

std::shared_ptr<const UngriddedTable> build_ungridded(std::vector<double> pts, std::size_t dims) {
  auto u = std::make_shared<UngriddedTable>();
  u->dims = dims;
  const std::size_t n = pts.size() / (dims + 1);
  if (dims == 1) {
    std::vector<std::pair<double, double>> xy(n);
    for (std::size_t i = 0; i < n; ++i) xy[i] = {pts[2 * i], pts[2 * i + 1]};
    std::sort(xy.begin(), xy.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 1; i < n; ++i)
      if (xy[i].first == xy[i - 1].first) throw std::invalid_argument("two dataPoints have the same coordinate");
    for (const auto& [x, v] : xy) u->x.push_back(x), u->v.push_back(v);
    return u;
  }
  // 2-D: coordinates scaled to [0, 1] on each axis.
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 2; ++k) lo[k] = std::min(lo[k], pts[3 * i + k]), hi[k] = std::max(hi[k], pts[3 * i + k]);
    u->v.push_back(pts[3 * i + 2]);
  }
  if (n < 3 || !(hi[0] > lo[0]) || !(hi[1] > lo[1]))
    throw std::invalid_argument("a two-input ungridded table needs at least three points not on one line");
  if (!std::isfinite(hi[0] - lo[0]) || !std::isfinite(hi[1] - lo[1]))
    throw std::invalid_argument("the points' coordinates span more than a double holds");
  if (n > kMaxUngriddedPoints)  // the triangulation at load is O(n^2), each evaluation O(n)
    throw std::invalid_argument(std::to_string(n) + " points; at most " + std::to_string(kMaxUngriddedPoints) +
                                " are supported in a two-input ungridded table");
  for (std::size_t k = 0; k < 2; ++k) u->lo[k] = lo[k], u->scale[k] = 1.0 / (hi[k] - lo[k]);
  std::vector<double> p(2 * (n + 3));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 2; ++k) p[2 * i + k] = (pts[3 * i + k] - lo[k]) * u->scale[k];
  {
    std::map<std::pair<double, double>, int> seen;
    for (std::size_t i = 0; i < n; ++i)
      if (!seen.emplace(std::make_pair(p[2 * i], p[2 * i + 1]), 0).second)
        throw std::invalid_argument("two dataPoints have the same coordinates");
  }
  // A super-triangle far around the unit square.
  const double S[6] = {-100.0, -100.0, 200.0, -100.0, -100.0, 200.0};
  for (std::size_t k = 0; k < 6; ++k) p[2 * n + k] = S[k];
  const auto N = static_cast<std::uint32_t>(n);
  std::vector<Tri> tris(1);
  tris[0].v = {N, N + 1, N + 2};
  circumcircle(p, tris[0]);
  for (std::uint32_t i = 0; i < N; ++i) {
    const double x = p[2 * i], y = p[2 * i + 1];
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;  // the cavity's edges, counted
    std::vector<Tri> keep;
    for (const Tri& t : tris) {
      const double dx = x - t.cx, dy = y - t.cy;
      if (dx * dx + dy * dy < t.r2 * (1.0 + 1e-12)) {
        for (int e = 0; e < 3; ++e) {
          std::uint32_t a = t.v[e], b = t.v[(e + 1) % 3];
          if (a > b) std::swap(a, b);
          ++edges[{a, b}];
        }
      } else {
        keep.push_back(t);
      }
    }
    for (const auto& [e, count] : edges) {
      if (count != 1) continue;
      Tri t;
      t.v = {e.first, e.second, i};
      if (circumcircle(p, t)) keep.push_back(t);
    }
    tris.swap(keep);
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const Tri& t : tris) {
    if (t.v[0] >= N || t.v[1] >= N || t.v[2] >= N) continue;
    for (int e = 0; e < 3; ++e) {
      u->tri.push_back(t.v[e]);
      std::uint32_t a = t.v[e], b = t.v[(e + 1) % 3];
      if (a > b) std::swap(a, b);
      ++uses[{a, b}];
    }
  }
  if (u->tri.empty()) throw std::invalid_argument("the dataPoints lie on one line: no triangle");
  for (const auto& [e, count] : uses)
    if (count == 1) u->hull.push_back(e.first), u->hull.push_back(e.second);
  u->x.assign(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(2 * n));
  return u;
}

double UngriddedTable::eval(const double* in) const {
  if (dims == 1) {
    const double x = in[0];
    if (std::isnan(x)) return x;
    if (x <= this->x.front()) return v.front();
    if (x >= this->x.back()) return v.back();
    const auto j = static_cast<std::size_t>(std::upper_bound(this->x.begin(), this->x.end(), x) - this->x.begin());
    const double t = (x - this->x[j - 1]) / (this->x[j] - this->x[j - 1]);
    return v[j - 1] + t * (v[j] - v[j - 1]);
  }
  double px = (in[0] - lo[0]) * scale[0], py = (in[1] - lo[1]) * scale[1];
  if (std::isnan(px) || std::isnan(py)) return std::numeric_limits<double>::quiet_NaN();
  // The points lie in [0, 1]^2 here. Beyond 1e300 a point is brought to 1e300 along its
  // direction (an infinite coordinate to 1e300), so the comparisons below stay finite.
  if (const double r = std::max(std::fabs(px), std::fabs(py)); r > 1e300) {
    if (std::isinf(r)) {
      px = std::isinf(px) ? std::copysign(1e300, px) : std::clamp(px, -1e300, 1e300);
      py = std::isinf(py) ? std::copysign(1e300, py) : std::clamp(py, -1e300, 1e300);
    } else {
      px *= 1e300 / r, py *= 1e300 / r;
    }
  }
  const double* q = x.data();
  for (std::size_t t = 0; t < tri.size(); t += 3) {  // barycentric coordinates
    const std::uint32_t a = tri[t], b = tri[t + 1], c = tri[t + 2];
    const double x1 = q[2 * b] - q[2 * a], y1 = q[2 * b + 1] - q[2 * a + 1];
    const double x2 = q[2 * c] - q[2 * a], y2 = q[2 * c + 1] - q[2 * a + 1];
    const double xp = px - q[2 * a], yp = py - q[2 * a + 1];
    const double det = x1 * y2 - x2 * y1;
    const double l1 = (xp * y2 - x2 * yp) / det, l2 = (x1 * yp - xp * y1) / det;
    constexpr double kEps = -1e-12;
    if (l1 >= kEps && l2 >= kEps && 1.0 - l1 - l2 >= kEps) return v[a] + l1 * (v[b] - v[a]) + l2 * (v[c] - v[a]);
  }
  // Outside: the nearest point of the hull. Candidates are compared by the difference of
  // their squared distances, (hc - hb)(hc + hb - 2p) in each coordinate, which keeps the
  // small terms: at x = 1e160 the squares overflowed (the result was NaN), and even scaled,
  // 1e320 + 1 and 1e320 + 0 are one number.
  double bx = 0.0, by = 0.0, val = std::numeric_limits<double>::quiet_NaN();
  bool have = false;
  for (std::size_t e = 0; e < hull.size(); e += 2) {
    const std::uint32_t a = hull[e], b = hull[e + 1];
    const double ex = q[2 * b] - q[2 * a], ey = q[2 * b + 1] - q[2 * a + 1];
    const double t = std::min(std::max(((px - q[2 * a]) * ex + (py - q[2 * a + 1]) * ey) / (ex * ex + ey * ey), 0.0), 1.0);
    const double hx = q[2 * a] + t * ex, hy = q[2 * a + 1] + t * ey;
    if (!have || (hx - bx) * (hx + bx - 2.0 * px) + (hy - by) * (hy + by - 2.0 * py) < 0.0) {
      bx = hx, by = hy, val = v[a] + t * (v[b] - v[a]);
      have = true;
    }
  }
  return val;
}

}  // namespace arfds::daveml
