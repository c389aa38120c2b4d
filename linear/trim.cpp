#include "linear/trim.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <sstream>

#include "linear/linearize.hpp"

namespace arfds::linear {

namespace {
// A free or forced value: a signal (forced) or a continuous state (written into x).
struct Target {
  std::uint32_t signal = 0;
  long state = -1;
};
Target resolve_value(const Diagram& d, const std::string& name, const char* role) {
  Target t;
  t.state = continuous_state_index(d, name);
  if (t.state < 0) t.signal = real_signal(d, name, role);
  return t;
}
constexpr const char* kRate = "d/dt:";
}  // namespace

TrimResult trim(OperatingPoint& op, const TrimSpec& spec) {
  const Diagram& d = op.diagram();
  Simulation& sim = op.sim();
  if (spec.free.empty() || spec.equations.empty()) throw LinearError("trim needs at least one free signal and one equation");
  std::vector<Target> fid, forced;
  std::vector<Target> eid;  // state >= 0: the derivative of that state
  for (const auto& f : spec.free) {
    fid.push_back(resolve_value(d, f.signal, "free"));
    if (!std::isfinite(f.lo) || !std::isfinite(f.hi) || !std::isfinite(f.initial) || !(f.lo <= f.hi))
      throw LinearError("free signal '" + f.signal + "': bounds must be finite with lower <= upper");
  }
  for (const auto& e : spec.equations) {
    Target t;
    if (e.signal.rfind(kRate, 0) == 0) {
      const std::string st = e.signal.substr(std::string(kRate).size());
      t.state = continuous_state_index(d, st);
      if (t.state < 0)
        throw LinearError("equation '" + e.signal + "': '" + st + "' is not a continuous state of diagram '" + d.name() +
                          "' (write d/dt:BLOCK.x[I])");
    } else {
      t.signal = real_signal(d, e.signal, "equation");
    }
    eid.push_back(t);
    if (!std::isfinite(e.target) || !(e.tolerance > 0)) throw LinearError("equation '" + e.signal + "': target and tolerance must be finite, tolerance > 0");
  }
  for (const auto& [name, v] : spec.force) {
    forced.push_back(resolve_value(d, name, "forced"));
    if (!std::isfinite(v)) throw LinearError("forced signal '" + name + "' must be finite");
  }
  // Each value is free once or forced once: a repeat was reported as a singular Jacobian
  // ("changes no equation"), and a free value also forced silently lost its force.
  auto same = [](const Target& a, const Target& b) { return a.state == b.state && (a.state >= 0 || a.signal == b.signal); };
  for (std::size_t j = 0; j < fid.size(); ++j) {
    for (std::size_t k = 0; k < j; ++k)
      if (same(fid[j], fid[k])) throw LinearError("free signal '" + spec.free[j].signal + "' is listed twice");
    for (std::size_t k = 0; k < forced.size(); ++k)
      if (same(fid[j], forced[k]))
        throw LinearError("'" + spec.free[j].signal + "' is both free and forced (to " + spec.force[k].first + " = " +
                          std::to_string(spec.force[k].second) + "); give it one role");
  }
  for (std::size_t j = 0; j < forced.size(); ++j)
    for (std::size_t k = 0; k < j; ++k)
      if (same(forced[j], forced[k])) throw LinearError("forced signal '" + spec.force[j].first + "' is listed twice");
  auto put = [&](const Target& t, double v) {
    if (t.state >= 0)
      sim.context().x[static_cast<std::size_t>(t.state)] = v;
    else
      sim.override_signal(t.signal, v);
  };
  const auto n = static_cast<Eigen::Index>(fid.size()), m = static_cast<Eigen::Index>(eid.size());
  Eigen::VectorXd lo(n), hi(n), x(n), tol(m);
  for (Eigen::Index j = 0; j < n; ++j) {
    lo[j] = spec.free[static_cast<std::size_t>(j)].lo;
    hi[j] = spec.free[static_cast<std::size_t>(j)].hi;
    x[j] = std::min(std::max(spec.free[static_cast<std::size_t>(j)].initial, lo[j]), hi[j]);
  }
  for (Eigen::Index i = 0; i < m; ++i) tol[i] = spec.equations[static_cast<std::size_t>(i)].tolerance;
  auto F = [&](const Eigen::VectorXd& v) {
    op.restore();
    for (std::size_t k = 0; k < forced.size(); ++k) put(forced[k], spec.force[k].second);
    for (Eigen::Index j = 0; j < n; ++j) put(fid[static_cast<std::size_t>(j)], v[j]);
    sim.reevaluate();
    Eigen::VectorXd r(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const Target& t = eid[static_cast<std::size_t>(i)];
      const double y = t.state >= 0 ? sim.context().xdot[static_cast<std::size_t>(t.state)] : sim.computed_value(t.signal);
      r[i] = y - spec.equations[static_cast<std::size_t>(i)].target;
    }
    if (!r.allFinite()) throw LinearError("an equation is not finite at the trial point");
    return r;
  };
  auto jac = [&](const Eigen::VectorXd& v) {
    Eigen::MatrixXd J(m, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double dv = 1e-6 * std::max(std::fabs(v[j]), 1.0);
      Eigen::VectorXd a = v, b = v;
      a[j] = std::min(v[j] + dv, hi[j]);
      b[j] = std::max(v[j] - dv, lo[j]);
      if (a[j] == b[j]) {
        J.col(j).setZero();
        continue;
      }
      J.col(j) = (F(a) - F(b)) / (a[j] - b[j]);
    }
    return J;
  };
  auto cond = [](const Eigen::MatrixXd& J) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    const auto s = svd.singularValues();
    const double smin = s[s.size() - 1];
    return smin > 0 ? s[0] / smin : std::numeric_limits<double>::infinity();
  };
  auto met = [&](const Eigen::VectorXd& r) { return (r.cwiseAbs().array() <= tol.array()).all(); };

