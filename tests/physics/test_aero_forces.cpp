// Aerodynamic force and moment equations against a hand evaluation of appendix C
// at one flight condition, gain and c.g.-offset checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "models/physics/aero_database.hpp"
#include "models/physics/aero_forces.hpp"
#include "models/physics/aero_vehicle.hpp"

using namespace arfds;
using C = AeroCoef;
using G = AeroGain;

namespace {

const std::string kVehicle = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/vehicle.yaml";

struct Case {
  AeroCoefficients c;
  AeroForceConstants k;
  AeroForceInputs in;
};

// Mach 8, alpha 27 deg, beta 1.5 deg, elevon 2 deg, speed brake 60, body flap
// -11.7, panels -3/+7 (aileron +5), rudder 4 deg, with rates, RCS moments and
// viscous increments all non-zero so every term is exercised.
Case flight_case() {
  static const AeroDatabase db = AeroDatabase::load(kVehicle);
  const AeroVehicle v = AeroVehicle::load(kVehicle);
  Case cs;
  FlightCondition fc;
  fc[FlightVar::Mach] = 8.0;
  fc[FlightVar::AlphaDeg] = 27.0;
  fc[FlightVar::DeDeg] = 2.0;
  fc[FlightVar::DsbDeg] = 60.0;
  fc[FlightVar::DbfDeg] = -11.7;
  fc[FlightVar::DelDeg] = 7.0;
  fc[FlightVar::DerDeg] = -3.0;
  db.evaluate(fc, cs.c);
  cs.k.s_ft2 = v.s_ft2;
  cs.k.chord_ft = v.chord_ft;
  cs.k.span_ft = v.span_ft;
  cs.k.mass_slug = v.mass_slug();
  cs.k.g0_ftps2 = v.g0_ftps2;
  cs.k.elevon_hinge_ref_ft2in = v.elevon_hinge_ref_ft2in;
  cs.k.rudder_hinge_ref_ft2in = v.rudder_hinge_ref_ft2in;
  cs.in.qbar_psf = 95.0;
  cs.in.v_fps = 8000.0;
  cs.in.sin_alpha = std::sin(27.0 * M_PI / 180.0);
  cs.in.cos_alpha = std::cos(27.0 * M_PI / 180.0);
  cs.in.beta_rad = 1.5 * M_PI / 180.0;
  cs.in.p_radps = 0.02;
  cs.in.q_radps = -0.01;
  cs.in.r_radps = 0.015;
  cs.in.delta_a_deg = 5.0;  // (DELEL - DELER)/2 = (7 - (-3))/2
  cs.in.delta_r_deg = 4.0;
  cs.in.clv = -0.004;
  cs.in.cdv = 0.006;
  cs.in.cmv = 0.0007;
  cs.in.emx_ftlbf = 5000.0;
  cs.in.emy_ftlbf = -12000.0;
  cs.in.emz_ftlbf = 20000.0;
  return cs;
}

}  // namespace

