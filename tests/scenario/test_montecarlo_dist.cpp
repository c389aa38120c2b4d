// Dispersion draws against theory: moments of large samples within statistical
// bounds, truncation bounds respected, choice frequencies, and the counter
// property (a run's draws depend on (seed, run, name) alone).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "engine/host/montecarlo/distribution.hpp"
#include "engine/host/montecarlo/results.hpp"

using namespace arfds::mc;

namespace {

struct Moments {
  double mean = 0, var = 0;
};
Moments moments(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.var += (x - m.mean) * (x - m.mean);
  m.var /= static_cast<double>(v.size() - 1);
  return m;
}

// One draw per run, as a study makes them.
std::vector<double> sample(const Distribution& d, std::size_t n, std::uint64_t seed = 7) {
  std::vector<Dispersion> ds = {{"P", d}};
  std::vector<double> v;
  for (std::uint64_t k = 0; k < n; ++k) v.push_back(draw_inputs(ds, seed, k)[0]);
  return v;
}

double phi_pdf(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI); }
double phi_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace

TEST_CASE("normal draws have the declared mean and variance", "[montecarlo]") {
  Distribution d;
  d.kind = Distribution::Kind::Normal;
  d.mean = 1.5;
  d.sd = 0.2;
  const std::size_t n = 200000;
  const auto m = moments(sample(d, n));
  // 5-sigma bounds: sd of the mean sigma/sqrt(n), of the variance sigma^2 sqrt(2/(n-1)).
  CHECK(std::abs(m.mean - 1.5) < 5 * 0.2 / std::sqrt(double(n)));
  CHECK(std::abs(m.var - 0.04) < 5 * 0.04 * std::sqrt(2.0 / double(n - 1)));
  // Fraction within one sigma: 0.682689...
  std::size_t in = 0;
  for (double x : sample(d, n)) in += std::abs(x - 1.5) < 0.2;
  const double p = 0.6826894921370859;
  CHECK(std::abs(double(in) / n - p) < 5 * std::sqrt(p * (1 - p) / n));
}

TEST_CASE("truncated normal: bounds respected, mean and variance of the truncated law", "[montecarlo]") {
  Distribution d;
  d.kind = Distribution::Kind::TruncatedNormal;
  d.mean = 0.0;
  d.sd = 1.0;
  d.lo = -0.5;
  d.hi = 1.5;
  const std::size_t n = 200000;
  const auto v = sample(d, n, 11);
  for (double x : v) REQUIRE((x >= -0.5 && x <= 1.5));
  // Johnson, Kotz & Balakrishnan: mean = (phi(a) - phi(b)) / Z,
  // var = 1 + (a phi(a) - b phi(b)) / Z - mean^2, Z = Phi(b) - Phi(a).
  const double a = -0.5, b = 1.5, Z = phi_cdf(b) - phi_cdf(a);
  const double mean = (phi_pdf(a) - phi_pdf(b)) / Z;
  const double var = 1 + (a * phi_pdf(a) - b * phi_pdf(b)) / Z - mean * mean;
  const auto m = moments(v);
  CHECK(std::abs(m.mean - mean) < 5 * std::sqrt(var / n));
  CHECK(std::abs(m.var - var) < 5 * var * std::sqrt(2.0 / (n - 1)));  // generous: kurtosis < normal's here
}

TEST_CASE("uniform draws: inside [lo, hi), mean (lo+hi)/2, variance (hi-lo)^2/12", "[montecarlo]") {
  Distribution d;
  d.kind = Distribution::Kind::Uniform;
  d.lo = -20;
  d.hi = 30;
  const std::size_t n = 200000;
  const auto v = sample(d, n, 3);
  for (double x : v) REQUIRE((x >= -20 && x < 30));
  const auto m = moments(v);
  const double var = 50.0 * 50.0 / 12.0;
  CHECK(std::abs(m.mean - 5.0) < 5 * std::sqrt(var / n));
  // The variance of a uniform's sample variance: (mu4 - sigma^4)/n with mu4 = 9/5 sigma^4.
  CHECK(std::abs(m.var - var) < 5 * var * std::sqrt(0.8 / n));
}

TEST_CASE("choice draws follow the weights", "[montecarlo]") {
  Distribution d;
  d.kind = Distribution::Kind::Choice;
  d.values = {1, 2, 4};
  d.weights = {1, 2, 5};
  const std::size_t n = 80000;
  std::size_t c1 = 0, c2 = 0, c4 = 0;
  for (double x : sample(d, n, 5)) {
    if (x == 1) ++c1;
    else if (x == 2) ++c2;
    else if (x == 4) ++c4;
    else FAIL("a value that is not a choice: " << x);
  }
  for (auto [c, p] : {std::pair{c1, 1.0 / 8}, std::pair{c2, 2.0 / 8}, std::pair{c4, 5.0 / 8}})
    CHECK(std::abs(double(c) / n - p) < 5 * std::sqrt(p * (1 - p) / n));
}