  TrimResult res;
  Eigen::VectorXd r = F(x);
  Eigen::MatrixXd J = jac(x);
  for (Eigen::Index j = 0; j < n; ++j)
    if (J.col(j).cwiseAbs().maxCoeff() == 0.0)
      throw LinearError("the trim Jacobian is singular: free signal '" + spec.free[static_cast<std::size_t>(j)].signal +
                        "' changes no equation at the start point");
  double lambda = 1e-3;
  int it = 0;
  while (!met(r) && it < spec.max_iterations) {
    ++it;
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::MatrixXd M = JtJ;
      M.diagonal() += lambda * (JtJ.diagonal().array() + 1e-12).matrix();
      Eigen::VectorXd step = M.ldlt().solve(-g);
      Eigen::VectorXd xn = (x + step).cwiseMax(lo).cwiseMin(hi);
      const Eigen::VectorXd rn = F(xn);
      if (rn.squaredNorm() < r.squaredNorm()) {
        x = xn;
        r = rn;
        lambda = std::max(lambda / 3, 1e-12);
        improved = true;
        break;
      }
      lambda *= 4;
    }
    if (!improved) break;
    J = jac(x);
  }
  res.iterations = it;
  res.converged = met(r);
  res.condition = cond(J);
  for (Eigen::Index j = 0; j < n; ++j) {
    res.values.push_back(x[j]);
    res.at_bound.push_back(x[j] <= lo[j] || x[j] >= hi[j]);
  }
  for (Eigen::Index i = 0; i < m; ++i) res.residuals.push_back(r[i]);
  if (!res.converged) {
    Eigen::Index worst = 0;
    (r.cwiseAbs().array() / tol.array()).maxCoeff(&worst);
    std::ostringstream o;
    o.precision(6);
    o << "trim not found after " << it << " iterations: equation '" << spec.equations[static_cast<std::size_t>(worst)].signal
      << "' = " << spec.equations[static_cast<std::size_t>(worst)].target << " misses by " << r[worst] << " (tolerance "
      << tol[worst] << ")";
    for (Eigen::Index j = 0; j < n; ++j)
      if (res.at_bound[static_cast<std::size_t>(j)])
        o << "; free '" << spec.free[static_cast<std::size_t>(j)].signal << "' is at its bound " << x[j];
    res.message = o.str();
  }
  op.restore();
  for (const auto* list : {&fid, &forced})
    for (const auto& t : *list)
      if (t.state < 0 && !op.is_held(t.signal)) sim.release_signal(t.signal);
  return res;
}

}  // namespace arfds::linear
