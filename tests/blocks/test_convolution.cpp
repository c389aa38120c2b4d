// Convolution integration (appendix D) against independent mathematics:
// Van Loan augmented matrix exponentials (Eigen MatrixFunctions), closed-form
// responses, the z-transforms appendix D gives, and convergence orders.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "blocks/convolution.hpp"

using namespace arfds::conv;
using Catch::Detail::Approx;

namespace {

// Van Loan: exp(M h) of M = [[A, b, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0]]
// holds P = e^{Ah} and q_i = 1/(i-1)! int_0^h e^{A(h-tau)} b tau^{i-1} dtau in its top rows.
Eigen::MatrixXd van_loan(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double h) {
  const int n = static_cast<int>(A.rows());
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 3, n + 3);
  M.topLeftCorner(n, n) = A;
  M.block(0, n, n, 1) = b;
  M(n, n + 1) = 1.0;
  M(n + 1, n + 2) = 1.0;
  return (M * h).exp();
}

}  // namespace

TEST_CASE("PQ1 constants match the definition of Q(h) (Van Loan)", "[convolution]") {
  for (double W : {-0.7, 0.0, 1e-3, 0.05, 2.0, 20.0, 300.0}) {
    for (double h : {0.005, 0.05, 0.2}) {
      INFO("W = " << W << ", h = " << h);
      auto c = pq1(W, h);
      Eigen::MatrixXd A(1, 1);
      A(0, 0) = -W;
      Eigen::VectorXd b(1);
      b(0) = 1.0;
      auto E = van_loan(A, b, h);
      CHECK(c.P == Approx(std::exp(-W * h)).epsilon(1e-15));
      CHECK(c.q1 == Approx(E(0, 1)).epsilon(1e-12));
      CHECK(c.q2 == Approx(E(0, 2)).epsilon(1e-11));
      CHECK(c.q3 == Approx(E(0, 3)).epsilon(1e-10));
    }
  }
  CHECK_THROWS(pq1(1.0, 0.0));
}

TEST_CASE("PQ1 reproduces the listing recursion for ordinary W h", "[convolution]") {
  const double W = 5.0, h = 0.05;  // W h = 0.25 uses the listing formulas
  auto c = pq1(W, h);
  const double Z = 1.0 / W;  // PQ1 multiplies by Z = 1/W
  const double P = std::exp(-W * h), q1 = (1 - P) * Z, q2 = (h - q1) * Z,
               q3 = (h * h * 0.5 - q2) * Z;
  CHECK(c.P == P);
  CHECK(c.q1 == q1);
  CHECK(c.q2 == q2);
  CHECK(c.q3 == q3);
}

namespace {
// Runs x' + W x = u from x(0) = 0 with case (a) and NTERM terms of exact input derivatives.
template <class U, class Ud, class Udd>
double run_first(double W, double h, int nterm, int steps, U u, Ud ud, Udd udd) {
  auto c = pq1(W, h);
  double x = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    x = convo1(c, nterm, x, u(t), ud(t), udd(t));
  }
  return x;
}
}  // namespace

TEST_CASE("first-order convolution is exact for a step, ramp and parabola", "[convolution]") {
  const double W = 3.0, h = 0.02;
  const int n = 100;
  const double T = n * h;
  // Step: x = (1 - e^{-WT})/W.
  for (int nterm = 1; nterm <= 3; ++nterm) {
    double x = run_first(W, h, nterm, n, [](double) { return 1.0; }, [](double) { return 0.0; },
                         [](double) { return 0.0; });
    CHECK(x == Approx((1 - std::exp(-W * T)) / W).epsilon(1e-13));
  }
  // Ramp u = t: x = t/W - (1 - e^{-Wt})/W^2, exact from NTERM = 2.
  for (int nterm = 2; nterm <= 3; ++nterm) {
    double x = run_first(W, h, nterm, n, [](double t) { return t; }, [](double) { return 1.0; },
                         [](double) { return 0.0; });
    CHECK(x == Approx(T / W - (1 - std::exp(-W * T)) / (W * W)).epsilon(1e-13));
  }
  // Parabola u = t^2: x = t^2/W - 2t/W^2 + 2/W^3 - 2 e^{-Wt}/W^3, exact with NTERM = 3.
  double x = run_first(W, h, 3, n, [](double t) { return t * t; },
                       [](double t) { return 2 * t; }, [](double) { return 2.0; });
  const double ex = T * T / W - 2 * T / (W * W) + 2 / (W * W * W) * (1 - std::exp(-W * T));
  CHECK(x == Approx(ex).epsilon(1e-12));
}

