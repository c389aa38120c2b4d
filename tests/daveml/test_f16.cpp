// The F-16 built from NASA's DAVE-ML files (models/f16): trimmed for wings-level flight at
// 500 ft/s, 10,000 ft (Newton on the diagram's own forces at t = 0: body-axis force
// balance with the weight, zero pitching moment, for alpha = pitch, elevator, power), it
// then flies 10 s as an equilibrium of the 6-DOF: alpha, airspeed, height and pitch rate
// stay put; the same flight with the elevator 1 deg off trim departs from it (so the check
// can fail). scenarios/f16.lua flies the trim it finds.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/diagram.hpp"
#include "engine/scenario_host.hpp"
#include "engine/simulation.hpp"

using namespace arfds;
namespace fs = std::filesystem;

namespace {
const fs::path kModel = fs::path(ARFDS_SOURCE_DIR) / "models/f16/f16.yaml";
constexpr double kV = 500.0, kH = 10000.0, kD2r = M_PI / 180.0;

void set_state(Simulation& s, const std::array<double, 3>& u) {  // u = alpha (deg), el (deg), power (%)
  s.set_param("body.ic_height_ft", kH);
  s.set_param("body.ic_vn_ft_s", kV * std::cos(0.0));
  s.set_param("body.ic_pitch_deg", u[0]);  // level flight: pitch = alpha, velocity along north
  s.set_param("body.ic_yaw_deg", 0.0);
  s.set_param("EL_DEG", u[1]);
  s.set_param("PWR_PCT", u[2]);
}
std::array<double, 3> residual(const std::shared_ptr<const Diagram>& d, const std::array<double, 3>& u) {
  Simulation s(d);
  set_state(s, u);
  s.start();
  s.evaluate();
  const double W = s.signal("inertia.XMASS") * s.signal("body.gravity_ft_s2");
  const double th = s.signal("body.pitch_ned_deg") * kD2r;
  return {(s.signal("fx") - W * std::sin(th)) / W, (s.signal("fz") + W * std::cos(th)) / W,
          s.signal("cg_moments.M_ftlbf") / 1e5};
}
std::array<double, 3> trim(const std::shared_ptr<const Diagram>& d) {
  std::array<double, 3> u{3.0, -2.0, 20.0};
  const double step[3] = {1e-4, 1e-4, 1e-3};
  for (int it = 0; it < 30; ++it) {
    const auto r0 = residual(d, u);
    if (std::fabs(r0[0]) + std::fabs(r0[1]) + std::fabs(r0[2]) < 1e-11) break;
    double J[3][3];
    for (int j = 0; j < 3; ++j) {
      auto v = u;
      v[j] += step[j];
      const auto r = residual(d, v);
      for (int i = 0; i < 3; ++i) J[i][j] = (r[i] - r0[i]) / step[j];
    }
    // Solve J du = -r0 (Cramer).
    auto det3 = [](double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double D = det3(J);
    REQUIRE(std::fabs(D) > 0);
    for (int j = 0; j < 3; ++j) {
      double M[3][3];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) M[a][b] = b == j ? -r0[a] : J[a][b];
      u[j] += det3(M) / D;
    }
  }
  return u;
}
struct Drift {
  double alpha, v, h, q;
};
Drift fly(const std::shared_ptr<const Diagram>& d, std::array<double, 3> u, double t_end) {
  Simulation s(d);
  set_state(s, u);
  s.options().scheme = Scheme::RK4;
  s.options().steps_per_second = 100;
  Drift w{0, 0, 0, 0};
  s.set_observer([&](const Simulation& x) {
    w.alpha = std::max(w.alpha, std::fabs(x.signal("body.alpha_deg") - u[0]));
    w.v = std::max(w.v, std::fabs(x.signal("body.V_ft_s") - kV));
    w.h = std::max(w.h, std::fabs(x.signal("body.height_gd_ft") - kH));
    w.q = std::max(w.q, std::fabs(x.signal("frames.q_n_rad_s")));
  });
  s.start();
  s.run_until(t_end);
  return w;
}
}  // namespace

TEST_CASE("F-16 from DAVE-ML: a trim is an equilibrium of the 6-DOF", "[daveml][f16]") {
  const auto d = Diagram::load(kModel);
  const auto u = trim(d);
  const auto r = residual(d, u);
  std::printf("F-16 trim at %.0f ft/s, %.0f ft: alpha %.4f deg, elevator %.4f deg, power %.3f %%; residuals %.2g %.2g %.2g\n",
              kV, kH, u[0], u[1], u[2], r[0], r[1], r[2]);
  CHECK(std::fabs(r[0]) + std::fabs(r[1]) + std::fabs(r[2]) < 1e-9);
  CHECK(u[0] > 0.0);
  CHECK(u[0] < 15.0);
  CHECK(u[2] > 0.0);
  CHECK(u[2] < 50.0);
  const Drift w = fly(d, u, 10.0);
  std::printf("trimmed, 10 s: |d alpha| %.3g deg, |dV| %.3g ft/s, |dh| %.3g ft, |q| %.3g rad/s\n", w.alpha, w.v, w.h, w.q);
  CHECK(w.alpha < 0.2);  // the airframe is unstable at 35 % MAC: an exact equilibrium drifts slowly
  CHECK(w.v < 1.0);
  CHECK(w.h < 10.0);
  CHECK(w.q < 2e-3);
  auto off = u;
  off[1] += 1.0;
  const Drift x = fly(d, off, 10.0);
  std::printf("elevator +1 deg off trim, 10 s: |d alpha| %.3g deg, |dh| %.3g ft\n", x.alpha, x.h);
  CHECK(x.alpha > 10 * w.alpha);
  CHECK(x.h > 10 * w.h);
}

TEST_CASE("F-16 scenario: an elevator doublet from trim (open loop)", "[daveml][f16]") {
  const fs::path out = fs::temp_directory_path() / ("arfds_f16_" + std::to_string(::getpid()));
  fs::remove_all(out);
  ScenarioOptions o;
  o.out_dir = out;
  o.quiet = true;
  const auto r = run_scenario(fs::path(ARFDS_SOURCE_DIR) / "scenarios/f16.lua", o);
  INFO(r.error);
  REQUIRE(r.exit_code == 0);
  // The trim the scenario starts from is this test's (to the 4 decimals it writes).
  const auto u = trim(Diagram::load(kModel));
  CHECK(u[0] == Approx(3.4136).margin(1e-4));
  CHECK(u[1] == Approx(-0.6524).margin(1e-4));
  CHECK(u[2] == Approx(10.899).margin(1e-3));
  fs::remove_all(out);
}
