// U.S. Standard Atmosphere, 1962 (the report's atmosphere, listing subroutine ATMOS3),
// from -5 km to 700 km geometric altitude. SI internally; an English-units wrapper gives
// the quantities in the units the listing uses after its ATMOS3 call (001655-001667).
//
// Two evaluations are provided:
//  * us1962()        -- the defining equations, evaluated exactly (geopotential altitude
//                       H = r0*Z/(r0+Z), g = g0*(r0/(r0+Z))^2, closed-form hydrostatic
//                       integration in every layer, including the g(Z) variation above 90 km).
//                       This is the default used by the blocks; it meets the published table
//                       to the README's tolerances (docs/verification.md, "Physics").
//  * us1962_atmos3() -- ATMOS3 as printed: polynomial H(Z) and g(Z), and above 90 km the
//                       hydrostatic integral with the mean of local and base-level gravity.
//                       Kept for comparison with the 1977 program.
// Both share the listing's conventions above 90 km: molecular weight from ATMOS3's two
// polynomials in Z (the 1962 M(Z) table is not available), kinetic T = TM*M/M0, and speed
// of sound and viscosity held at their 90 km values (ATMOS3 000244-000245: the 1962
// standard does not define them above 90 km). Outside [-5 km, 700 km] both return ATMOS3's
// "out of range" answer (000312): zero pressure, density, temperature and gravity, speed of
// sound and viscosity still at the 90 km values.
#pragma once

namespace arfds::physics {

struct AtmosphereSI {
  double temperature_K = 0;           // kinetic temperature T
  double molecular_temperature_K = 0; // TM (= T below 90 km)
  double pressure_Pa = 0;
  double density_kg_m3 = 0;
  double speed_of_sound_m_s = 0;
  double gravity_m_s2 = 0;
  double molecular_weight = 0;        // kg/kmol
  double viscosity_kg_m_s = 0;        // dynamic viscosity
};

// The listing's English units (001661-001667): degR, lbf/ft^2, slug/ft^3, ft/s, ft/s^2,
// slug/(ft s).
struct AtmosphereEnglish {
  double temperature_R = 0;
  double pressure_lbf_ft2 = 0;
  double density_slug_ft3 = 0;
  double speed_of_sound_ft_s = 0;
  double gravity_ft_s2 = 0;
  double molecular_weight = 0;
  double viscosity_slug_ft_s = 0;
};

// Dispersion hooks. The density scale multiplies density only; the temperature offset
// is added to the kinetic (and molecular-scale) temperature and so moves speed of sound
// and viscosity, but leaves pressure and density as the standard gives them (each
// dispersion acts on its own quantity, as in a Monte Carlo study of the report's kind).
struct AtmosphereDispersion {
  double density_scale = 1.0;
  double temperature_offset_K = 0.0;
};

// 1962 constants (README of the reference table; the 1962 report's values).
namespace us1962_const {
inline constexpr double r0_m = 6356766.0;       // Earth radius for geopotential altitude
inline constexpr double g0_m_s2 = 9.80665;
inline constexpr double M0 = 28.9644;           // kg/kmol, sea-level molecular weight
inline constexpr double Rstar = 8314.32;        // J/(kmol K)
inline constexpr double gamma = 1.4;
inline constexpr double p0_Pa = 101325.0;
inline constexpr double T0_K = 288.15;
inline constexpr double z_min_m = -5000.0;
inline constexpr double z_max_m = 700000.0;
inline constexpr double z_90_m = 90000.0;
}  // namespace us1962_const

AtmosphereSI us1962(double z_geometric_m);
// z_max_m: the listing's ZMAX argument (HAMAX = 500 000 ft at 000563); above it ATMOS3
// answers "out of range".
AtmosphereSI us1962_atmos3(double z_geometric_m, double z_max_m = us1962_const::z_max_m);

AtmosphereSI apply_dispersion(AtmosphereSI a, const AtmosphereDispersion& d);
AtmosphereEnglish to_english(const AtmosphereSI& a);

// Convenience: altitude in ft in, English units out, exact equations, dispersions applied.
AtmosphereEnglish us1962_english(double altitude_ft, const AtmosphereDispersion& d = {});

}  // namespace arfds::physics