TEST_CASE("first-order convolution error order for a sinusoid is NTERM", "[convolution]") {
  // u = sin(w t): x(t) = (W sin wt - w cos wt + w e^{-Wt})/(W^2 + w^2). With NTERM Taylor
  // terms the local error is O(h^{NTERM+1}), the global O(h^NTERM): halving h divides the
  // error by 2^NTERM.
  const double W = 2.0, w = 3.0, T = 2.0;
  auto exact = [&](double t) {
    return (W * std::sin(w * t) - w * std::cos(w * t) + w * std::exp(-W * t)) / (W * W + w * w);
  };
  for (int nterm = 1; nterm <= 3; ++nterm) {
    double err[2];
    for (int r = 0; r < 2; ++r) {
      const int n = 200 << r;
      const double h = T / n;
      double x = run_first(W, h, nterm, n, [&](double t) { return std::sin(w * t); },
                           [&](double t) { return w * std::cos(w * t); },
                           [&](double t) { return -w * w * std::sin(w * t); });
      err[r] = std::fabs(x - exact(T));
    }
    const double order = std::log2(err[0] / err[1]);
    INFO("nterm " << nterm << " errors " << err[0] << " " << err[1]);
    CHECK(order == Approx(nterm).margin(0.15));
  }
  // Ramp with NTERM = 1: first-order convergence as well (u' is not represented).
  double e[2];
  for (int r = 0; r < 2; ++r) {
    const int n = 100 << r;
    const double h = T / n;
    double x = run_first(W, h, 1, n, [](double t) { return t; }, [](double) { return 0.0; },
                         [](double) { return 0.0; });
    e[r] = std::fabs(x - (T / W - (1 - std::exp(-W * T)) / (W * W)));
  }
  CHECK(std::log2(e[0] / e[1]) == Approx(1.0).margin(0.05));
}

TEST_CASE("table DI output equations give the analytic step responses", "[convolution]") {
  const double W = 4.0, h = 0.01, K = 2.5, A = 0.3, B = 7.0;
  auto c = pq1(W, h);
  double x1 = 0.0;
  for (int k = 1; k <= 150; ++k) {
    x1 = convo1(c, 1, x1, 1.0, 0.0, 0.0);
    const double t = k * h, e = std::exp(-W * t);
    const FirstOrderOutputCoeffs kk{K, A, B};
    CHECK(first_order_output(FirstOrderForm::Unit, kk, W, x1, 1.0) ==
          Approx((1 - e) / W).epsilon(1e-13));
    CHECK(first_order_output(FirstOrderForm::Gain, kk, W, x1, 1.0) ==
          Approx(K * (1 - e) / W).epsilon(1e-13));
    // Ks/(s+W) step response: K e^{-Wt}.
    CHECK(first_order_output(FirstOrderForm::GainS, kk, W, x1, 1.0) ==
          Approx(K * e).epsilon(1e-12));
    // K(As+B)/(s+W): K [B/W + (A - B/W) e^{-Wt}].
    CHECK(first_order_output(FirstOrderForm::GainLead, kk, W, x1, 1.0) ==
          Approx(K * (B / W + (A - B / W) * e)).epsilon(1e-12));
  }
  CHECK(parse_first_order_form("K(As+B)/(s+W)") == FirstOrderForm::GainLead);
  CHECK_THROWS_AS(parse_first_order_form("K/(s+w)"), std::invalid_argument);
}

