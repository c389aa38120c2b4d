// engine/batch_math: four-lane atan2, sin and cos against libm's scalar functions.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "engine/kernel/batch_math.hpp"

using namespace arfds;
using batch_math::Lanes;

namespace {

// Distance in units in the last place between two finite doubles of one sign (or zeros).
std::int64_t ulps_apart(double a, double b) {
  if (a == b) return 0;
  if (std::signbit(a) != std::signbit(b)) return std::numeric_limits<std::int64_t>::max();
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

// Arguments in every quadrant and on every axis, ratios from 1e-12 to 1e12, and the
// magnitudes the models give them (feet, feet per second).
std::vector<std::pair<double, double>> atan2_arguments() {
  std::vector<std::pair<double, double>> v;
  const double mags[] = {0.0, 1e-300, 1e-12, 1e-3, 0.5, 1.0, 3.7, 1500.0, 26046.0, 2.09e7, 1e12};
  for (double ym : mags)
    for (double xm : mags)
      for (double sy : {1.0, -1.0})
        for (double sx : {1.0, -1.0}) v.emplace_back(sy * ym, sx * xm);
  for (int i = 0; i < 4000; ++i) {  // a dense circle, and one of radius 2e7 ft
    const double a = -std::numbers::pi + i * (2.0 * std::numbers::pi / 4000.0);
    v.emplace_back(std::sin(a), std::cos(a));
    v.emplace_back(2.0e7 * std::sin(a), 2.0e7 * std::cos(a));
  }
  return v;
}

// Runs a batch function over the arguments four at a time.
template <class F>
void check_atan2(F batch) {
  const auto args = atan2_arguments();
  for (std::size_t i = 0; i + 4 <= args.size(); i += 4) {
    Lanes y, x, out;
    for (int j = 0; j < 4; ++j) {
      y[j] = args[i + j].first;
      x[j] = args[i + j].second;
    }
    batch(y, x, out);
    for (int j = 0; j < 4; ++j) {
      const double ref = std::atan2(y[j], x[j]);
      INFO("atan2(" << y[j] << ", " << x[j] << ") = " << out[j] << ", libm " << ref);
      // Signs and the branch cut exactly as libm: atan2(+-0, -x) = +-pi, atan2(+-0, +x) = +-0.
      REQUIRE(std::signbit(out[j]) == std::signbit(ref));
      REQUIRE(ulps_apart(out[j], ref) <= 4);
    }
  }
}

template <class F>
void check_sincos(F batch) {
  std::vector<double> a;
  for (int i = -20000; i <= 20000; ++i) a.push_back(i * (2.0 * std::numbers::pi / 10000.0) + 1e-3);
  for (double e : {0.0, -0.0, 1e-300, -1e-300, 1e-9, std::numbers::pi / 2, -std::numbers::pi / 2,
                   std::numbers::pi, -std::numbers::pi, 100.0, -1000.0})
    a.push_back(e);
  while (a.size() % 4 != 0) a.push_back(0.25);
  for (std::size_t i = 0; i < a.size(); i += 4) {
    Lanes in{a[i], a[i + 1], a[i + 2], a[i + 3]}, s, c;
    batch(in, s, c);
    for (int j = 0; j < 4; ++j) {
      const double rs = std::sin(in[j]), rc = std::cos(in[j]);
      INFO("x = " << in[j] << ": sin " << s[j] << " (libm " << rs << "), cos " << c[j]
                  << " (libm " << rc << ")");
      REQUIRE(ulps_apart(s[j], rs) <= 4);
      REQUIRE(ulps_apart(c[j], rc) <= 4);
    }
  }
}

}  // namespace

TEST_CASE("batch atan2 gives libm's angles to a few ulp, with its signs and branch cut",
          "[engine][batch_math]") {
  check_atan2(batch_math::atan2);
  check_atan2(batch_math::atan2_scalar);
  if (batch_math::vector_available()) check_atan2(batch_math::atan2_vector);
}

TEST_CASE("batch sin and cos give libm's values to a few ulp", "[engine][batch_math]") {
  check_sincos(batch_math::sincos);
  check_sincos(batch_math::sincos_scalar);
  if (batch_math::vector_available()) check_sincos(batch_math::sincos_vector);
}

TEST_CASE("batch math uses the vector library exactly where the CPU has it",
          "[engine][batch_math]") {
#if defined(ARFDS_HAVE_LIBMVEC) && defined(__x86_64__) && !defined(__clang__)
  CHECK(batch_math::vectorised() == batch_math::vector_available());
  CHECK(batch_math::vector_available() ==
        (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")));
#else
  CHECK_FALSE(batch_math::vectorised());
  Lanes out{};
  CHECK_THROWS(batch_math::atan2_vector(Lanes{}, Lanes{}, out));
#endif
}
