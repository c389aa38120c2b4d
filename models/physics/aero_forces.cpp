#include "models/physics/aero_forces.hpp"

#include <cmath>

namespace arfds {

void aero_forces_moments(const AeroCoefficients& c, const AeroGains& g,
                         const AeroForceConstants& k, const AeroForceInputs& in,
                         AeroForceOutputs& o) {
  using C = AeroCoef;
  using G = AeroGain;
  constexpr double kRadToDeg = 57.29577951308232;
  const double sinalp = in.sin_alpha;
  const double cosalp = in.cos_alpha;
  const double betdg = in.beta_rad * kRadToDeg;  // 001604 BETDG=BETA*RTD
  const double dela = in.delta_a_deg;
  const double delr = in.delta_r_deg;

  // 001727-001731, 002061-002063: basic coefficients with gains, plus viscous.
  o.cl1 = g[G::GCL] * c[C::CL] + in.clv;
  o.cd1 = g[G::GCD] * c[C::CD] + in.cdv;
  // 005424-005433. The scan reads 005424 "CCD=CCL1 +GCDE*CDE..."; the cross-reference
  // map lists CCD1 as used at 005423 and CCL1 only at 005432, so it is CCD1.
  o.cdt = o.cd1 + g[G::GCDE] * c[C::CDE] + g[G::GCDSB] * c[C::CDSB] + g[G::GCDBF] * c[C::CDBF];
  o.clt = o.cl1 + g[G::GCLE] * c[C::CLE] + g[G::GCLSB] * c[C::CLSB] + g[G::GCLBF] * c[C::CLBF];
  // 005450 (scan "GGYB", "GGYBSB", "CYDA +DELA1": GCYB, GCYBSB, CYDA*DELA)).
  o.cy = (g[G::GCYB] * c[C::CYB] + g[G::GCYBSB] * c[C::CYBSB]) * betdg +
         g[G::GCYDR] * c[C::CYDR] * delr + g[G::GCYDA] * c[C::CYDA] * dela;

  // 005442-005512; QSO = QS*OMASSI (001703, scan "QSD"). Thrust TX=TY=TZ=0 (004737).
  const double qs = in.qbar_psf * k.s_ft2;
  const double qso = qs / k.mass_slug;
  o.ax_ftps2 = qso * (o.clt * sinalp - o.cdt * cosalp);
  o.ay_ftps2 = qso * o.cy;
  o.az_ftps2 = -qso * (o.clt * cosalp + o.cdt * sinalp);
  o.accel_g = std::sqrt(o.ax_ftps2 * o.ax_ftps2 + o.ay_ftps2 * o.ay_ftps2 +
                        o.az_ftps2 * o.az_ftps2) / k.g0_ftps2;
  o.fx_lbf = k.mass_slug * o.ax_ftps2;
  o.fy_lbf = k.mass_slug * o.ay_ftps2;
  o.fz_lbf = k.mass_slug * o.az_ftps2;

  // 005562-005564: BTY = (b/2)/V, CTV = (c/2)/V. At V = 0 the rate terms are
  // undefined; they are dropped rather than producing inf (entry never has V = 0).
  const double vi = in.v_fps > 0.0 ? 1.0 / in.v_fps : 0.0;
  const double bty = 0.5 * k.span_ft * vi;
  const double ctv = 0.5 * k.chord_ft * vi;

  // 005572-005672. Moment coefficients about the reference point.
  o.cl_roll = bty * (g[G::GCLP] * c[C::CLP] * in.p_radps + g[G::GCLR] * c[C::CLR] * in.r_radps) +
              betdg * (g[G::GCLB] * c[C::CLB] + g[G::GCLBSB] * c[C::CLBSB]) +
              g[G::GCLDA] * c[C::CLDA] * dela + g[G::GCLDR] * c[C::CLDR] * delr;
  // 005622: CMV carries no gain; q damping uses CTV only (appendix C's bracket
  // around the control increments is a typesetting slip; the listing is clear).
  o.cm = g[G::GCM] * c[C::CM] + in.cmv + ctv * g[G::GCMQ] * c[C::CMQ] * in.q_radps +
         g[G::GCME] * c[C::CME] + g[G::GCMSB] * c[C::CMSB] + g[G::GCMBF] * c[C::CMBF];
  o.cn = (g[G::GCNB] * c[C::CNB] + g[G::GCNBSB] * c[C::CNBSB]) * betdg +
         bty * (g[G::GCNP] * c[C::CNP] * in.p_radps + g[G::GCNR] * c[C::CNR] * in.r_radps) +
         g[G::GCNDR] * c[C::CNDR] * delr + g[G::GCNDA] * c[C::CNDA] * dela;

  // Transfer to the c.g.: M_cg = M_ref - off x F, with off the c.g. position from the
  // reference point. Listing "-(YOFF*FZ-ZOFF*FY)" etc. equals appendix C's
  // "+Z_off F_Y - Y_off F_Z"; both agree, and with d = -off this is the README's
  // Cm_cg = Cm_ref + (dx*CN - dz*CA)/c.
  o.l_ftlbf = qs * k.span_ft * o.cl_roll + in.emx_ftlbf -
              (k.yoff_ft * o.fz_lbf - k.zoff_ft * o.fy_lbf);
  o.m_ftlbf = qs * k.chord_ft * o.cm + in.emy_ftlbf -
              (k.zoff_ft * o.fx_lbf - k.xoff_ft * o.fz_lbf);
  o.n_ftlbf = qs * k.span_ft * o.cn + in.emz_ftlbf -
              (k.xoff_ft * o.fy_lbf - k.yoff_ft * o.fx_lbf);

  // Hinge moments. 005275-005302: HMEC=19047.*QB*GCHE; HMER=HMEC*CHER; HMEL=HMEC*CHEL.
  const double hmec = k.elevon_hinge_ref_ft2in * in.qbar_psf * g[G::GCHE];
  o.hmer_inlbf = hmec * c[C::CHER];
  o.hmel_inlbf = hmec * c[C::CHEL];
  // 005071 HMR=QB*7331.*(CHR*DELR+CHB*BETDG). The listing sets GCHR and GCHB
  // (000514) but never reads them; they are applied here so that every TABLE gain
  // acts (default 1 reproduces the listing).
  o.hmr_inlbf = in.qbar_psf * k.rudder_hinge_ref_ft2in *
                (g[G::GCHR] * c[C::CHR] * delr + g[G::GCHB] * c[C::CHB] * betdg);
  // GCHSB, GCHBF: set at 000514/000526, no listing equation; exposed as scaled coefficients.
  o.chsb_scaled = g[G::GCHSB] * c[C::CHSB];
  o.chbf_scaled = g[G::GCHBF] * c[C::CHBF];
}

}  // namespace arfds
