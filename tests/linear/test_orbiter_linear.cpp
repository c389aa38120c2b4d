// The linearised orbiter against independent truths:
//  - its short-period roots (the airframe alone: the continuous model holds the actuators,
//    which are discrete states) against the two-degree-of-freedom approximation
//      s^2 - (Mq + Za) s + (Za Mq - Ma) = 0,  Ma = qbar S c Cm_alpha / Iyy,
//      Mq = qbar S c (dCm/dq) / Iyy,  Za = -qbar S (CL_alpha + CD) / (m V),
//    built from the aerodynamic derivatives the diagram's aero outputs give at that flight
//    condition (alpha and q forced, the rest held);
//  - the sampled closed-loop model against the simulated response to a small pitch-rate
//    perturbation, step by step (the full nonlinear run, autopilot and actuators in the loop).
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <string>

#include "linear/analysis.hpp"

using namespace arfds;
using namespace arfds::linear;

namespace {
const std::string kOrbiter = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml";
constexpr double kRtd = 57.295779513082323;

OperatingPointSpec entry_at(double t) {
  OperatingPointSpec s;
  s.at_s = t;
  s.stop = {"h_ft<70000", "V_fps<1500"};
  s.hold = {"guidance.alpha_cmd_deg", "guidance.bank_cmd_deg"};
  return s;
}
}  // namespace

TEST_CASE("orbiter short period against the approximation from the aero derivatives", "[linear][orbiter]") {
  auto d = Diagram::load(kOrbiter);
  for (double t : {1000.0, 1500.0, 1800.0}) {
    OperatingPoint op(d, entry_at(t));
    const LinearModel air = linearize_continuous(op, {}, {"body.q_deg_s"});
    // The derivatives: Cm and CL per rad of alpha (deg and rad signals forced together), Cm per rad/s of q.
    const LinearModel der = linearize_continuous(op, {"body.alpha_deg", "body.alpha_rad", "body.q_rad_s"},
                                                 {"aero.Cm", "aero.CLT", "aero.CDT"});
    const double cm_a = der.D(0, 0) * kRtd + der.D(0, 1), cl_a = der.D(1, 0) * kRtd + der.D(1, 1), cm_q = der.D(0, 2);
    const double cd = der.y0[2];
    Simulation& sim = op.sim();
    op.restore();
    const double qbar = sim.signal("qbar_psf"), V = sim.signal("body.V_ft_s");
    const double S = sim.param(*d->find_param("S")), c = sim.param(*d->find_param("CHORD"));
    const double Iyy = sim.param(*d->find_param("EY")), m = sim.param(*d->find_param("WEIGHT")) / 32.174;
    const double Ma = qbar * S * c * cm_a / Iyy, Mq = qbar * S * c * cm_q / Iyy, Za = -qbar * S * (cl_a + cd) / (m * V);
    const double wn2 = Za * Mq - Ma, two_zw = -(Mq + Za);
    REQUIRE(wn2 > 0);
    const double wn = std::sqrt(wn2), zeta = two_zw / (2 * wn);
    // The airframe's short-period pair: the complex mode moving q (state 1) most.
    const auto md = modes(air, 12);
    const Mode* sp = nullptr;
    double best = 0;
    for (const auto& e : md) {
      if (e.eigenvalue.imag() <= 0) continue;
      for (const auto& [i, rel] : e.shape)
        if (air.states[i] == "body.x[1]" && rel > best) {
          best = rel;
          sp = &e;
        }
    }
    REQUIRE(sp);
    INFO("t = " << t << " s: qbar " << qbar << " psf, Cm_alpha " << cm_a << "/rad, CL_alpha " << cl_a << ", Cm_q " << cm_q
                << " s: approximation wn " << wn << " rad/s zeta " << zeta << "; linearised wn " << sp->wn_rad_s << " zeta " << sp->zeta);
    CHECK(sp->wn_rad_s == Approx(wn).epsilon(0.05));
    CHECK(sp->zeta == Approx(zeta).margin(0.03));
    WARN("t = " << t << " s: short period wn " << sp->wn_rad_s << " rad/s (approximation " << wn << "), zeta " << sp->zeta
                << " (approximation " << zeta << ")");
  }
}