TEST_CASE("a run's draws depend on (seed, run, name) alone", "[montecarlo]") {
  Distribution n1;
  n1.kind = Distribution::Kind::Normal;
  n1.mean = 0;
  n1.sd = 1;
  std::vector<Dispersion> ab = {{"A", n1}, {"B", n1}}, b = {{"B", n1}};
  // Same seed and run: the same numbers, whatever else is dispersed.
  CHECK(draw_inputs(ab, 42, 17)[1] == draw_inputs(b, 42, 17)[0]);
  CHECK(draw_inputs(ab, 42, 17) == draw_inputs(ab, 42, 17));
  // Another run, another seed, another name: other numbers.
  CHECK(draw_inputs(ab, 42, 17)[0] != draw_inputs(ab, 42, 18)[0]);
  CHECK(draw_inputs(ab, 42, 17)[0] != draw_inputs(ab, 43, 17)[0]);
  CHECK(draw_inputs(ab, 42, 17)[0] != draw_inputs(ab, 42, 17)[1]);
  // Independent streams: the sample correlation of A and B over runs is ~0.
  const std::size_t n = 50000;
  double sab = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto v = draw_inputs(ab, 1, k);
    sab += v[0] * v[1];
  }
  CHECK(std::abs(sab / n) < 5 / std::sqrt(double(n)));
}

TEST_CASE("distribution declarations are checked", "[montecarlo]") {
  Distribution d;
  d.kind = Distribution::Kind::Normal;
  d.sd = -1;
  CHECK_THROWS(d.validate());
  d.kind = Distribution::Kind::TruncatedNormal;
  d.sd = 1;
  d.lo = 5;
  d.hi = 6;  // 5 sigma out: a window holding < 0.1 %
  CHECK_THROWS(d.validate());
  d.kind = Distribution::Kind::Uniform;
  d.lo = 2;
  d.hi = 1;
  CHECK_THROWS(d.validate());
  d.kind = Distribution::Kind::Choice;
  d.values = {1, 2};
  d.weights = {1};
  CHECK_THROWS(d.validate());
  // Declarations whose draws would overflow: each drew inf (or, for the weights, the last
  // value) every time.
  d.weights = {1e308, 1e308};
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("weights add up to more than a double holds"));
  d.weights = {1e307, 1e307};
  CHECK_NOTHROW(d.validate());
  d.kind = Distribution::Kind::Uniform;
  d.lo = -1e308;
  d.hi = 1e308;
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("hi - lo must be a finite number"));
  d.lo = -8e307;
  d.hi = 8e307;
  CHECK_NOTHROW(d.validate());
  d.kind = Distribution::Kind::Normal;
  d.mean = 0;
  d.sd = 1.7e308;
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("mean +- 40 sd must be a finite number"));
  d.sd = 1e306;
  CHECK_NOTHROW(d.validate());
  d.kind = Distribution::Kind::TruncatedNormal;
  d.sd = 1e307;
  d.lo = -1e308;
  d.hi = 1e308;
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("mean +- 40 sd must be a finite number"));
}

TEST_CASE("draws from the widest declarations allowed are finite", "[montecarlo]") {
  // The checks above leave room: these draws stay finite, and choice still splits.
  Distribution u;
  u.kind = Distribution::Kind::Uniform;
  u.lo = -8e307;
  u.hi = 8e307;
  Distribution n;
  n.kind = Distribution::Kind::Normal;
  n.sd = 1e306;
  Distribution c;
  c.kind = Distribution::Kind::Choice;
  c.values = {1, 2};
  c.weights = {1e307, 1e307};
  int twos = 0;
  for (double x : sample(u, 2000)) CHECK(std::isfinite(x));
  for (double x : sample(n, 2000)) CHECK(std::isfinite(x));
  for (double x : sample(c, 2000)) twos += x == 2.0;
  CHECK(twos > 900);  // 1000 expected; 4.5 sigma is 100
  CHECK(twos < 1100);
}

TEST_CASE("summary percentiles match hand-computed order statistics", "[montecarlo]") {
  // 1..101: type-7 percentile p is 1 + 100 p exactly.
  std::vector<double> v;
  for (int i = 101; i >= 1; --i) v.push_back(i);
  v.push_back(std::nan(""));
  const Stats s = stats_of(v);
  CHECK(s.n == 101);
  CHECK(s.mean == 51.0);
  CHECK(s.p05 == Approx(6.0));
  CHECK(s.p50 == 51.0);
  CHECK(s.p99 == Approx(100.0));
  CHECK(s.min == 1.0);
  CHECK(s.max == 101.0);
  // sd of 1..101 (n-1): sqrt(101*102/12) = 29.3001706...
  CHECK(s.sd == Approx(std::sqrt(101.0 * 102.0 / 12.0)));
}
