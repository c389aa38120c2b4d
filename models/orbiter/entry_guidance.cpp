// Transcription of the guidance code, listing 002100-003646. The FORTRAN's
// arithmetic IFs `IF(x) a,b,c` (x<0 -> a, x==0 -> b, x>0 -> c) are written as the
// comparisons they make, with the IF quoted. step() runs the listing's sections in
// order, one function each; the phase logic's GO TOs are kept as a small label machine
// (enum Label, phase_logic) whose labels call their phase's function, so each reads
// against its listing block.
// Decisions on garbled scan text are commented where they apply (docs/guidance.md
// lists them all).
#include "models/orbiter/entry_guidance.hpp"

#include <cmath>

#include "engine/kernel/batch_math.hpp"

namespace arfds::guidance {
namespace {

// FORTRAN SIGN(A,B): |A| with the sign of B (B = 0 gives +|A|).
double fsign(double a, double b) { return b >= 0.0 ? std::fabs(a) : -std::fabs(a); }

// A divisor kept at least `m` in magnitude, with its sign (division guards,
// docs/hardening.md "Division audit"; the listing's own TAP guard at 002321 is
// this with m = 1e-10). Identity whenever |d| >= m.
double floor_mag(double d, double m) { return fsign(std::fmax(std::fabs(d), m), d); }

void set_lights(Lights& l, bool l61, bool l62, bool l63, bool l64, bool l65, bool l46, bool l47,
                bool l48, bool l109) {
  l.ldiso61 = l61;
  l.ldiso62 = l62;
  l.ldiso63 = l63;
  l.ldiso64 = l64;
  l.ldiso65 = l65;
  l.ldiso46 = l46;
  l.ldiso47 = l47;
  l.ldiso48 = l48;
  l.ldiso109 = l109;
}

// y = m*x for 3x3 m (MULT31). Takes x by value so y may alias x (002277 calls
// MULT31(REC1,TA,TA) in place).
void mult31(const double m[3][3], const double x_in[3], double y[3]) {
  const double x[3] = {x_in[0], x_in[1], x_in[2]};
  for (int i = 0; i < 3; ++i) y[i] = m[i][0] * x[0] + m[i][1] * x[1] + m[i][2] * x[2];
}

}  // namespace

void unvec(const double v[3], double u[3]) {
  double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n < 0.00001) n = 0.00001;  // the listing's UNVEC: IF(AMAG.LT..00001) AMAG=.00001
  for (int i = 0; i < 3; ++i) u[i] = v[i] / n;
}

void reset(const Constants& k, State& s, int islecic, int nstrt) {
  s = State{};               // program-load zeros (the listing never clears the rest)
  s.islect = islecic;        // 000575 ISLECT=ISLECIC
  s.istrt = nstrt;           // 000577 ISTRT=NSTRT
  s.istart = 0;              // 000600
  s.ift = 0;                 // 000601
  s.idfg2 = s.idfg3 = 0;     // 000602
  s.istp = 0;                // 000605
  s.ba1 = k.ba1_reset;       // 000606 BAI=0. -- BAI is BA1 (map: BA1 referenced at 000606)
  s.vbb = k.vbb_reset;       // 000607 VBB=20500.
  s.yb = k.yb_reset;         // 000610 YB=.3054326191
}

bool sample_due(const Constants& k, double t_s, double guiddt_s, int int_pass) {
  // 002067 IF(INT-1)314,314,510
  if (int_pass > 1) return false;
  // 002072 `IF(AMODIT +.0025,GUIDDT) -.005)309,309,510` is IF(AMOD(T+.0025,GUIDDT)-.005):
  // the map lists T and GUIDDT referenced at 002072/002073; AMOD truncates like fmod.
  return std::fmod(t_s + k.sample_offset_s, guiddt_s) - k.sample_window_s <= 0.0;
}