TEST_CASE("orbiter sampled closed-loop model against the simulated perturbation response", "[linear][orbiter]") {
  OperatingPoint op(Diagram::load(kOrbiter), entry_at(1500.0));
  const auto c0 = std::chrono::steady_clock::now();
  const LinearModel m = linearize_discrete(op, {}, {"body.q_deg_s", "body.alpha_deg"});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count();
  WARN("discrete linearisation of the orbiter (" << m.states.size() << " states): " << ms << " ms");
  // A pitch-rate kick of 0.05 deg/s, flown by the nonlinear run and by the model.
  Simulation& sim = op.sim();
  const double dq = 0.05 / kRtd;
  std::size_t iq = 0;
  while (iq < m.states.size() && m.states[iq] != "body.x[1]") ++iq;  // the body's q, rad/s
  REQUIRE(iq < m.states.size());
  auto fly = [&](double kick, std::vector<double>& q, std::vector<double>& a) {
    op.restore();
    sim.context().x[iq] += kick;
    sim.reevaluate();
    for (int k = 0; k < 150; ++k) {
      q.push_back(sim.signal("body.q_deg_s"));
      a.push_back(sim.signal("body.alpha_deg"));
      sim.step();
      sim.evaluate();
    }
  };
  std::vector<double> q0, a0, q1, a1;
  fly(0.0, q0, a0);
  fly(dq, q1, a1);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(m.A.rows());
  z[static_cast<Eigen::Index>(iq)] = dq;
  double err = 0, amp = 0;
  for (int k = 0; k < 150; ++k) {
    const Eigen::VectorXd y = m.C * z;
    err = std::max({err, std::fabs(y[0] - (q1[k] - q0[k])), std::fabs(y[1] - (a1[k] - a0[k])) * 10});
    amp = std::max(amp, std::fabs(q1[k] - q0[k]));
    z = m.A * z;
  }
  WARN("model against the run: largest difference " << err << " deg/s for a response of " << amp << " deg/s");
  CHECK(err < 0.02 * amp);
}

// The Dutch roll of the linearised airframe against the four-state lateral approximation
// (beta, p, r, phi) in body axes built from the diagram's aero derivatives at the flight
// condition: beta' = Yb beta + sin(alpha) p - cos(alpha) r + (g cos(theta) / V) phi,
// [Ixx -Ixz; -Ixz Izz] [p'; r'] = qbar S b [Cl; Cn], phi' = p + tan(theta) r.
TEST_CASE("orbiter Dutch roll against the lateral approximation from the aero derivatives", "[linear][orbiter]") {
  auto d = Diagram::load(kOrbiter);
  for (double t : {1500.0, 1800.0}) {
    OperatingPoint op(d, entry_at(t));
    const LinearModel air = linearize_continuous(op, {}, {"body.q_deg_s"});
    const LinearModel der = linearize_continuous(
        op, {"body.beta_deg", "body.beta_rad", "body.p_rad_s", "body.r_rad_s"}, {"aero.Cl", "aero.Cn", "aero.CY"});
    auto per_rad = [&](int row) { return der.D(row, 0) * kRtd + der.D(row, 1); };
    const double clb = per_rad(0), cnb = per_rad(1), cyb = per_rad(2);
    const double clp = der.D(0, 2), clr = der.D(0, 3), cnp = der.D(1, 2), cnr = der.D(1, 3);
    Simulation& sim = op.sim();
    op.restore();
    const double qbar = sim.signal("qbar_psf"), V = sim.signal("body.V_ft_s");
    const double alpha = sim.signal("body.alpha_rad"), theta = sim.signal("body.theta_deg") / kRtd;
    auto P = [&](const char* n) { return sim.param(*d->find_param(n)); };
    const double S = P("S"), b = P("SPAN"), m = P("WEIGHT") / 32.174, Ixx = P("EX"), Izz = P("EZ"), Ixz = P("EXZ");
    Eigen::Matrix2d I;
    I << Ixx, -Ixz, -Ixz, Izz;
    const Eigen::Matrix2d Ii = I.inverse();
    const double qsb = qbar * S * b;
    // rows p', r' per (beta, p, r)
    Eigen::Matrix<double, 2, 3> mom;
    mom << clb, clp, clr, cnb, cnp, cnr;
    const Eigen::Matrix<double, 2, 3> acc = Ii * (qsb * mom);
    Eigen::Matrix4d A;
    A << qbar * S * cyb / (m * V), std::sin(alpha), -std::cos(alpha), 32.174 * std::cos(theta) / V,
        acc(0, 0), acc(0, 1), acc(0, 2), 0,
        acc(1, 0), acc(1, 1), acc(1, 2), 0,
        0, 1, std::tan(theta), 0;
    LinearModel lat;
    lat.A = A;
    lat.states = {"beta", "p", "r", "phi"};
    const auto ml = modes(lat);
    const Mode* dr_approx = nullptr;
    for (const auto& e : ml)
      if (e.eigenvalue.imag() > 0) dr_approx = &e;
    REQUIRE(dr_approx);
    // The linearised airframe's complex mode nearest it.
    const Mode* dr = nullptr;
    const auto ma = modes(air, 12);
    for (const auto& e : ma)
      if (e.eigenvalue.imag() > 0 && (!dr || std::abs(e.eigenvalue - dr_approx->eigenvalue) < std::abs(dr->eigenvalue - dr_approx->eigenvalue)))
        dr = &e;
    REQUIRE(dr);
    WARN("t = " << t << " s: Dutch roll wn " << dr->wn_rad_s << " rad/s zeta " << dr->zeta << " (approximation "
                << dr_approx->wn_rad_s << ", " << dr_approx->zeta << "); Cn_beta " << cnb << " Cl_beta " << clb << " /rad");
    CHECK(dr->wn_rad_s == Approx(dr_approx->wn_rad_s).epsilon(0.05));
    CHECK(dr->zeta == Approx(dr_approx->zeta).margin(0.03));
  }
}
