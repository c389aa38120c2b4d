#include "blocks/partial_fractions.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>

namespace arfds::conv {

namespace {

using cd = std::complex<double>;

void strip_leading_zeros(std::vector<double>& p) {
  auto it = std::find_if(p.begin(), p.end(), [](double v) { return v != 0.0; });
  p.erase(p.begin(), it);
}

cd horner(const std::vector<double>& p, cd s) {
  cd v = 0.0;
  for (double c : p) v = v * s + c;
  return v;
}

std::string poly_str(const std::vector<double>& p) {
  std::ostringstream o;
  o << "[";
  for (std::size_t i = 0; i < p.size(); ++i) o << (i ? ", " : "") << p[i];
  o << "]";
  return o.str();
}

}  // namespace

PartialFractions split_transfer_function(std::vector<double> num, std::vector<double> den) {
  for (double v : num)
    if (!std::isfinite(v)) throw std::invalid_argument("transfer function: non-finite numerator");
  for (double v : den)
    if (!std::isfinite(v))
      throw std::invalid_argument("transfer function: non-finite denominator");
  strip_leading_zeros(num);
  strip_leading_zeros(den);
  if (den.empty()) throw std::invalid_argument("transfer function: denominator is zero");
  if (num.size() > den.size())
    throw std::invalid_argument("transfer function: numerator " + poly_str(num) +
                                " has higher degree than denominator " + poly_str(den) +
                                " (not realisable)");
  // Monic denominator a(s) = s^n + a1 s^{n-1} + ... + an.
  const double lead = den.front();
  for (double& v : den) v /= lead;
  for (double& v : num) v /= lead;
  const std::size_t n = den.size() - 1;
  PartialFractions pf;
  // Remainder r = num - d*den with deg r < n.
  std::vector<double> r(n, 0.0);
  const std::size_t off = n + 1 - num.size();  // num padded to n+1 coefficients
  std::vector<double> b(n + 1, 0.0);
  for (std::size_t i = 0; i < num.size(); ++i) b[off + i] = num[i];
  pf.direct = b[0];
  for (std::size_t i = 0; i < n; ++i) r[i] = b[i + 1] - pf.direct * den[i + 1];
  if (n == 0) return pf;
  if (n == 1) {
    pf.first.push_back({den[1], r[0]});
    return pf;
  }
  if (n == 2 && den[1] * den[1] < 4.0 * den[2]) {  // one complex pair: a section as it stands
    pf.second.push_back({den[1], den[2], r[0], r[1]});
    return pf;
  }
  // Roots: eigenvalues of the companion matrix.
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t j = 0; j < n; ++j) C(0, j) = -den[j + 1];
  for (std::size_t i = 1; i < n; ++i) C(i, i - 1) = 1.0;
  Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
  if (es.info() != Eigen::Success)
    throw std::invalid_argument("transfer function: root finding failed for " + poly_str(den));
  std::vector<cd> roots(n);
  for (std::size_t i = 0; i < n; ++i) roots[i] = es.eigenvalues()[i];
  // Group roots closer than 1e-4 (relative: a root of multiplicity m comes out of the
  // eigenvalue solver split by about eps^(1/m), 6e-6 for m = 3). A real double root becomes one second-order
  // section with equal roots; anything more repeated is refused.
  auto close = [](cd a, cd b) { return std::abs(a - b) <= 1e-4 * std::max(1.0, std::abs(a)); };
  std::vector<int> partner(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (close(roots[i], roots[j])) {
        const bool real_pair = std::fabs(roots[i].imag()) <= 1e-4 * std::max(1.0, std::abs(roots[i])) &&
                               std::fabs(roots[j].imag()) <= 1e-4 * std::max(1.0, std::abs(roots[j]));
        if (partner[i] >= 0 || partner[j] >= 0 || !real_pair) {
          std::ostringstream o;
          o << "transfer function: denominator " << poly_str(den) << " has a repeated root near s = "
            << roots[i] << " that is complex or of multiplicity above 2; it is not split "
            << "automatically -- cascade second-order sections instead";
          throw std::invalid_argument(o.str());
        }
        partner[i] = static_cast<int>(j);
        partner[j] = static_cast<int>(i);
      }
  // The mean of a split double root cancels its first-order perturbation.
  for (std::size_t i = 0; i < n; ++i)
    if (partner[i] > static_cast<int>(i)) {
      const double m = 0.5 * (roots[i].real() + roots[partner[i]].real());
      roots[i] = roots[partner[i]] = cd(m, 0.0);
    }
  // Derivative of the remainder, for the double-root residue.
  std::vector<double> dr(r.size() > 1 ? r.size() - 1 : 0);
  for (std::size_t i = 0; i + 1 < r.size(); ++i) dr[i] = r[i] * static_cast<double>(r.size() - 1 - i);
  for (std::size_t i = 0; i < n; ++i) {
    const cd l = roots[i];
    const double scale = std::max(1.0, std::abs(l));
    if (partner[i] >= 0) {
      if (partner[i] < static_cast<int>(i)) continue;  // once per double root
      // R/a = r1/(s-l) + r2/(s-l)^2 + ..., a = (s-l)^2 M: r2 = R/M, r1 = (R' - R M'/M)/M at l.
      cd M = 1.0, dlogM = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        if (k == i || static_cast<int>(k) == partner[i]) continue;
        M *= (l - roots[k]);
        dlogM += 1.0 / (l - roots[k]);
      }
      const cd R = horner(r, l), dR = horner(dr, l);
      const double r2 = (R / M).real(), r1 = ((dR - R * dlogM) / M).real();
      const double lr = l.real();
      pf.second.push_back({-2.0 * lr, lr * lr, r1, r2 - r1 * lr});
      continue;
    }
    cd da = 1.0;  // a'(l) = product over the other roots
    for (std::size_t k = 0; k < n; ++k)
      if (k != i) da *= (l - roots[k]);
    const cd res = horner(r, l) / da;
    if (std::fabs(l.imag()) <= 1e-9 * scale) {
      pf.first.push_back({-l.real(), res.real()});
    } else if (l.imag() > 0.0) {  // one section per conjugate pair
      pf.second.push_back({-2.0 * l.real(), std::norm(l), 2.0 * res.real(),
                           -2.0 * (res * std::conj(l)).real()});
    }
  }
  return pf;
}

}  // namespace arfds::conv
