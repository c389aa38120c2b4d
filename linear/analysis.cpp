#include "linear/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

namespace arfds::linear {

std::vector<Mode> modes(const LinearModel& m, std::size_t shape_terms) {
  std::vector<Mode> out;
  if (m.A.rows() == 0) return out;
  Eigen::EigenSolver<Eigen::MatrixXd> es(m.A, true);
  if (es.info() != Eigen::Success) throw LinearError("the eigenvalue computation did not converge");
  const auto ev = es.eigenvalues();
  const auto V = es.eigenvectors();
  for (Eigen::Index k = 0; k < ev.size(); ++k) {
    const cd lam = ev[k];
    if (lam.imag() < 0) continue;
    Mode md;
    md.eigenvalue = lam;
    if (m.h_s > 0) {
      if (std::abs(lam) == 0.0) {
        md.deadbeat = true;
        md.s = cd(-std::numeric_limits<double>::infinity(), 0);
      } else {
        md.s = std::log(lam) / m.h_s;
      }
    } else {
      md.s = lam;
    }
    md.wn_rad_s = md.deadbeat ? std::numeric_limits<double>::infinity() : std::abs(md.s);
    md.zeta = md.deadbeat ? 1.0 : (md.wn_rad_s > 0 ? -md.s.real() / md.wn_rad_s : 1.0);
    const Eigen::VectorXcd v = V.col(k);
    const double vmax = v.cwiseAbs().maxCoeff();
    std::vector<std::pair<std::size_t, double>> comp;
    for (Eigen::Index i = 0; i < v.size(); ++i) comp.emplace_back(static_cast<std::size_t>(i), std::abs(v[i]) / vmax);
    std::sort(comp.begin(), comp.end(), [](auto& a, auto& b) { return a.second > b.second; });
    comp.resize(std::min(shape_terms, comp.size()));
    md.shape = comp;
    out.push_back(md);
  }
  std::sort(out.begin(), out.end(), [](const Mode& a, const Mode& b) { return a.wn_rad_s < b.wn_rad_s; });
  return out;
}

cd frequency_response(const LinearModel& m, std::size_t in, std::size_t out, double w) {
  const Eigen::Index n = m.A.rows();
  const cd s = m.h_s > 0 ? std::exp(cd(0, w * m.h_s)) : cd(0, w);
  Eigen::MatrixXcd M = -m.A.cast<cd>();
  M.diagonal().array() += s;
  const Eigen::VectorXcd b = m.B.col(static_cast<Eigen::Index>(in)).cast<cd>();
  cd g = m.D(static_cast<Eigen::Index>(out), static_cast<Eigen::Index>(in));
  if (n > 0) {
    const Eigen::VectorXcd x = M.partialPivLu().solve(b);
    g += (m.C.row(static_cast<Eigen::Index>(out)).cast<cd>() * x)(0);
  }
  return g;
}

FrequencyEvaluator::FrequencyEvaluator(const LinearModel& m, std::size_t in, std::size_t out)
    : d_(m.D(static_cast<Eigen::Index>(out), static_cast<Eigen::Index>(in))), h_s_(m.h_s) {
  const Eigen::Index n = m.A.rows();
  if (n > 0) {
    Eigen::HessenbergDecomposition<Eigen::MatrixXd> hd(m.A);
    H_ = hd.matrixH();
    const Eigen::MatrixXd Q = hd.matrixQ();
    b_ = Q.transpose() * m.B.col(static_cast<Eigen::Index>(in));
    c_ = (m.C.row(static_cast<Eigen::Index>(out)) * Q).transpose();
  }
  M_.resize(n, n);
  y_.resize(n);
}

cd FrequencyEvaluator::operator()(double w) const {
  const Eigen::Index n = H_.rows();
  if (n == 0) return d_;
  const cd s = h_s_ > 0 ? std::exp(cd(0, w * h_s_)) : cd(0, w);
  // (sI - H) y = b by Gaussian elimination with partial pivoting on the Hessenberg form.
  M_ = -H_.cast<cd>();
  M_.diagonal().array() += s;
  y_ = b_.cast<cd>();
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::abs(M_(k + 1, k)) > std::abs(M_(k, k))) {
      M_.row(k).segment(k, n - k).swap(M_.row(k + 1).segment(k, n - k));
      std::swap(y_[k], y_[k + 1]);
    }
    if (M_(k, k) == cd(0)) continue;
    const cd f = M_(k + 1, k) / M_(k, k);
    if (f != cd(0)) {
      M_.row(k + 1).segment(k, n - k) -= f * M_.row(k).segment(k, n - k);
      y_[k + 1] -= f * y_[k];
    }
  }
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    cd acc = y_[k];
    for (Eigen::Index j = k + 1; j < n; ++j) acc -= M_(k, j) * y_[j];
    y_[k] = acc / M_(k, k);
  }
  cd g = d_;
  for (Eigen::Index i = 0; i < n; ++i) g += c_[i] * y_[i];
  return g;
}

LinearModel c2d_zoh(const LinearModel& m, double h) {
  if (m.h_s > 0) throw LinearError("c2d_zoh: the model is already discrete");
  if (!(h > 0) || !std::isfinite(h)) throw LinearError("c2d_zoh: the interval must be > 0");
  const Eigen::Index n = m.A.rows(), nu = m.B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + nu, n + nu);
  M.topLeftCorner(n, n) = m.A * h;
  M.topRightCorner(n, nu) = m.B * h;
  const Eigen::MatrixXd E = M.exp();
  LinearModel d = m;
  d.A = E.topLeftCorner(n, n);
  d.B = E.topRightCorner(n, nu);
  d.h_s = h;
  return d;
}