TEST_CASE("cases (a), (b), (c) match the z-transforms of appendix D", "[convolution]") {
  // W/(s+W) realised as K/(s+W) with K = W, NTERM 1. Impulse responses of the three
  // z-transforms (p = e^{-Wh}, inverse transforms written out by hand):
  //   (a) (1-p)/(z-p):           g_0 = 0,           g_k = (1-p) p^{k-1}
  //   (b) (1-p) z/(z-p):         g_k = (1-p) p^k
  //   (c) (1-p)(z+1)/(2(z-p)):   g_0 = (1-p)/2,     g_k = (1-p)(p^k + p^{k-1})/2
  const double W = 6.0, h = 0.05, p = std::exp(-W * h);
  auto c = pq1(W, h);
  auto u = [](int i) { return i == 0 ? 1.0 : 0.0; };  // discrete impulse at t_0
  for (auto r : {Reconstruction::Start, Reconstruction::End, Reconstruction::Average}) {
    // x(t_k) = P x(t_{k-1}) + q1 * reconstruction of u over [t_{k-1}, t_k]; x(t_{-1}) = 0
    // and u(t_{-1}) = 0, so case (a) has x(t_0) = 0.
    double x = convo1(c, 1, 0.0, reconstructed_input(r, 0.0, u(0)), 0, 0);
    for (int k = 0; k < 30; ++k) {
      double g;
      if (r == Reconstruction::Start) g = k == 0 ? 0.0 : (1 - p) * std::pow(p, k - 1);
      else if (r == Reconstruction::End) g = (1 - p) * std::pow(p, k);
      else g = k == 0 ? (1 - p) / 2 : (1 - p) * (std::pow(p, k) + std::pow(p, k - 1)) / 2;
      CHECK(W * x == Approx(g).margin(1e-15));
      x = convo1(c, 1, x, reconstructed_input(r, u(k), u(k + 1)), 0, 0);
    }
  }
  CHECK(parse_reconstruction("c") == Reconstruction::Average);
  CHECK_THROWS(parse_reconstruction("d"));
}

TEST_CASE("second-order P and Q match e^{Ah} and Q(h) for all root types", "[convolution]") {
  struct Case {
    double D, E;
    RootType type;
  };
  const Case cases[] = {{1.4, 25.0, RootType::Complex},    {0.0, 9.0, RootType::Complex},
                        {10.0, 25.0, RootType::RealEqual}, {11.0, 10.0, RootType::RealUnequal},
                        {4.0, 3.999999, RootType::RealUnequal}, {-0.5, 4.0, RootType::Complex},
                        {2.0, 0.5, RootType::RealUnequal}};
  for (const auto& cs : cases) {
    for (double h : {0.005, 0.05, 0.3}) {
      INFO("D = " << cs.D << " E = " << cs.E << " h = " << h);
      auto c = pq2(cs.D, cs.E, h);
      CHECK(c.roots == cs.type);
      Eigen::MatrixXd A(2, 2);
      A << 0, 1, -cs.E, -cs.D;
      Eigen::VectorXd b(2);
      b << 0, 1;
      auto M = van_loan(A, b, h);
      const double scale = 1.0;
      CHECK(c.p11 == Approx(M(0, 0)).epsilon(1e-11).margin(1e-14 * scale));
      CHECK(c.p12 == Approx(M(0, 1)).epsilon(1e-11).margin(1e-14));
      CHECK(c.p21 == Approx(M(1, 0)).epsilon(1e-11).margin(1e-13));
      CHECK(c.p22 == Approx(M(1, 1)).epsilon(1e-11).margin(1e-14));
      for (int i = 0; i < 3; ++i)
        for (int r = 0; r < 2; ++r)
          CHECK(c.q[r][i] == Approx(M(r, 2 + i)).epsilon(1e-9).margin(1e-15));
      // Discrete poles: eigenvalues of P are e^{lambda h}.
      Eigen::Matrix2d P;
      P << c.p11, c.p12, c.p21, c.p22;
      Eigen::EigenSolver<Eigen::Matrix2d> es(P);
      const std::complex<double> disc = std::sqrt(std::complex<double>(cs.D * cs.D - 4 * cs.E));
      const std::complex<double> l1 = (-cs.D + disc) / 2.0, l2 = (-cs.D - disc) / 2.0;
      const auto z1 = std::exp(l1 * h), z2 = std::exp(l2 * h);
      auto ev = es.eigenvalues();
      const double d1 = std::min(std::abs(ev[0] - z1), std::abs(ev[0] - z2));
      const double d2 = std::min(std::abs(ev[1] - z1), std::abs(ev[1] - z2));
      // Equal roots: a defective P; eigenvalues carry sqrt(eps) perturbation.
      const double tol = cs.type == RootType::RealEqual || cs.E == 3.999999 ? 1e-6 : 1e-12;
      CHECK(d1 < tol);
      CHECK(d2 < tol);
    }
  }
}