namespace {

// What the sections before the phase logic (002100-002533) compute for the rest of the
// pass. Listing names; C16 and C17 the transition phase may still scale (472-473).
struct Pass {
  double V, VS, VI, VSd, VSOVS, GS;
  double COSGAM, COSPSIE;  // read by the controller (405)
  double XLFAC, XLOD, XLODS, DRAG;
  double HS;
  double TRANGE, ARC, PSIET, DELAZ;
  double C16, C17, C4, C5;
  double T1, T2;
};

// ---- 002100-002121: total acceleration, L/D, drag ----
void acceleration_and_lod(const Constants& k, const Inputs& in, Pass& p) {
  p.XLFAC = in.qso_fps2 * std::sqrt(in.ccl1 * in.ccl1 + in.ccd1 * in.ccd1 + in.cy_side * in.cy_side);
  // Guard: CD = 0 (no atmosphere, or a table) gives XLOD_MIN instead of 0/0 = NaN,
  // which would pass the `XLOD < xlod_min` test below.
  double XLOD = in.ccd1 > 1e-10 ? in.ccl1 / in.ccd1 : k.xlod_min;
  if (XLOD < k.xlod_min) XLOD = k.xlod_min;  // IF(XLOD-.5)300,301,301
  p.XLOD = XLOD;
  p.XLODS = XLOD * XLOD;
  p.DRAG = p.XLFAC / std::sqrt(1.0 + p.XLODS);
}

// ---- 002126-002151: scale height HS(V) ----
double scale_height(const Constants& k, double V) {
  double HS;
  if (V < k.hs_v_low || V > k.hs_v_high) {   // IF(V-15000.)303,307,302 / IF(V-22000.)307,307,304
    HS = V < k.hs_v_low ? k.hs_low_a + k.hs_low_b * V      // 303
                        : k.hs_high_a - k.hs_high_b * V;   // 304
    if (HS < k.hs_min) HS = k.hs_min;                      // 305 IF(HS-20500.)306,308,308
  } else {
    HS = k.hs_mid;                                         // 307
  }
  return HS;
}

// 002151-002265's geometry: the vehicle relative to the heading-alignment circle and the
// tangency point, up to the angles 002335 and 002265 take in one batch.
struct Tangency {
  double RG[3], RGP[3];
  double COSDV, SINDV, DVHEAD;
  bool by_sum_formulas, a_lower, c_negative, far_arc;
  double CTH;
};

// ---- 002151-002265: targeting to the heading-alignment circle ----
void target_circle(const Constants& k, const Inputs& in, double sinlon, double coslon, Tangency& g) {
  const double singcl = in.sin_gclat, cosgcl = in.cos_gclat;
  const double XYZE[3] = {in.reh_ft * coslon * cosgcl, in.reh_ft * sinlon * cosgcl,
                          in.reh_ft * singcl};
  double* RG = g.RG;
  double* RGP = g.RGP;
  mult31(k.rec, XYZE, RG);
  RG[2] += k.rte;                                   // 002162: relative to the runway
  RGP[0] = RG[0] + k.dbar;                          // 002164: relative to circle centre
  RGP[1] = RG[1] - fsign(k.rturn, RG[1]);
  RGP[2] = RG[2];
  const double DT =
      std::sqrt(std::fmax(0.0, RGP[0] * RGP[0] + RGP[1] * RGP[1] - k.rturn * k.rturn));
  // DVHEAD = A - C (002222), with A = ATAN2(-RGP(2),-RGP(1)) in [-pi, pi] and
  // C = SIGN(DTH,RG(2)), DTH = ATAN2(RTURN,DT) in [0, pi/2]. 002236-002242 need COS and
  // SIN of DVHEAD: from the two ATAN2s' arguments by the sum formulas (cos A = -RGP(1)/
  // |RGP(1..2)|, sin A = -RGP(2)/|..|, cos C = DT/|(RTURN,DT)|, sin C = SIGN(RTURN,RG(2))/
  // |(RTURN,DT)|). DVHEAD itself is then one ATAN2 of those, put back on A - C's branch
  // (A - C spans [-3pi/2, 3pi/2], ATAN2 [-pi, pi]): with sin A < 0 and C >= 0, A - C < 0;
  // with sin A >= 0 and C < 0, A - C > 0 (the sign bit of sin A says which half-plane
  // ATAN2 put A in, -0 included). The same values but for rounding, three libm calls
  // fewer than the listing's ATAN2, ATAN2, COS, SIN. A zero vector (undefined direction)
  // keeps the listing's form. That ATAN2 is taken in heading_and_range, in one batch with
  // PSIET's and the range angle's.
  const double hA = std::sqrt(RGP[0] * RGP[0] + RGP[1] * RGP[1]);
  const double hC = std::sqrt(k.rturn * k.rturn + DT * DT);
  g.by_sum_formulas = hA > 0.0 && hC > 0.0;
  g.DVHEAD = 0.0;
  g.a_lower = false;
  g.c_negative = false;
  if (g.by_sum_formulas) {
    const double ca = -RGP[0] / hA, sa = -RGP[1] / hA;
    const double cc = DT / hC, sc = fsign(k.rturn, RG[1]) / hC;
    g.COSDV = ca * cc + sa * sc;
    g.SINDV = sa * cc - ca * sc;
    g.a_lower = std::signbit(sa);
    g.c_negative = std::signbit(sc);
  } else {
    const double DTH = std::atan2(k.rturn, DT);
    g.DVHEAD = std::atan2(-RGP[1], -RGP[0]) - fsign(DTH, RG[1]);
    g.COSDV = std::cos(g.DVHEAD);
    g.SINDV = std::sin(g.DVHEAD);
  }
  // IF(RGP(1))312,312,310 ; 310 IF(ABS(RG(2))-RTURN)311,312,312 (311 below, with DVHEAD)
  g.far_arc = RGP[0] > 0.0 && std::fabs(RG[1]) < k.rturn;
  RGP[0] = -DT * g.COSDV;                           // 002236: vehicle from tangency point
  RGP[1] = -DT * g.SINDV;                           // 002242
  RG[2] -= k.rte;                                   // 002246: back to Earth-centred
  double TARE[3], UXYZE[3], UTARE[3];
  for (int j = 0; j < 3; ++j) TARE[j] = RG[j] - RGP[j];   // 315
  unvec(RG, UXYZE);
  unvec(TARE, UTARE);
  g.CTH = UXYZE[0] * UTARE[0] + UXYZE[1] * UTARE[1] + UXYZE[2] * UTARE[2];
}

// ---- 002272-002356: heading to the tangency point, range to go and azimuth error ----
void heading_and_range(const Constants& k, State& s, const Inputs& in, double sinlon, double coslon,
                       Tangency& g, Pass& p) {
  const double singcl = in.sin_gclat, cosgcl = in.cos_gclat;
  const double* RGP = g.RGP;
  double TA[3] = {-RGP[0], -RGP[1], -RGP[2]};       // 316
  mult31(k.rec1, TA, TA);                           // 002277 to Earth-fixed axes
  // 002302-002315 CIGAR: Earth-fixed -> local north, east, down.
  const double CIGAR[3][3] = {{-singcl * coslon, -singcl * sinlon, cosgcl},
                              {-sinlon, coslon, 0.0},
                              {-cosgcl * coslon, -cosgcl * sinlon, -singcl}};
  double TAP[3];
  mult31(CIGAR, TA, TAP);                           // 002316 (MULT3I = MULT31)
  for (int j = 0; j < 2; ++j)                       // 002321-002333
    if (std::fabs(TAP[j]) <= k.tap_min) TAP[j] = fsign(k.tap_min, TAP[j]);
  // DVHEAD, PSIET = ATAN2(TAP(2),TAP(1)) (002335) and ACOS(CTH) (002265) in one batch of
  // ATAN2s: ACOS(CTH) = ATAN2(SQRT((1-CTH)(1+CTH)), CTH), the same angle. Guard: a CTH
  // rounded past 1 in magnitude (unit vectors 0 or 180 deg apart) gives 0 or pi, where
  // the listing's ACOS would give NaN.
  const double CTH = g.CTH;
  batch_math::Lanes ay{g.SINDV, TAP[1], std::sqrt(std::fmax(0.0, (1.0 - CTH) * (1.0 + CTH))), 0.0};
  batch_math::Lanes ax{g.COSDV, TAP[0], CTH, 1.0}, angles;
  batch_math::atan2(ay, ax, angles);
  double DVHEAD = g.DVHEAD;
  if (g.by_sum_formulas) {
    DVHEAD = angles[0];
    if (g.a_lower && !g.c_negative && DVHEAD > 0.0) DVHEAD -= k.tpi;
    if (!g.a_lower && g.c_negative && DVHEAD < 0.0) DVHEAD += k.tpi;
  }
  double U = std::fabs(DVHEAD);
  if (g.far_arc) U = k.tpi - U;                     // 311
  p.ARC = k.rturn * U;
  p.TRANGE = k.atk * angles[2] + p.ARC * k.cnmfs;   // 002265, nmi
  p.PSIET = angles[1];
  double DELAZ = in.psie_rad - p.PSIET;
  // IF(PSIE*PSIET)325,325,328 ; 325 IF(ABS(PSIE)-HPI)328,328,326 ; 326 ... IF(PSIE)327,328,328
  if (in.psie_rad * p.PSIET <= 0.0 && std::fabs(in.psie_rad) > k.hpi) {
    DELAZ -= k.tpi;                                           // 326 (`TPI.` = TPI)
    if (in.psie_rad < 0.0) DELAZ += 2.0 * k.tpi;              // 327
  }
  p.DELAZ = DELAZ;
  // 002356 IF(ISTART-1)330,331,330. 002360 `RK2RQL` is RK2ROL (map: RK2ROL at 002363).
  if (s.istart != 1) s.rk2rol = -fsign(1.0, DELAZ);
  s.istart = 1;                                     // 331
}

// ---- 002365-002421: lateral deadband YB(V) and |L/D_v| limit LMN ----
void lateral_deadband(const Constants& k, State& s, const Pass& p) {
  const double V = p.V, XLOD = p.XLOD;
  // IF(YB -.0890117918)345,335,335: once YB has reached its 5 deg floor, YB and LMN
  // are no longer updated (LMN keeps its last value).
  if (!(s.yb < k.yb_freeze)) {
    s.yb = k.yb_a + k.yb_b * V;                     // 335
    if (s.yb > k.yb_max) s.yb = k.yb_max;           // IF(YB-.3054326191)336,339,337 ; 337
    else if (s.yb < k.yb_min) s.yb = k.yb_min;      // 336 IF(YB-.0872664626)338,339,339 ; 338
    s.lmn = k.almn2 * XLOD;                          // 339
    if (std::fabs(p.DELAZ) > s.yb - k.lmn_margin) s.lmn = k.almn1 * XLOD;  // 340
    if (V < k.v_lmn_low) s.lmn = k.almn_low * XLOD;  // 341 IF(V-3500.)342,345,345 ; 342
  }
}

// ---- 002423-002462: controller gains C16, C17 (recomputed every pass) ----
void controller_gains(const Constants& k, Pass& p) {
  const double DRAG = p.DRAG;
  double C17 = k.c17_a - k.c17_b * DRAG;            // 345
  double C16;
  if (DRAG > k.drag_high) {                         // IF(DRAG-40.)351,351,350
    C16 = k.c16_high;
  } else if (DRAG > k.drag_mid) {                   // 351 IF(DRAG-20.)353,353,352
    C16 = k.c16_mid_a - k.c16_mid_b * DRAG;
  } else if (DRAG > k.drag_low) {                   // 353 IF(DRAG-7.5)355,355,354
    C16 = k.c16_low_a - k.c16_low_b * DRAG;
  } else {                                          // 355
    C16 = k.c16_min_a - k.c16_min_b * DRAG;
    C17 = k.c17_min_a - k.c17_min_b * DRAG;
  }
  if (C17 < k.c17_floor) C17 = k.c17_floor;         // 360 IF(C17-.003)361,362,362
  p.C16 = C16;
  p.C17 = C17;
}

// ---- 002464-002527: altitude-rate bias C4 + C5*V ----
void rdot_bias(const Constants& k, Pass& p) {
  int seg = Constants::kRdotSegments - 1;           // 909
  for (int i = 0; i < Constants::kRdotSegments - 1; ++i)
    if (p.V > k.rdot_v_break[i]) {                  // IF(V-13600.)901,901,900 ...
      seg = i;
      break;
    }
  p.C4 = k.c4[seg];
  p.C5 = k.c5[seg];
}

// ---- phase logic 002541-003515 ----

// Listing labels of the phase logic (002541-003515).
enum class Label {
  L366, L367, L370, L371, L372, L380, L382, L383, L421, L440, L445, L450, L390, L400,
  L405, L410
};

// Locals of the phase logic. TT11/TT22 start at 0 because 435 reads them even when
// 426-430 did not run this pass (RFF is then zeroed at 437 or not used).
struct Phase {
  double LOD1 = 0.0;
  double BA = 0.0, COSBA = 0.0, TEMP = 0.0, VCG = 0.0, VBBS = 0.0, TT11 = 0.0, TT22 = 0.0;
  double COSBA_OF = std::nan("");  // the BA that COSBA is the cosine of (450 reuses it)
  double RFF = 0.0, REQ = 0.0, RCG = 0.0, R11 = 0.0, R12 = 0.0, BA2 = 0.0;
};

// 002541: IF(ISTRT)365,366,365 ; 365 GO TO(370,380,390,400)ISLECT
Label phase_entry(const State& s) {
  if (s.istrt == 0) return Label::L366;
  switch (s.islect) {
    case 1: return Label::L370;
    case 2: return Label::L380;
    case 3: return Label::L390;
    case 4: return Label::L400;
    // An index out of range continues with the next statement (366); this happens
    // only if ISTRT is set (NSTRT) while ISLECT is 0.
    default: return Label::L366;
  }
}

// 366-367: constant attitude until XLFAC reaches GSTART*GS.
Label constant_attitude(const Constants& k, State& s, const Pass& p, Phase& f, Label at) {
  if (at == Label::L366)  // IF(XLFAC-(GSTART*GS))367,370,370
    return p.XLFAC < k.gstart * p.GS ? Label::L367 : Label::L370;
  // 367. `LMNI` is LMN (map: LMN at 002556).
  f.LOD1 = std::fabs(s.lmn);
  set_lights(s.lights, true, false, false, false, false, false, false, false, true);
  return Label::L410;
}

// 370-372: constant heat rate.
Label constant_heat_rate(const Constants& k, State& s, const Pass& p, Label at) {
  const double V = p.V;
  switch (at) {
    case Label::L370:  // IF(V-20500.)380,382,382
      s.istrt = 1;
      return V < k.v_eq_glide ? Label::L380 : Label::L382;
    case Label::L371:  // 002577 heat-rate drag profile; IF(DREFP-T2)372,372,390
      s.drefp = s.c21 + s.c22 * V + s.c23 * p.VS;
      return s.drefp <= p.T2 ? Label::L372 : Label::L390;
    default:  // 372
      // 002607 `2.*C21*VI +C22`: VI = 1/V (001636); this is hdot = HS*(dD/dV - 2D/V).
      s.rdtref = -p.HS * (2.0 * s.c21 * p.VI + s.c22) + p.C4 + p.C5 * V;
      s.aldref = -p.T1 / floor_mag(s.drefp, k.drefp_floor);  // guard: DREFP = 0
      s.islect = 1;
      set_lights(s.lights, false, true, false, false, false, true, false, false, false);
      return Label::L405;
  }
}

// 380-383: equilibrium glide ranging, the bank angle to start the iteration with.
Label glide_start(const Constants& k, State& s, const Pass& p, Phase& f, Label at) {
  const double V = p.V;
  switch (at) {
    case Label::L380:  // IF(V-9000.)400,381,381
      s.islect = 2;
      set_lights(s.lights, false, false, true, false, false, false, true, false, false);
      if (V < k.v_transition) return Label::L400;
      // 381 IF(DREFP-(T2-2.))382,382,450
      return s.drefp <= p.T2 - k.drag_margin ? Label::L382 : Label::L450;
    case Label::L382:
      s.istp = 1;
      return Label::L383;
    default:  // 383. `BA=BAL*DTR` is BA1 (map: BA1 referenced at 002661)
      f.BA = s.ba1 * k.dtr;
      if (s.ift == 0) {                           // IF(IFT)385,384,385 ; 384
        f.BA = k.ba_start * k.dtr;
        s.ba1 = k.ba_start;
      }
      s.vbb = V;                                  // 385
      if (V > k.v_eq_glide) s.vbb = k.v_eq_glide; // IF(V-20500.)421,421,420 ; 420
      return Label::L421;
  }
}

// 421-438: range prediction for bank BA.
Label glide_range(const Constants& k, State& s, const Pass& p, Phase& f) {
  const double V = p.V, VS = p.VS, GS = p.GS;
  f.COSBA = std::cos(f.BA);
  f.COSBA_OF = f.BA;
  // With ISTP = 3 the GO TO below goes to 450, which reads none of the ranges
  // TT11, TT22, RFF, REQ, RCG; only C21-C23 and COSBA are needed then.
  const bool ranges = s.istp != 3;
  f.TEMP = k.lod_eq * k.vsats * f.COSBA / GS;
  // IF((ALFM*TEMP)-VSATS)422,423,423 ; 422 ... IF(VCG-VQ)423,425,425
  if (k.alfm * f.TEMP < k.vsats) {
    f.VCG = std::sqrt(k.vsats - k.alfm * f.TEMP);
    if (f.VCG < k.vq) f.VCG = k.vq;
  } else {
    f.VCG = k.vq;                                 // 423
  }
  if (V >= k.v_eq_glide) {                        // 425 IF(V-20500.)435,426,426
    f.VBBS = s.vbb * s.vbb;                       // 426
    const double VBBS = f.VBBS;
    // Guard: bank 90 deg (COSBA = 0).
    const double D23 = -GS * (VBBS / k.vsats - 1.0) / (floor_mag(f.COSBA, 1e-10) * k.lod_eq);
    const double AK = -k.ak_factor * D23 / s.vbb;  // VBB >= V_EQ_GLIDE here (V >= 20500 ft/s)
    s.c23 = -AK / k.c23_scale;
    s.c22 = k.c22_factor * s.c23;
    s.c21 = D23 - s.c22 * s.vbb - s.c23 * VBBS;
    // Guard: C23 = 0 (VBB^2 = VSATS: the profile is identically zero) gives
    // no heat-rate range instead of 0/0.
    if (ranges && std::fabs(s.c23) >= 1e-20) {
      f.TT11 = -0.5 / s.c23 *
               std::log((s.c21 + s.c22 * s.vbb + s.c23 * VBBS) / (s.c21 + s.c22 * V + s.c23 * VS));
      const double SQ = 4.0 * s.c23 * s.c21 - s.c22 * s.c22;
      if (std::fabs(SQ) <= 1e-12 * s.c22 * s.c22) {
        // Guard: SQ = 0 makes both closed forms 0/0 (atan(x/0), log(1)/0);
        // their common limit is C22/C23 (1/(2 C23 V + C22) - 1/(2 C23 VBB + C22)).
        f.TT22 = s.c22 / s.c23 * (1.0 / (2.0 * s.c23 * V + s.c22) - 1.0 / (2.0 * s.c23 * s.vbb + s.c22));
      } else if (SQ >= 0.0) {                     // IF(SQ)430,429,429 ; 429
        const double SQQ = std::sqrt(SQ);
        f.TT22 = s.c22 / (s.c23 * SQQ) *
                 (std::atan((2.0 * s.c23 * s.vbb + s.c22) / SQQ) -
                  std::atan((2.0 * s.c23 * V + s.c22) / SQQ));
      } else {                                    // 430
        const double SQQ = std::sqrt(-SQ);
        const double E1 = (2.0 * s.c23 * s.vbb + s.c22 - SQQ) / (2.0 * s.c23 * s.vbb + s.c22 + SQQ);
        const double E2 = (2.0 * s.c23 * V + s.c22 - SQQ) / (2.0 * s.c23 * V + s.c22 + SQQ);
        f.TT22 = (s.c22 / (s.c23 * 2.0 * SQQ)) * std::log(E1 / E2);
      }
    }
  }
  f.VBBS = s.vbb * s.vbb;                         // 435
  f.RFF = (f.TT11 + f.TT22) * k.cnmfs;
  if (f.VCG > V) return Label::L450;              // IF(VCG-V)436,436,450
  if (V < k.v_eq_glide) f.RFF = 0.0;              // 436 IF(V-20500.)437,438,438 ; 437
  // 438 equilibrium-glide range VBB -> VCG and constant-drag range VCG -> VQ, nmi
  // Guard: VBB^2 = VSATS (log of x/0): no equilibrium-glide range.
  if (ranges) {
    f.REQ = std::fabs(f.VBBS - k.vsats) < 1.0
                ? 0.0
                : 0.5 * f.TEMP * k.cnmfs * std::log((f.VCG * f.VCG - k.vsats) / (f.VBBS - k.vsats));
    f.RCG = k.cnmfs * (f.VCG * f.VCG - k.vq * k.vq) / (2.0 * k.alfm);
  }
  // GO TO (440,445,450)ISTP
  return s.istp == 1 ? Label::L440 : (s.istp == 2 ? Label::L445 : Label::L450);
}

// 440: the range at BA1, then a trial bank BA1 -+ DBB.
Label glide_trial_bank(const Constants& k, State& s, Phase& f) {
  f.R11 = f.REQ + f.RCG + f.RFF;
  double DBB = -k.dbb;                            // IF(BA1-35.)442,442,441 ; 441 DBB=5.
  if (s.ba1 > k.ba_dbb_switch) DBB = k.dbb;
  f.BA2 = s.ba1 - DBB;                            // 442
  f.BA = f.BA2 * k.dtr;
  s.istp = 2;
  return Label::L421;
}

// 445-449: secant step on range vs bank.
Label glide_secant(const Constants& k, State& s, const Pass& p, Phase& f) {
  f.R12 = f.REQ + f.RCG + f.RFF;
  // Guard: range flat in bank (R11 = R12): keep BAD = BA1.
  s.bad = std::fabs(f.R11 - f.R12) < 1e-10
              ? s.ba1
              : s.ba1 + ((p.TRANGE - f.R11 - k.rpt) / ((f.R11 - f.R12) / (s.ba1 - f.BA2)));
  if (s.bad < k.bad_min) s.bad = k.bad_min;        // IF(BAD)446,449,447 ; 446
  else if (s.bad > k.bad_max) s.bad = k.bad_max;   // 447 IF(BAD-85.)449,449,448 ; 448
  s.ba1 = s.bad;                                   // 449
  s.ift = 1;
  s.istp = 3;
  return Label::L383;
}

// 450-457: equilibrium-glide drag and altitude-rate references.
Label glide_references(const Constants& k, State& s, const Pass& p, const Phase& f) {
  const double V = p.V, GS = p.GS, HS = p.HS;
  const double TDREF = (p.VSOVS - 1.0) * GS;
  // After 445 -> 383 -> 421, BA = BA1*DTR = BAD*DTR: COSBA is already its cosine.
  const double BADR = s.bad * k.dtr;
  const double COSBADD = k.lod_eq * (BADR == f.COSBA_OF ? f.COSBA : std::cos(BADR));
  s.drefp = -TDREF / COSBADD;  // COSBADD: BAD <= BAD_MAX (85 deg), safe
  const double DREFPd = floor_mag(s.drefp, k.drefp_floor);  // guard: V^2 = VSATS
  // 003171 `RDREF=` is RDTREF (no RDREF in the map; RDTREF referenced at 003203).
  s.rdtref = -2.0 * HS * s.drefp * p.VI - 2.0 * HS * GS * V / (COSBADD * k.vsats) + p.C4 + p.C5 * V;
  s.vold = V;
  s.rdtold = s.rdtref;
  s.aldref = -p.T1 / DREFPd + 2.0 * HS * GS / (COSBADD * k.vsats) + 2.0 * HS * s.drefp / p.VSd;
  if (V > k.v_eq_glide) return Label::L371;       // IF(V-20500.)457,457,371
  return s.drefp < p.T2 ? Label::L405 : Label::L390;  // 457 IF(DREFP-T2)405,390,390
}

// 390-395: constant drag.
Label constant_drag(const Constants& k, State& s, const Pass& p) {
  const double V = p.V, HS = p.HS;
  s.islect = 3;                                   // IF(V-9000.)400,391,391
  set_lights(s.lights, false, false, false, true, false, false, false, true, false);
  if (V < k.v_transition) return Label::L400;
  s.drefp = p.T2;                                 // 391
  s.rdtref = -2.0 * HS * s.drefp * p.VI + p.C4 + p.C5 * V;   // 003246 `RDREF` = RDTREF
  if (s.idfg2 <= 0) {                             // IF(IDFG2)392,392,393 ; 392
    s.v1old = s.vold - k.blend_dv;
    s.rdc = k.blend_rate * (s.rdtref - s.rdtold);
    s.idfg2 = 1;
  }
  // 393 IF(V-V1OLD)395,395,394 ; 394 `RDREF=RDTREF-RDC*(V-V1OLD)` stores RDTREF
  if (V > s.v1old) s.rdtref = s.rdtref - s.rdc * (V - s.v1old);
  s.vold2 = V;                                    // 395
  s.rdtol2 = s.rdtref;
  s.aldref = -p.T1 / floor_mag(p.T2, k.drefp_floor) + 2.0 * HS * s.drefp / p.VSd;  // guard: T2 = 0 at V = VQ
  return Label::L405;
}

// 400-479: transition.
Label transition(const Constants& k, State& s, const Inputs& in, Pass& p) {
  const double V = p.V, VS = p.VS, GS = p.GS, HS = p.HS, VI = p.VI;
  s.islect = 4;
  set_lights(s.lights, false, false, false, false, true, false, false, false, false);
  const double EEF = GS * in.ha_ft + 0.5 * VS;
  double C11 = 0.0, RER1 = 0.0, R11t = 0.0;
  for (int ITR = 1;; ++ITR) {
    // 460 IF(DREFP-(DF+.01))396,398,398 ; 396 IF(DREFP-(DF-.01))398,398,397 ; 397
    if (s.drefp < k.df + k.drefp_band && s.drefp > k.df - k.drefp_band)
      s.drefp = k.df + fsign(k.drefp_band, s.drefp - k.df);
    if (s.drefp < k.drefp_floor) s.drefp = k.drefp_floor;  // 398 ; 399
    C11 = (s.drefp - k.df) / floor_mag(EEF - k.eef4, 1.0);  // 401 (guard: EEF = EEF4)
    RER1 = -k.cnmfs / C11 * std::log(k.df / s.drefp);      // range to DF, nmi
    if (ITR == 1) {                                        // GO TO(465,470)ITR ; 465
      R11t = RER1;
      s.drefp = s.drefp + k.secant_step;
      continue;
    }
    const double R12t = RER1;                              // 470
    // Guard: a flat secant (R11 = R12) keeps DREFP (before the trial step).
    s.drefp = std::fabs(R11t - R12t) < 1e-10
                  ? s.drefp - k.secant_step
                  : s.drefp - ((p.TRANGE - R11t - k.rpt1) / (R11t - R12t)) - k.secant_step;
    break;
  }
  if (s.drefp < k.drefp_floor) s.drefp = k.drefp_floor;   // IF(DREFP-.01)466,467,467
  const double DLIM = k.dlim_g * GS / std::sqrt(1.0 + p.XLODS);   // 467
  if (s.drefp > DLIM) {                         // IF(DREFP-DLIM)472,472,471 ; 471
    s.drefp = DLIM;
    C11 = 0.0;  // 003422 `CLL=0.` is C11 (map: C11 referenced at 003422; no CLL)
  }
  if (V < k.v_gain) {                           // 472 IF(V-7600.)473,475,475 ; 473
    p.C16 = k.c16_factor * p.C16;
    p.C17 = k.c17_factor * p.C17;
  }
  const double CAGI = 1.0 / (VS + 2.0 * GS * HS);   // 475
  const double VC = VS * V;
  // 003440 `RDREF=` is RDTREF (map: RDTREF referenced at 003451)
  s.rdtref = (-HS * (2.0 * s.drefp * V - C11 * VC) + p.C4 * VS + p.C5 * VC) * CAGI;
  if (s.idfg3 <= 0) {                           // IF(IDFG3)476,476,477 ; 476
    s.v2old = s.vold2 - k.blend_dv;
    s.rdc = (s.rdtref - s.rdtol2) * k.blend_rate;
    s.idfg3 = 1;
  }
  if (V > s.v2old) s.rdtref = s.rdtref - s.rdc * (V - s.v2old);  // 477 ; 478
  const double RD = s.rdtref;                   // 479
  s.aldref = GS * (1.0 - p.VSOVS) / s.drefp + 2.0 * V * RD * CAGI +
             2.0 * RD * RD * GS * CAGI / s.drefp + 2.0 * s.drefp * HS * CAGI +
             2.0 * GS * RD * HS * VI * CAGI + RD * VI + GS * RD * RD / (s.drefp * p.VSd);
  return Label::L405;
}

// 405-407: the drag / altitude-rate controller.
Label controller(const Constants& k, State& s, const Inputs& in, const Pass& p, Phase& f) {
  // 003515 HDSER; 003521 `HDSE*CSGAM*CDSPSIE` is HDSER*COSGAM*COSPSIE (map:
  // HDSER stored at 003520 (`HOSEN`), COSGAM at 003522, COSPSIE at 003523).
  const double HDSER = p.V * in.reh_ft * in.reh_ft * in.sin_gclat * in.cos_gclat;
  s.rdtref = s.rdtref - k.oblate_k * HDSER * p.COSGAM * p.COSPSIE;
  f.LOD1 = s.aldref + p.C16 * (p.DRAG - s.drefp) - p.C17 * (in.hadot_fps - s.rdtref);
  if (std::fabs(f.LOD1) > p.XLOD) f.LOD1 = fsign(p.XLOD, f.LOD1);  // IF(ABS(LOD1)-XLOD)410,410,407
  return Label::L410;
}

// 410-416: lateral logic (bank reversals).
void lateral_logic(State& s, const Pass& p, Phase& f) {
  // IF(ABS(LOD1)-LMN)413,411,411 ; 411 IF(DELAZ*RK2ROL)412,412,413 ; 412
  if (std::fabs(f.LOD1) >= s.lmn && p.DELAZ * s.rk2rol <= 0.0) {
    f.LOD1 = fsign(s.lmn, f.LOD1);
  } else if (std::fabs(p.DELAZ) >= s.yb && p.DELAZ * s.rk2rol > 0.0) {
    s.rk2rol = -s.rk2rol;  // 413 IF(ABS(DELAZ)-YB)480,415,415 ; 415 ...480,480,416 ; 416
  }
}

// The phase logic, 002541-003515, as the listing's GO TOs run through it: the vertical
// L/D command LOD1.
double phase_logic(const Constants& k, State& s, const Inputs& in, Pass& p) {
  Phase f;
  for (Label next = phase_entry(s);;) {
    switch (next) {
      case Label::L366:
      case Label::L367: next = constant_attitude(k, s, p, f, next); break;
      case Label::L370:
      case Label::L371:
      case Label::L372: next = constant_heat_rate(k, s, p, next); break;
      case Label::L380:
      case Label::L382:
      case Label::L383: next = glide_start(k, s, p, f, next); break;
      case Label::L421: next = glide_range(k, s, p, f); break;
      case Label::L440: next = glide_trial_bank(k, s, f); break;
      case Label::L445: next = glide_secant(k, s, p, f); break;
      case Label::L450: next = glide_references(k, s, p, f); break;
      case Label::L390: next = constant_drag(k, s, p); break;
      case Label::L400: next = transition(k, s, in, p); break;
      case Label::L405: next = controller(k, s, in, p, f); break;
      case Label::L410: lateral_logic(s, p, f); return f.LOD1;
    }
  }
}

// ---- 003567-003646: roll and angle-of-attack commands ----
void commands(const Constants& k, const State& s, const Pass& p, double LOD1, Outputs& o) {
  const double V = p.V;
  double ARG = LOD1 / p.XLOD;                       // 480
  if (std::fabs(ARG) >= 1.0) ARG = fsign(1.0, LOD1);  // IF(ABS(ARG)-1.)482,481,481 ; 481
  double ROLLC = s.rk2rol * std::acos(ARG);         // 482
  double ALPCMD;
  if (V > k.v_alpha_high) {                         // IF(V-13600.)484,484,483 ; 483
    ALPCMD = k.alpha_high;
  } else if (V > k.v_alpha_mid) {                   // 484 IF(V-9000.)486,486,485 ; 485
    ALPCMD = k.alpha_mid_a + k.alpha_mid_b * V;
  } else {
    bool low = false;                               // 486 IF(V-8000.)487,490,490
    if (V < k.v_roll_limit) {
      // 487 IF(ABS(ROLLC)-1.22173)489,489,488 ; 488
      if (std::fabs(ROLLC) > k.roll_limit) ROLLC = fsign(k.roll_limit, ROLLC);
      low = V <= k.v_alpha_low;                     // 489 IF(V-5000.)491,491,490
    }
    ALPCMD = low ? k.alpha_low_a + k.alpha_low_b * V                              // 491
                 : k.alpha_quad_a + k.alpha_quad_b * V + k.alpha_quad_c * p.VS;   // 490
  }
  o.alphac_deg = ALPCMD;                            // 492
  o.phicm_deg = k.rtd * ROLLC;                      // 003646
  o.rollc_rad = ROLLC;
}

}  // namespace

