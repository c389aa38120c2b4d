// Partial-fraction realisation of transfer functions against algebra (the sum of
// sections equals num/den at test points), hand-built sections, and a fine RK4
// integration of the controllable-canonical state equations.
#include <catch2/catch.hpp>

#include <complex>
#include <vector>

#include "blocks/convolution.hpp"
#include "blocks/partial_fractions.hpp"

using namespace arfds::conv;
using Catch::Detail::Approx;
using cd = std::complex<double>;

namespace {
cd polyval(const std::vector<double>& p, cd s) {
  cd v = 0;
  for (double c : p) v = v * s + c;
  return v;
}
cd eval_sections(const PartialFractions& pf, cd s) {
  cd v = pf.direct;
  for (auto& f : pf.first) v += f.K / (s + f.W);
  for (auto& q : pf.second) v += (q.b1 * s + q.b0) / (s * s + q.D * s + q.E);
  return v;
}
std::vector<double> polymul(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> r(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

// Step response of num/den by RK4 on x' = A x + b u, y = c x + d u (controllable canonical).
double rk4_step_response(std::vector<double> num, std::vector<double> den, double T, int n) {
  const double lead = den[0];
  for (auto& v : den) v /= lead;
  for (auto& v : num) v /= lead;
  const std::size_t N = den.size() - 1;
  std::vector<double> b(N + 1, 0.0);
  for (std::size_t i = 0; i < num.size(); ++i) b[N + 1 - num.size() + i] = num[i];
  const double d = b[0];
  // y = sum_i (b_{i} - d a_{i}) x_{N-i}, states x_1..x_N with x_k' = x_{k+1}, x_N' = u - sum a x.
  auto f = [&](const std::vector<double>& x, double u) {
    std::vector<double> dx(N);
    for (std::size_t k = 0; k + 1 < N; ++k) dx[k] = x[k + 1];
    double acc = u;
    for (std::size_t i = 1; i <= N; ++i) acc -= den[i] * x[N - i];
    dx[N - 1] = acc;
    return dx;
  };
  std::vector<double> x(N, 0.0);
  const double h = T / n;
  for (int s = 0; s < n; ++s) {
    auto k1 = f(x, 1.0);
    std::vector<double> t(N);
    for (std::size_t i = 0; i < N; ++i) t[i] = x[i] + 0.5 * h * k1[i];
    auto k2 = f(t, 1.0);
    for (std::size_t i = 0; i < N; ++i) t[i] = x[i] + 0.5 * h * k2[i];
    auto k3 = f(t, 1.0);
    for (std::size_t i = 0; i < N; ++i) t[i] = x[i] + h * k3[i];
    auto k4 = f(t, 1.0);
    for (std::size_t i = 0; i < N; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  double y = d * 1.0;
  for (std::size_t i = 1; i <= N; ++i) y += (b[i] - d * den[i]) * x[N - i];
  return y;
}

// Step response of the sections by convolution (u constant: exact with NTERM 1).
double convolution_step_response(const PartialFractions& pf, double T, int n) {
  const double h = T / n;
  double y = pf.direct;
  for (auto& f : pf.first) {
    auto c = pq1(f.W, h);
    double x = 0;
    for (int k = 0; k < n; ++k) x = convo1(c, 1, x, 1.0, 0, 0);
    y += f.K * x;
  }
  for (auto& q : pf.second) {
    auto c = pq2(q.D, q.E, h);
    Vec2 x;
    for (int k = 0; k < n; ++k) x = convo2(c, 1, x, 1.0, 0, 0);
    y += q.b1 * x.x2 + q.b0 * x.x1;
  }
  return y;
}
}  // namespace

TEST_CASE("partial fractions of a 4th-order system equal num/den", "[tf]") {
  // den = (s+1)(s+3)(s^2+2s+5), num = 2s^3 + s + 7
  auto den = polymul(polymul({1, 1}, {1, 3}), {1, 2, 5});
  std::vector<double> num{2, 0, 1, 7};
  auto pf = split_transfer_function(num, den);
  REQUIRE(pf.first.size() == 2);
  REQUIRE(pf.second.size() == 1);
  CHECK(pf.direct == 0.0);
  CHECK(pf.second[0].D == Approx(2.0));
  CHECK(pf.second[0].E == Approx(5.0));
  // Residue at s = -1 by hand: num(-1)/((−1+3)((−1)^2−2+5)) = (−2−1+7)/(2*4) = 0.5
  // at s = -3: (−54−3+7)/((−3+1)(9−6+5)) = (−50)/(−16) = 3.125
  double k1 = 0, k3 = 0;
  for (auto& f : pf.first) (std::fabs(f.W - 1) < 1e-9 ? k1 : k3) = f.K;
  CHECK(k1 == Approx(0.5));
  CHECK(k3 == Approx(3.125));
  for (cd s : {cd(0.3, 0), cd(0, 2), cd(-0.5, 1.7), cd(4, -3)})
    CHECK(std::abs(eval_sections(pf, s) - polyval(num, s) / polyval(den, s)) < 1e-12);
}

TEST_CASE("biproper transfer function has a direct term", "[tf]") {
  // (3s^2 + 2s + 1)/(2s^2 + 10s + 8) = 1.5 + (-13 s - 11)/(2 (s+1)(s+4)) halved: roots -1, -4
  auto pf = split_transfer_function({3, 2, 1}, {2, 10, 8});
  CHECK(pf.direct == Approx(1.5));
  REQUIRE(pf.first.size() == 2);
  for (cd s : {cd(0.1, 0.2), cd(2, 0)})
    CHECK(std::abs(eval_sections(pf, s) - polyval({3, 2, 1}, s) / polyval({2, 10, 8}, s)) <
          1e-13);
  // A complex-pair quadratic is kept as one section with exactly its coefficients.
  auto q = split_transfer_function({1, 3}, {1, 1.4, 25});
  REQUIRE(q.second.size() == 1);
  CHECK(q.second[0].D == 1.4);
  CHECK(q.second[0].E == 25.0);
  CHECK(q.second[0].b1 == 1.0);
  CHECK(q.second[0].b0 == 3.0);
}

TEST_CASE("transfer function equals the same system built from sections by hand", "[tf]") {
  // 10(s+2)/((s+1)(s^2+0.8s+16)): partial fractions by hand:
  //   r at s=-1: 10*1/(1-0.8+16) = 10/16.2; remainder (b1 s + b0) from
  //   10(s+2) = r (s^2+0.8s+16) + (b1 s + b0)(s+1) -> b1 = -r, b0 = 20 - 16 r.
  const double r = 10.0 / 16.2, b1 = -r, b0 = 20 - 16 * r;
  auto pf = split_transfer_function({10, 20}, polymul({1, 1}, {1, 0.8, 16}));
  REQUIRE(pf.first.size() == 1);
  REQUIRE(pf.second.size() == 1);
  CHECK(pf.first[0].W == Approx(1.0));
  CHECK(pf.first[0].K == Approx(r));
  CHECK(pf.second[0].b1 == Approx(b1));
  CHECK(pf.second[0].b0 == Approx(b0));
  PartialFractions hand;
  hand.first.push_back({1.0, r});
  hand.second.push_back({0.8, 16.0, b1, b0});
  for (double T : {0.5, 1.0, 3.0})
    CHECK(convolution_step_response(pf, T, 200) ==
          Approx(convolution_step_response(hand, T, 200)).epsilon(1e-10));
}

TEST_CASE("transfer function step response matches RK4 of the state equations", "[tf]") {
  struct Tf {
    std::vector<double> num, den;
  };
  const Tf tfs[] = {
      {{10, 20}, polymul({1, 1}, {1, 0.8, 16})},
      {{2, 0, 1, 7}, polymul(polymul({1, 1}, {1, 3}), {1, 2, 5})},
      {{1, 2, 3, 4, 5}, polymul(polymul({1, 2}, {1, 1, 9}), polymul({1, 5}, {1, 0.5}))},
      {{4}, {1, 6, 11, 6}},  // (s+1)(s+2)(s+3)
  };
  for (const auto& tf : tfs) {
    auto pf = split_transfer_function(tf.num, tf.den);
    for (double T : {0.7, 2.5}) {
      const double ref = rk4_step_response(tf.num, tf.den, T, 20000);
      CHECK(convolution_step_response(pf, T, 70) == Approx(ref).epsilon(1e-9).margin(1e-11));
    }
  }
}

TEST_CASE("transfer function errors", "[tf]") {
  CHECK_THROWS_WITH(split_transfer_function({1}, {1, 3, 3, 1}), Catch::Contains("repeated root"));
  CHECK_THROWS_WITH(split_transfer_function({1}, {1, 4, 14, 20, 25}), Catch::Contains("repeated root"));
  CHECK_THROWS_WITH(split_transfer_function({1, 0, 0}, {1, 1}), Catch::Contains("higher degree"));
  CHECK_THROWS_WITH(split_transfer_function({1}, {0, 0}), Catch::Contains("zero"));
  auto g = split_transfer_function({5}, {2});  // static gain
  CHECK(g.direct == 2.5);
  CHECK(g.first.empty());
}

TEST_CASE("a real double root becomes one equal-roots section", "[tf]") {
  // 1/(s+1)^2: step response 1 - e^{-t} - t e^{-t}.
  auto pf = split_transfer_function({1}, {1, 2, 1});
  REQUIRE(pf.second.size() == 1);
  CHECK(pf.first.empty());
  CHECK(pf.second[0].D == Approx(2.0));
  CHECK(pf.second[0].E == Approx(1.0));
  for (double T : {0.5, 2.0, 5.0})
    CHECK(convolution_step_response(pf, T, 100) ==
          Approx(1 - std::exp(-T) - T * std::exp(-T)).epsilon(1e-10));
  // (s+3)/((s+1)^2 (s+2)) by hand: 2/(s+1)^2 - 1/(s+1) + 1/(s+2).
  auto q = split_transfer_function({1, 3}, polymul({1, 2, 1}, {1, 2}));
  REQUIRE(q.first.size() == 1);
  REQUIRE(q.second.size() == 1);
  CHECK(q.first[0].W == Approx(2.0));
  CHECK(q.first[0].K == Approx(1.0));
  // -1/(s+1) + 2/(s+1)^2 = (-s + 1)/(s+1)^2
  CHECK(q.second[0].b1 == Approx(-1.0));
  CHECK(q.second[0].b0 == Approx(1.0));
  for (cd s : {cd(0.3, 0), cd(0, 2), cd(-0.5, 1.7)})
    CHECK(std::abs(eval_sections(q, s) - polyval({1, 3}, s) / polyval(polymul({1, 2, 1}, {1, 2}), s)) < 1e-9);
  for (double T : {0.7, 2.5})
    CHECK(convolution_step_response(q, T, 70) ==
          Approx(rk4_step_response({1, 3}, polymul({1, 2, 1}, {1, 2}), T, 20000)).epsilon(1e-9));
}
