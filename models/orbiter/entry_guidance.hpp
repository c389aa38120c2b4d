// Space Shuttle orbiter entry guidance (TM X-3496 appendix A), a transcription of
// listing 002100-003646: five phases (constant attitude, constant heat rate,
// equilibrium glide ranging, constant drag, transition), targeting to the runway
// heading-alignment circle, range predictions, the drag/altitude-rate controller,
// lateral deadband and bank reversals, and the roll and angle-of-attack commands.
// docs/guidance.md describes it phase by phase.
#pragma once

#include <type_traits>

#include "models/orbiter/guidance_constants.hpp"

namespace arfds::guidance {

// Phase lights (LDISO channels) as the listing sets them in each phase.
struct Lights {
  bool ldiso61 = false, ldiso62 = false, ldiso63 = false, ldiso64 = false, ldiso65 = false;
  bool ldiso46 = false, ldiso47 = false, ldiso48 = false, ldiso109 = false;
};

// Every guidance variable that persists from one guidance pass to the next
// (read before it is written on some path through 002100-003646).
struct State {
  int istart;  // ISTART: 0 until the first pass has set RK2ROL from DELAZ
  int istrt;   // ISTRT: 0 until XLFAC has reached GSTART*GS
  int islect;  // ISLECT: phase 1 heat rate, 2 equilibrium glide, 3 constant drag, 4 transition
  int ift;     // IFT: 0 until the first bank-angle iteration (BA1 starts at 60 deg)
  int istp;    // ISTP: bank iteration step (set before use; kept for inspection)
  int idfg2;   // IDFG2: constant-drag blend initialised
  int idfg3;   // IDFG3: transition blend initialised
  double rk2rol;      // RK2ROL: roll direction, +1 right, -1 left
  double yb;          // YB: lateral deadband, rad
  double lmn;         // LMN: |L/D_v| limit; frozen once YB < YB_FREEZE (002365)
  double ba1;         // BA1: first bank guess of the next iteration, deg
  double bad;         // BAD: equilibrium-glide bank angle, deg
  double vbb;         // VBB: heat-rate / equilibrium-glide intersection velocity, ft/s
  double c21, c22, c23;  // heat-rate drag polynomial, ft/s^2, 1/s, 1/ft (371 may use old ones)
  double drefp;       // DREFP: drag reference, ft/s^2 (transition iterates from it)
  double rdtref;      // RDTREF: altitude-rate reference, ft/s (after the 003521 correction)
  double aldref;      // ALDREF: reference L/D
  double vold, rdtold;    // VOLD ft/s, RDTOLD ft/s: last equilibrium-glide pass
  double v1old;           // V1OLD ft/s
  double vold2, rdtol2;   // VOLD2 ft/s, RDTOL2 ft/s: last constant-drag pass
  double v2old;           // V2OLD ft/s
  double rdc;             // RDC: altitude-rate blend slope, (ft/s)/(ft/s)
  Lights lights;
};
static_assert(std::is_trivially_copyable_v<State>);

// What the guidance reads from the vehicle and navigation (listing names).
struct Inputs {
  double v_fps;        // V: air-relative speed (001551)
  double vinert_fps;   // VINERT: inertial speed (001647)
  double ha_ft;        // HA: altitude above the oblate Earth
  double hadot_fps;    // HADOT = -VZRG
  double reh_ft;       // REH: geocentric radius
  // SINGCL, COSGCL: sine and cosine of the geocentric latitude GCLAT, the equations of
  // motion's values (001412-001414; the rigid body forms them as Z/REH and its companion).
  double sin_gclat, cos_gclat;
  double rlon_rad;     // RLON: Earth-relative longitude (east positive)
  double psie_rad;     // PSIE: Earth-relative heading, (-pi, pi], from north
  double gamma_rad;    // GAMMA: flight-path angle
  double ccl1, ccd1;   // total CL, CD including viscous increments (002061, 002063)
  double cy_side;      // GCYB*CYB*BETDG: side-force coefficient (002100)
  double qso_fps2;     // QSO = q*S/mass (001703)
};

struct Outputs {
  double alphac_deg;   // ALPHAC: angle-of-attack command
  double phicm_deg;    // PHICM: roll command
  double rollc_rad;    // ROLLC
  int islect;          // phase (0 while in the constant-attitude phase)
  double drag_fps2;    // DRAG
  double drefp_fps2;   // DREFP
  double rdtref_fps;   // RDTREF
  double aldref;       // ALDREF
  double lod1;         // LOD1: commanded vertical L/D
  double xlod;         // XLOD
  double xlfac_fps2;   // XLFAC: total aerodynamic acceleration
  double trange_nmi;   // TRANGE
  double arc_ft;       // ARC: alignment-circle arc
  double delaz_rad;    // DELAZ: azimuth error
  double psiet_rad;    // PSIET: heading to the tangency point
  double yb_rad;       // YB
  double hs_ft;        // HS
  double t2_fps2;      // T2: constant drag that reaches the target
  double c16, c17;     // controller gains used this pass, s^2/ft, s/ft
  Lights lights;
};

// The reset section (000575-000610): ISLECT=ISLECIC, ISTRT=NSTRT, ISTART=IFT=
// IDFG2=IDFG3=ISTP=0, BA1=0, VBB=20500, YB=17.5 deg. Everything else the listing
// leaves from program load (zero) -- the state of the first run after loading.
void reset(const Constants& k, State& s, int islecic, int nstrt);

// One guidance pass, 002100-003646.
void step(const Constants& k, State& s, const Inputs& in, Outputs& out);

// 002065-002072: with function switch 1 (LDISI(33)) on, guidance runs only on a
// pass with INT <= 1 whose time satisfies AMOD(T+.0025,GUIDDT)-.005 <= 0.
bool sample_due(const Constants& k, double t_s, double guiddt_s, int int_pass);

// UNVEC: v / |v|, with |v| floored at 1e-5 as the listing does (a zero vector
// gives a zero vector, not NaN).
void unvec(const double v[3], double u[3]);

// Convenience owner of constants and state (tests, tools).
class EntryGuidance {
 public:
  explicit EntryGuidance(const Constants& k) : k_(k) { reset(0, 0); }
  void reset(int islecic, int nstrt) { guidance::reset(k_, s_, islecic, nstrt); }
  const Outputs& step(const Inputs& in) {
    guidance::step(k_, s_, in, out_);
    return out_;
  }
  const Constants& constants() const { return k_; }
  State& state() { return s_; }
  const Outputs& outputs() const { return out_; }

 private:
  Constants k_;
  State s_{};
  Outputs out_{};
};

}  // namespace arfds::guidance