// One pass, section by section as the listing orders them.
void step(const Constants& k, State& s, const Inputs& in, Outputs& o) {
  Pass p;
  p.V = in.v_fps;
  const double V = p.V;
  p.VS = V * V;                        // 001640
  // 001636. Guard (not in the listing): V >= 1 ft/s, far below the entry range,
  // so that a stopped or initial-state evaluation (V = 0) stays finite.
  p.VI = 1.0 / std::fmax(V, 1.0);
  p.VSd = std::fmax(p.VS, 1.0);        // V^2 as a divisor, the same guard
  p.VSOVS = p.VS / k.vsats;            // 001641
  p.GS = k.gs;
  // SIN/COS(RLON) (002151) and COS(GAMMA), COS(PSIE) (003522-003523, read at 405) in one
  // batch (engine/kernel/batch_math.hpp).
  batch_math::Lanes trig_in{in.rlon_rad, in.gamma_rad, in.psie_rad, 0.0}, trig_sin, trig_cos;
  batch_math::sincos(trig_in, trig_sin, trig_cos);
  const double sinlon = trig_sin[0], coslon = trig_cos[0];
  p.COSGAM = trig_cos[1];
  p.COSPSIE = trig_cos[2];

  acceleration_and_lod(k, in, p);      // 002100-002121
  p.HS = scale_height(k, V);           // 002126-002151
  Tangency g;
  target_circle(k, in, sinlon, coslon, g);             // 002151-002265
  heading_and_range(k, s, in, sinlon, coslon, g, p);   // 002272-002356
  lateral_deadband(k, s, p);           // 002365-002421
  controller_gains(k, p);              // 002423-002462
  rdot_bias(k, p);                     // 002464-002527

  // ---- 002527-002533 ----
  p.T1 = (in.vinert_fps * in.vinert_fps / k.vsats - 1.0) * p.GS;
  // Guard: range to go = RPT kept 1e-10 nmi from zero (as TAP at 002321).
  p.T2 = k.cnmfs * (p.VS - k.vq * k.vq) / (2.0 * floor_mag(p.TRANGE - k.rpt, 1e-10));

  const double LOD1 = phase_logic(k, s, in, p);   // 002541-003515
  commands(k, s, p, LOD1, o);                     // 003567-003646

  o.islect = s.islect;
  o.drag_fps2 = p.DRAG;
  o.drefp_fps2 = s.drefp;
  o.rdtref_fps = s.rdtref;
  o.aldref = s.aldref;
  o.lod1 = LOD1;
  o.xlod = p.XLOD;
  o.xlfac_fps2 = p.XLFAC;
  o.trange_nmi = p.TRANGE;
  o.arc_ft = p.ARC;
  o.delaz_rad = p.DELAZ;
  o.psiet_rad = p.PSIET;
  o.yb_rad = s.yb;
  o.hs_ft = p.HS;
  o.t2_fps2 = p.T2;
  o.c16 = p.C16;
  o.c17 = p.C17;
  o.lights = s.lights;
}

}  // namespace arfds::guidance