Margins loop_margins(const LinearModel& m, std::size_t in, std::size_t out, double w_min, double w_max, int points) {
  if (in >= m.inputs.size() || out >= m.outputs.size()) throw LinearError("loop_margins: no such input or output");
  if (!(w_min > 0) || !(w_max > w_min) || points < 2) throw LinearError("loop_margins: need 0 < w_min < w_max");
  if (m.h_s > 0) {
    w_max = std::min(w_max, std::numbers::pi / m.h_s * (1 - 1e-9));
    if (!(w_max > w_min)) {
      char b[160];
      std::snprintf(b, sizeof b, "the sample interval %.6g s is too long: its Nyquist frequency %.6g rad/s is below the "
                    "lowest frequency scanned, %.6g rad/s", m.h_s, std::numbers::pi / m.h_s, w_min);
      throw LinearError(b);
    }
  }
  Margins r;
  r.w_min = w_min;
  r.w_max = w_max;
  const FrequencyEvaluator G(m, in, out);
  auto L = [&](double w) { return -G(w); };
  auto gain_f = [&](double w) { return std::log(std::abs(L(w))); };  // 0 at a gain crossover
  // Phase crossover: Im L = 0 with Re L < 0.
  auto im_f = [&](double w) { return L(w).imag(); };
  auto bisect = [&](auto f, double a, double b) {
    double fa = f(a);
    for (int i = 0; i < 60; ++i) {
      const double c = std::sqrt(a * b);
      const double fc = f(c);
      if ((fa < 0) == (fc < 0)) {
        a = c;
        fa = fc;
      } else {
        b = c;
      }
    }
    return std::sqrt(a * b);
  };
  double wp = w_min;
  cd Lp = L(wp);
  for (int k = 1; k < points; ++k) {
    const double w = w_min * std::pow(w_max / w_min, static_cast<double>(k) / (points - 1));
    const cd Lw = L(w);
    if ((std::abs(Lp) < 1) != (std::abs(Lw) < 1)) {
      const double wc = bisect(gain_f, wp, w);
      double pm = std::arg(L(wc)) * 180 / std::numbers::pi + 180;
      while (pm > 180) pm -= 360;
      while (pm <= -180) pm += 360;
      r.gain_crossovers.push_back({wc, pm});
    }
    if ((Lp.imag() < 0) != (Lw.imag() < 0) && (Lp.real() < 0 || Lw.real() < 0)) {
      const double wc = bisect(im_f, wp, w);
      const cd Lc = L(wc);
      if (Lc.real() < 0) r.phase_crossovers.push_back({wc, -20 * std::log10(std::abs(Lc))});
    }
    wp = w;
    Lp = Lw;
  }
  const double inf = std::numeric_limits<double>::infinity();
  r.gain_margin_db = inf;
  r.gain_reduction_margin_db = -inf;
  for (const auto& c : r.phase_crossovers) {
    if (c.value >= 0 && c.value < r.gain_margin_db) {
      r.gain_margin_db = c.value;
      r.gm_w_rad_s = c.w_rad_s;
    }
    if (c.value < 0 && c.value > r.gain_reduction_margin_db) {
      r.gain_reduction_margin_db = c.value;
      r.gmr_w_rad_s = c.w_rad_s;
    }
  }
  r.phase_margin_deg = inf;
  for (const auto& c : r.gain_crossovers)
    if (std::fabs(c.value) < std::fabs(r.phase_margin_deg)) {
      r.phase_margin_deg = c.value;
      r.pm_w_rad_s = c.w_rad_s;
    }
  double lmax = 0;
  for (int k = 0; k < 50; ++k) lmax = std::max(lmax, std::abs(L(w_min * std::pow(w_max / w_min, k / 49.0))));
  r.active = lmax > 1e-6;  // a loop gain below 1e-6 everywhere is no loop
  // Roots growing faster than kGrowth (1 %/s): slower ones are trajectory modes (speed,
  // flight-path angle, heading) that the held guidance would fly, not the autopilot's.
  constexpr double kGrowth = 0.01;
  auto count_unstable = [&](const Eigen::MatrixXd& A) {
    if (A.rows() == 0) return 0;  // no states, no roots (Eigen's solver reads A(0, 0))
    const Eigen::VectorXcd ev = A.eigenvalues();
    int n = 0;
    for (Eigen::Index k = 0; k < ev.size(); ++k)
      n += m.h_s > 0 ? std::abs(ev[k]) > std::exp(kGrowth * m.h_s) : ev[k].real() > kGrowth;
    return n;
  };
  r.unstable_open = count_unstable(m.A);
  // Closed loop u = y + v: (1 - D) u = C x + v.
  const auto ii = static_cast<Eigen::Index>(in), oo = static_cast<Eigen::Index>(out);
  const double dd = 1.0 - m.D(oo, ii);
  r.unstable_closed = dd != 0.0 ? count_unstable(m.A + m.B.col(ii) * m.C.row(oo) / dd) : -1;
  r.closed_loop_stable = r.unstable_closed == 0;
  return r;
}

}  // namespace arfds::linear
