// Entry guidance constants (TM X-3496 appendix A, table AI, and every number the
// guidance code 002100-003646 uses), loaded from models/orbiter/data/guidance.yaml,
// plus the runway frame derived from them at load (listing 000241-000407).
//
// Names follow the listing; the unit of each member is beside it.
#pragma once

#include <string>

namespace arfds::guidance {

struct Constants {
  // ---- table AI / DATA 000007, 000241-000267 ----
  double gs;        // GS, ft/s^2
  double cnmfs;     // CNMFS, nmi/ft
  double atk;       // ATK, nmi
  double gstart;    // GSTART, g
  double rpt;       // RPT, nmi
  double vsat;      // VSAT, ft/s
  double vq;        // VQ, ft/s
  double almn1;     // ALMN1, -
  double alfm;      // ALFM, ft/s^2
  double rpt1;      // RPT1, nmi
  double raz;       // RAZ, rad
  double rte;       // RTE, ft
  double dbar;      // DBAR, ft
  double rturn;     // RTURN, ft
  double almn2;     // ALMN2, -
  double eef4;      // EEF4, ft^2/s^2
  double df;        // DF, ft/s^2
  double gclatt_deg;  // GCLATT, deg (geocentric)
  double rlont_deg;   // RLONT, deg
  double pi;          // PI, - (000241)
  // ---- reset section 000575-000610 ----
  double vbb_reset;   // ft/s
  double yb_reset;    // rad
  double ba1_reset;   // deg
  // ---- sampling 002072 ----
  double sample_offset_s, sample_window_s;
  // ---- 002113 ----
  double xlod_min;  // -
  // ---- scale height 002126-002151 ----
  double hs_v_low, hs_v_high;    // ft/s
  double hs_low_a, hs_low_b;     // ft, s
  double hs_high_a, hs_high_b;   // ft, s
  double hs_min, hs_mid;         // ft
  // ---- targeting ----
  double tap_min;  // ft
  // ---- lateral 002365-002421 ----
  double yb_freeze, yb_a, yb_b, yb_max, yb_min;  // rad, rad, rad/(ft/s), rad, rad
  double lmn_margin;  // rad
  double v_lmn_low;   // ft/s
  double almn_low;    // -
  // ---- gains 002423-002462 ----
  double c17_a, c17_b;                 // s/ft, s^3/ft^2
  double drag_high, drag_mid, drag_low;  // ft/s^2
  double c16_high;                     // s^2/ft
  double c16_mid_a, c16_mid_b;         // s^2/ft, s^4/ft^2
  double c16_low_a, c16_low_b;
  double c16_min_a, c16_min_b;
  double c17_min_a, c17_min_b;         // s/ft, s^3/ft^2
  double c17_floor;                    // s/ft
  // ---- C4, C5 schedule 002464-002527 ----
  static constexpr int kRdotSegments = 6;
  double rdot_v_break[kRdotSegments - 1];  // ft/s, descending
  double c4[kRdotSegments];                // ft/s
  double c5[kRdotSegments];                // -
  // ---- phases ----
  double v_eq_glide, v_transition;  // ft/s
  double drag_margin;               // ft/s^2
  // ---- equilibrium glide ----
  double lod_eq;                    // -
  double ba_start, dbb, ba_dbb_switch, bad_min, bad_max;  // deg
  // ---- heat rate ----
  double ak_factor;   // -
  double c23_scale;   // ft/s
  double c22_factor;  // ft/s
  // ---- blending ----
  double blend_dv;    // ft/s
  double blend_rate;  // s/ft
  // ---- transition ----
  double drefp_band, drefp_floor, secant_step;  // ft/s^2
  double dlim_g;       // -
  double v_gain;       // ft/s
  double c16_factor, c17_factor;  // -
  // ---- controller ----
  double oblate_k;  // 1/ft^2
  // ---- commands ----
  double v_alpha_high;  // ft/s
  double alpha_high;    // deg
  double v_alpha_mid;   // ft/s
  double alpha_mid_a, alpha_mid_b;  // deg, deg/(ft/s)
  double v_roll_limit;  // ft/s
  double roll_limit;    // rad
  double v_alpha_low;   // ft/s
  double alpha_quad_a, alpha_quad_b, alpha_quad_c;  // deg, deg/(ft/s), deg/(ft/s)^2
  double alpha_low_a, alpha_low_b;  // deg, deg/(ft/s)

  // ---- derived at load (000241-000407); see derive() ----
  double dtr, rtd, hpi, tpi;  // rad/deg, deg/rad, rad, rad
  double vsats;               // VSATS = VSAT^2, ft^2/s^2
  double rlont, gclatt;       // rad
  double rec[3][3];   // Earth-fixed -> runway axes (x along RAZ, y right, z down at target)
  double rec1[3][3];  // REC^-1
};

// Fill the derived members from the loaded ones (000241-000407). Called by the
// loader; call it again after changing a loaded member by hand.
void derive(Constants& k);

// Load and check guidance.yaml; throws LoadError (file:line:column) on a
// missing key, a wrong unit or a value that is not a number.
Constants load_constants(const std::string& file);

}  // namespace arfds::guidance
