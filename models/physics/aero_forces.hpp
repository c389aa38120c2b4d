// Total coefficients, body forces and moments, accelerations and hinge moments:
// appendix C "Total Lift and Drag Coefficients", "External Force Equations" and
// "Moment Equations", as coded at listing 001727-001731, 002061-002063 and
// 005424-005672 (hinge moments 005071, 005275-005302).
//
// Every stability and control parameter has its gain (TABLE(39..72) GC* names,
// listing 000473-000540, default 1). Pure function of its inputs: no state, no
// allocation.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "models/physics/aero_coefficients.hpp"

namespace arfds {

// The listing's gain names, in TABLE order (39..72, equivalence at 000003).
enum class AeroGain : std::uint8_t {
  GCLP, GCLR, GCLB, GCLDA, GCLDR, GCM, GCMQ, GCME, GCNB, GCNP, GCNR, GCNDR,
  GCNDA, GCL, GCD, GCLE, GCDE, GCYB, GCYDR, GCYDA, GCLBF, GCDBF, GCMBF, GCHBF,
  GCLSB, GCDSB, GCMSB, GCYBSB, GCNBSB, GCLBSB, GCHSB, GCHE, GCHR, GCHB,
  kCount
};
inline constexpr std::size_t kAeroGainCount = static_cast<std::size_t>(AeroGain::kCount);
inline constexpr std::array<std::string_view, kAeroGainCount> kAeroGainNames = {
    "GCLP", "GCLR", "GCLB",  "GCLDA",  "GCLDR",  "GCM",    "GCMQ", "GCME", "GCNB",
    "GCNP", "GCNR", "GCNDR", "GCNDA",  "GCL",    "GCD",    "GCLE", "GCDE", "GCYB",
    "GCYDR", "GCYDA", "GCLBF", "GCDBF", "GCMBF", "GCHBF", "GCLSB", "GCDSB", "GCMSB",
    "GCYBSB", "GCNBSB", "GCLBSB", "GCHSB", "GCHE", "GCHR", "GCHB"};

struct AeroGains {
  std::array<double, kAeroGainCount> g;
  AeroGains() { g.fill(1.0); }
  double& operator[](AeroGain k) { return g[static_cast<std::size_t>(k)]; }
  double operator[](AeroGain k) const { return g[static_cast<std::size_t>(k)]; }
};

// Per-run constants (TABLE(1..14) of the listing, vehicle.yaml defaults).
struct AeroForceConstants {
  double s_ft2 = 2690.0;
  double chord_ft = 39.5666667;
  double span_ft = 78.056666667;
  double mass_slug = 182986.0 / 32.174;
  double g0_ftps2 = 32.174;
  // c.g. relative to the moment reference point, body axes (x fwd, y right, z down).
  double xoff_ft = 0.0, yoff_ft = 0.0, zoff_ft = 0.0;
  double elevon_hinge_ref_ft2in = 19047.0;
  double rudder_hinge_ref_ft2in = 7331.0;
};

struct AeroForceInputs {
  double qbar_psf = 0.0;
  double v_fps = 0.0;        // air-relative speed V
  // SINALP, COSALP of the angle of attack (001572-001574: computed once per pass, used by
  // the viscous interaction and here).
  double sin_alpha = 0.0, cos_alpha = 1.0;
  double beta_rad = 0.0;
  double p_radps = 0.0, q_radps = 0.0, r_radps = 0.0;  // body rates (the listing's P, Q, R)
  double delta_a_deg = 0.0;  // DELA = (DELEL-DELER)/2 (003765)
  double delta_r_deg = 0.0;  // DELR, trailing edge left positive
  double clv = 0.0, cdv = 0.0, cmv = 0.0;  // viscous increments (viscous_interaction.hpp)
  double emx_ftlbf = 0.0, emy_ftlbf = 0.0, emz_ftlbf = 0.0;  // RCS moments (rcs_interference.hpp)
};

struct AeroForceOutputs {
  double cl1 = 0.0, cd1 = 0.0;  // CCL1, CCD1: basic + viscous (002061-002063; guidance uses these)
  double clt = 0.0, cdt = 0.0;  // CCL, CCD totals with control increments (005424-005433)
  double cy = 0.0;              // side-force coefficient
  double cl_roll = 0.0, cm = 0.0, cn = 0.0;  // moment coefficients about the reference point
  double ax_ftps2 = 0.0, ay_ftps2 = 0.0, az_ftps2 = 0.0;  // body-axis aero accelerations
  double accel_g = 0.0;         // ACCEL (005474)
  double fx_lbf = 0.0, fy_lbf = 0.0, fz_lbf = 0.0;
  double l_ftlbf = 0.0, m_ftlbf = 0.0, n_ftlbf = 0.0;  // about the c.g., RCS included
  double hmer_inlbf = 0.0, hmel_inlbf = 0.0, hmr_inlbf = 0.0;  // hinge moments
  double chsb_scaled = 0.0, chbf_scaled = 0.0;  // GCHSB*CHSB, GCHBF*CHBF (no listing equation)
};

void aero_forces_moments(const AeroCoefficients& c, const AeroGains& g,
                         const AeroForceConstants& k, const AeroForceInputs& in,
                         AeroForceOutputs& out);

}  // namespace arfds