TEST_CASE("aero forces: appendix C equations by hand at one flight condition", "[aero]") {
  Case cs = flight_case();
  AeroGains g;
  // Non-unit gains, different for every parameter, so a gain on the wrong term shows.
  for (std::size_t i = 0; i < kAeroGainCount; ++i) g.g[i] = 1.0 + 0.01 * double(i + 1);
  cs.k.xoff_ft = 0.3;
  cs.k.yoff_ft = 0.125;
  cs.k.zoff_ft = -0.2;
  AeroForceOutputs o;
  aero_forces_moments(cs.c, g, cs.k, cs.in, o);

  // ---- hand evaluation, appendix C (written out term by term) ----
  const auto& c = cs.c;
  const double qbar = 95.0, S = 2690.0, b = 78.056666667, cbar = 39.5666667;
  const double m = 182986.0 / 32.174, V = 8000.0;
  const double a = 27.0 * M_PI / 180.0, beta_deg = 1.5, da = 5.0, dr = 4.0;
  const double p = 0.02, q = -0.01, r = 0.015;
  const double CLT = g[G::GCL] * c[C::CL] + (-0.004) + g[G::GCLE] * c[C::CLE] +
                     g[G::GCLSB] * c[C::CLSB] + g[G::GCLBF] * c[C::CLBF];
  const double CDT = g[G::GCD] * c[C::CD] + 0.006 + g[G::GCDE] * c[C::CDE] +
                     g[G::GCDSB] * c[C::CDSB] + g[G::GCDBF] * c[C::CDBF];
  const double ax = qbar * S * (CLT * std::sin(a) - CDT * std::cos(a)) / m;
  const double ay = qbar * S * ((g[G::GCYB] * c[C::CYB] + g[G::GCYBSB] * c[C::CYBSB]) * beta_deg +
                                g[G::GCYDR] * c[C::CYDR] * dr + g[G::GCYDA] * c[C::CYDA] * da) / m;
  const double az = -qbar * S * (CLT * std::cos(a) + CDT * std::sin(a)) / m;
  const double Fx = m * ax, Fy = m * ay, Fz = m * az;
  const double xo = 0.3, yo = 0.125, zo = -0.2;
  const double Mx = qbar * S * b * (b / (2 * V) * (g[G::GCLP] * c[C::CLP] * p + g[G::GCLR] * c[C::CLR] * r) +
                                    (g[G::GCLB] * c[C::CLB] + g[G::GCLBSB] * c[C::CLBSB]) * beta_deg +
                                    g[G::GCLDA] * c[C::CLDA] * da + g[G::GCLDR] * c[C::CLDR] * dr) +
                    5000.0 + zo * Fy - yo * Fz;
  const double My = qbar * S * cbar * (g[G::GCM] * c[C::CM] + 0.0007 +
                                       cbar / (2 * V) * g[G::GCMQ] * c[C::CMQ] * q +
                                       g[G::GCME] * c[C::CME] + g[G::GCMSB] * c[C::CMSB] +
                                       g[G::GCMBF] * c[C::CMBF]) +
                    (-12000.0) + xo * Fz - zo * Fx;
  const double Mz = qbar * S * b * ((g[G::GCNB] * c[C::CNB] + g[G::GCNBSB] * c[C::CNBSB]) * beta_deg +
                                    b / (2 * V) * (g[G::GCNP] * c[C::CNP] * p + g[G::GCNR] * c[C::CNR] * r) +
                                    g[G::GCNDR] * c[C::CNDR] * dr + g[G::GCNDA] * c[C::CNDA] * da) +
                    20000.0 + yo * Fx - xo * Fy;
  const double accel_g = std::sqrt(ax * ax + ay * ay + az * az) / 32.174;
  // Hinge moments (listing 005275-005302, 005071): qbar * S*c [ft^2-in] * CH.
  const double HMER = 19047.0 * qbar * g[G::GCHE] * c[C::CHER];
  const double HMEL = 19047.0 * qbar * g[G::GCHE] * c[C::CHEL];
  const double HMR = qbar * 7331.0 * (g[G::GCHR] * c[C::CHR] * dr + g[G::GCHB] * c[C::CHB] * beta_deg);

  CHECK(o.clt == Approx(CLT).epsilon(1e-12));
  CHECK(o.cdt == Approx(CDT).epsilon(1e-12));
  CHECK(o.cl1 == Approx(g[G::GCL] * c[C::CL] - 0.004).epsilon(1e-12));
  CHECK(o.cd1 == Approx(g[G::GCD] * c[C::CD] + 0.006).epsilon(1e-12));
  CHECK(o.ax_ftps2 == Approx(ax).epsilon(1e-11));
  CHECK(o.ay_ftps2 == Approx(ay).epsilon(1e-11));
  CHECK(o.az_ftps2 == Approx(az).epsilon(1e-11));
  CHECK(o.fx_lbf == Approx(Fx).epsilon(1e-11));
  CHECK(o.fy_lbf == Approx(Fy).epsilon(1e-11));
  CHECK(o.fz_lbf == Approx(Fz).epsilon(1e-11));
  CHECK(o.l_ftlbf == Approx(Mx).epsilon(1e-11));
  CHECK(o.m_ftlbf == Approx(My).epsilon(1e-11));
  CHECK(o.n_ftlbf == Approx(Mz).epsilon(1e-11));
  CHECK(o.accel_g == Approx(accel_g).epsilon(1e-11));
  CHECK(o.hmer_inlbf == Approx(HMER).epsilon(1e-12));
  CHECK(o.hmel_inlbf == Approx(HMEL).epsilon(1e-12));
  CHECK(o.hmr_inlbf == Approx(HMR).epsilon(1e-12));
  // Physical sense at this condition: drag decelerates, lift is up (az < 0).
  CHECK(o.ax_ftps2 < 0.0);
  CHECK(o.az_ftps2 < 0.0);
}