TEST_CASE("second-order convolution: polynomial inputs exact, table DII outputs", "[convolution]") {
  // Exact solution by the augmented exponential at each output time (x(0) = 0): the state
  // [x1, x2, u, u', u''/...] of a polynomial input of degree <= 2 evolves by exp(M t).
  for (auto [D, E] : {std::pair{1.2, 16.0}, std::pair{6.0, 9.0}, std::pair{7.0, 6.0}}) {
    const double h = 0.01;
    auto c = pq2(D, E, h);
    Eigen::MatrixXd A(2, 2);
    A << 0, 1, -E, -D;
    Eigen::VectorXd b(2);
    b << 0, 1;
    // u = 1 + 2t + 1.5 t^2: u' = 2 + 3t, u'' = 3. Van Loan state z = [x; u; u'; u''].
    Vec2 x;
    for (int k = 1; k <= 120; ++k) {
      const double t0 = (k - 1) * h;
      x = convo2(c, 3, x, 1 + 2 * t0 + 1.5 * t0 * t0, 2 + 3 * t0, 3.0);
    }
    const double T = 120 * h;
    Eigen::VectorXd z0(5);
    z0 << 0, 0, 1, 2, 3;
    Eigen::VectorXd zT = van_loan(A, b, T) * z0;
    INFO("D " << D << " E " << E);
    CHECK(x.x1 == Approx(zT(0)).epsilon(1e-11));
    CHECK(x.x2 == Approx(zT(1)).epsilon(1e-11));
    // Output forms at T: u(T), x3 = u - D x2 - E x1.
    const double uT = 1 + 2 * T + 1.5 * T * T;
    const double x3 = uT - D * zT(1) - E * zT(0);
    const SecondOrderOutputCoeffs k{2.0, 0.5, -1.5, 3.0};
    CHECK(second_order_output(SecondOrderForm::Unit, k, D, E, x, uT) == Approx(zT(0)));
    CHECK(second_order_output(SecondOrderForm::Gain, k, D, E, x, uT) == Approx(2 * zT(0)));
    CHECK(second_order_output(SecondOrderForm::GainS, k, D, E, x, uT) == Approx(2 * zT(1)));
    CHECK(second_order_output(SecondOrderForm::GainS2, k, D, E, x, uT) == Approx(2 * x3));
    CHECK(second_order_output(SecondOrderForm::GainLead, k, D, E, x, uT) ==
          Approx(2 * (0.5 * zT(0) + zT(1))));
    CHECK(second_order_output(SecondOrderForm::GainQuadratic, k, D, E, x, uT) ==
          Approx(2 * (0.5 * x3 - 1.5 * zT(1) + 3.0 * zT(0))));
  }
  CHECK(parse_second_order_form("K(s+A)/(s2+Ds+E)") == SecondOrderForm::GainLead);
  CHECK_THROWS(parse_second_order_form("K/(s^2+Ds+E)"));
  CHECK_THROWS(pq2(3.0, 0.0, 0.5));  // root at s = 0, step too large for the series
}

TEST_CASE("second-order sinusoid response converges at order NTERM", "[convolution]") {
  // Reference: steady-state + transient in closed form via Van Loan is not available for
  // sin, so use the transfer function: x = Im[ e^{iwt} / (E - w^2 + i D w) ] + homogeneous
  // part fixed by x(0) = x'(0) = 0, computed with e^{At}.
  const double D = 2.0, E = 20.0, w = 5.0, T = 2.0;
  const std::complex<double> G = 1.0 / std::complex<double>(E - w * w, D * w);
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -E, -D;
  auto xp = [&](double t) { return (G * std::exp(std::complex<double>(0, w * t))).imag(); };
  auto xpd = [&](double t) {
    return (G * std::complex<double>(0, w) * std::exp(std::complex<double>(0, w * t))).imag();
  };
  Eigen::Vector2d x0(-xp(0), -xpd(0));
  Eigen::Vector2d xh = (A * T).exp() * x0;
  const double exact = xp(T) + xh(0);
  for (int nterm = 1; nterm <= 3; ++nterm) {
    double err[2];
    for (int r = 0; r < 2; ++r) {
      const int n = 400 << r;
      const double h = T / n;
      auto c = pq2(D, E, h);
      Vec2 x;
      for (int k = 0; k < n; ++k) {
        const double t = k * h;
        x = convo2(c, nterm, x, std::sin(w * t), w * std::cos(w * t), -w * w * std::sin(w * t));
      }
      err[r] = std::fabs(x.x1 - exact);
    }
    INFO("nterm " << nterm << " " << err[0] << " " << err[1]);
    CHECK(std::log2(err[0] / err[1]) == Approx(nterm).margin(0.15));
  }
}