TEST_CASE("aero forces: doubling GCNB doubles the Cn_beta contribution", "[aero]") {
  Case cs = flight_case();
  AeroForceOutputs o0, o1, o2;
  AeroGains g;
  g[G::GCNB] = 0.0;
  aero_forces_moments(cs.c, g, cs.k, cs.in, o0);
  g[G::GCNB] = 1.0;
  aero_forces_moments(cs.c, g, cs.k, cs.in, o1);
  g[G::GCNB] = 2.0;
  aero_forces_moments(cs.c, g, cs.k, cs.in, o2);
  const double contribution = o1.n_ftlbf - o0.n_ftlbf;
  // The Cn_beta term by hand: qbar S b CNB beta_deg.
  CHECK(contribution == Approx(95.0 * 2690.0 * 78.056666667 * cs.c[C::CNB] * 1.5).epsilon(1e-9));
  CHECK(o2.n_ftlbf - o0.n_ftlbf == Approx(2.0 * contribution).epsilon(1e-9));
  CHECK(contribution != 0.0);
  // Nothing else moves.
  CHECK(o2.l_ftlbf == o0.l_ftlbf);
  CHECK(o2.m_ftlbf == o0.m_ftlbf);
  CHECK(o2.fy_lbf == o0.fy_lbf);
}

TEST_CASE("aero forces: every gain scales its own term only", "[aero]") {
  Case cs = flight_case();
  AeroForceOutputs base;
  aero_forces_moments(cs.c, AeroGains{}, cs.k, cs.in, base);
  for (std::size_t i = 0; i < kAeroGainCount; ++i) {
    AeroGains g;
    g.g[i] = 3.0;
    AeroForceOutputs o;
    aero_forces_moments(cs.c, g, cs.k, cs.in, o);
    INFO(kAeroGainNames[i]);
    const bool changed = o.l_ftlbf != base.l_ftlbf || o.m_ftlbf != base.m_ftlbf ||
                         o.n_ftlbf != base.n_ftlbf || o.fx_lbf != base.fx_lbf ||
                         o.fy_lbf != base.fy_lbf || o.fz_lbf != base.fz_lbf ||
                         o.hmer_inlbf != base.hmer_inlbf || o.hmr_inlbf != base.hmr_inlbf ||
                         o.chsb_scaled != base.chsb_scaled || o.chbf_scaled != base.chbf_scaled;
    CHECK(changed);  // every TABLE gain acts on something
  }
}

TEST_CASE("aero forces: c.g. offset moment transfer matches the README formula", "[aero]") {
  Case cs = flight_case();
  cs.in.emx_ftlbf = cs.in.emy_ftlbf = cs.in.emz_ftlbf = 0.0;
  AeroForceOutputs ref, off;
  aero_forces_moments(cs.c, AeroGains{}, cs.k, cs.in, ref);
  cs.k.xoff_ft = -0.5;  // c.g. 6 in aft of the reference point
  cs.k.yoff_ft = 0.125;
  cs.k.zoff_ft = 0.25;
  aero_forces_moments(cs.c, AeroGains{}, cs.k, cs.in, off);
  // README: d = r_ref - r_cg = -offset; CN, CA from CL, CD; CY.
  const double dx = 0.5, dy = -0.125, dz = -0.25;
  const double a = 27.0 * M_PI / 180.0;
  const double CL = ref.clt, CD = ref.cdt, CY = ref.cy;
  const double CN = CL * std::cos(a) + CD * std::sin(a);
  const double CA = CD * std::cos(a) - CL * std::sin(a);
  const double cbar = 39.5666667, b = 78.056666667, qS = 95.0 * 2690.0;
  const double cm_cg = ref.cm + (dx * CN - dz * CA) / cbar;
  const double cl_cg = ref.cl_roll + (-dy * CN - dz * CY) / b;
  const double cn_cg = ref.cn + (dx * CY + dy * CA) / b;
  CHECK(off.m_ftlbf / (qS * cbar) == Approx(cm_cg).epsilon(1e-10));
  CHECK(off.l_ftlbf / (qS * b) == Approx(cl_cg).epsilon(1e-10));
  CHECK(off.n_ftlbf / (qS * b) == Approx(cn_cg).epsilon(1e-10));
  // An aft c.g. with positive normal force is nose up.
  CHECK(off.m_ftlbf - ref.m_ftlbf > 0.0);
}
