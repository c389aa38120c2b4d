// U.S. Standard Atmosphere 1962: defining equations and the listing's ATMOS3.
#include "models/physics/atmosphere.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace arfds::physics {
namespace {

using namespace us1962_const;

// g0*M0/R*, per metre (ATMOS3's 3.41631947E-2) and M0/R* (3.48367635E-3).
constexpr double kGMR = g0_m_s2 * M0 / Rstar;
constexpr double kMR = M0 / Rstar;
// ATMOS3's reference values for its ratios (DUM1, the 1.225 kg/m^3 behind 2.84381743E-3,
// 340.294 m/s behind .589102444E-1, 1.7894e-5 kg/(m s) behind 8.14785279E-2).
constexpr double kRho0 = 1.2250;
constexpr double kSutherlandBeta = 1.458e-6;  // kg/(m s K^0.5)
constexpr double kSutherlandS = 110.4;        // K

// Layers below 90 km: TM linear in geopotential altitude H (m'). The first layer's lapse
// rate is extended below sea level to H = -5 km' (ATMOS3 HB(1) = -5000, TMB(1) = 320.65).
constexpr std::array<double, 9> kHb = {0.0, 11000.0, 20000.0, 32000.0, 47000.0,
                                       52000.0, 61000.0, 79000.0, 0.0 /* H(90 km), set below */};
constexpr std::array<double, 9> kTMh = {288.15, 216.65, 216.65, 228.65, 270.65,
                                        270.65, 252.65, 180.65, 180.65};
// Layers 90-700 km: TM linear in geometric altitude Z (m).
constexpr std::array<double, 14> kZb = {90e3,  100e3, 110e3, 120e3, 150e3, 160e3, 170e3,
                                        190e3, 230e3, 300e3, 400e3, 500e3, 600e3, 700e3};
constexpr std::array<double, 14> kTMz = {180.65,  210.65,  260.65,  360.65,  960.65,
                                         1110.65, 1210.65, 1350.65, 1550.65, 1830.65,
                                         2160.65, 2420.65, 2590.65, 2700.65};

double geopotential_m(double z) { return r0_m * z / (r0_m + z); }
double gravity_exact(double z) {
  const double k = r0_m / (r0_m + z);
  return g0_m_s2 * k * k;
}

// Pressure ratio across part of a layer below 90 km (power law or exponential).
double ln_p_ratio_h(double tm_base, double lapse, double dh) {
  if (lapse == 0.0) return -kGMR * dh / tm_base;
  return -kGMR / lapse * std::log((tm_base + lapse * dh) / tm_base);
}

// Antiderivative of g0*r0^2 / ((r0+Z)^2 * TM(Z)) with TM = tm_base + lapse*(Z - z_base),
// written in a = r0 + Z: TM = c + lapse*a with c = tm_base - lapse*(z_base + r0).
double gravity_integral(double tm_base, double lapse, double z_base, double z) {
  const double a = r0_m + z;
  const double k = g0_m_s2 * r0_m * r0_m;
  if (lapse == 0.0) return -k / (tm_base * a);
  const double c = tm_base - lapse * (z_base + r0_m);
  return k * (lapse / (c * c) * std::log((c + lapse * a) / a) - 1.0 / (c * a));
}
double ln_p_ratio_z(double tm_base, double lapse, double z_base, double z) {
  return -kMR * (gravity_integral(tm_base, lapse, z_base, z) -
                 gravity_integral(tm_base, lapse, z_base, z_base));
}

// Base-level ln(p) for every layer, chained up from sea level once; with each layer's
// lapse rate and the gravity integral at its base, which us1962() would otherwise
// recompute (the same expressions, so the same values) on every call.
struct Bases {
  std::array<double, 9> hb{};
  std::array<double, 9> ln_p_h{};
  std::array<double, 14> ln_p_z{};
  std::array<double, 8> lapse_h{};    // layer i: hb[i] .. hb[i+1]
  std::array<double, 13> lapse_z{};   // layer i: kZb[i] .. kZb[i+1]
  std::array<double, 13> gi_base_z{}; // gravity_integral at kZb[i]
  Bases() {
    hb = kHb;
    hb[8] = geopotential_m(z_90_m);
    ln_p_h[0] = std::log(p0_Pa);
    for (std::size_t i = 1; i < hb.size(); ++i) {
      const double lapse = (kTMh[i] - kTMh[i - 1]) / (hb[i] - hb[i - 1]);
      lapse_h[i - 1] = lapse;
      ln_p_h[i] = ln_p_h[i - 1] + ln_p_ratio_h(kTMh[i - 1], lapse, hb[i] - hb[i - 1]);
    }
    ln_p_z[0] = ln_p_h[8];  // the 79 km'-90 km layer is isothermal at 180.65 K
    for (std::size_t i = 1; i < kZb.size(); ++i) {
      const double lapse = (kTMz[i] - kTMz[i - 1]) / (kZb[i] - kZb[i - 1]);
      lapse_z[i - 1] = lapse;
      gi_base_z[i - 1] = gravity_integral(kTMz[i - 1], lapse, kZb[i - 1], kZb[i - 1]);
      ln_p_z[i] = ln_p_z[i - 1] + ln_p_ratio_z(kTMz[i - 1], lapse, kZb[i - 1], kZb[i]);
    }
  }
};
const Bases& bases() {
  static const Bases b;
  return b;
}

// ATMOS3 000253-000305: molecular weight above 90 km, Z in km. The scan prints the first
// leading coefficient as "1.10923927E-13" and the second as "1.-21764045E-18"; both "1"s
// are misread parentheses: with .10923927E-13 the polynomial gives 28.962 at 90 km and the
// 1962 base values 28.88/28.56/28.07/26.92/26.66 at 100-160 km (with 1.109... it gives 459
// at 90 km), and ".4509 / 16184E-8" is .45096184E-8 split over a continuation line.
double molecular_weight_above_90km(double z_km) {
  if (z_km < 169.5) {
    return ((((((((.10923927E-13 * z_km - .11006185E-10) * z_km + .49584323E-8) * z_km -
                 .13071742E-5) * z_km + .22007775E-3) * z_km - .24083631E-1) * z_km +
              .16586041E1) * z_km - .65156805E2) * z_km + 1139.0647);
  }
  return (((((((-.21764045E-18 * z_km + .18921597E-14) * z_km - .43903233E-11) * z_km +
              .45096184E-8) * z_km - .23285059E-5) * z_km + .63311551E-3) * z_km -
           .11575533) * z_km + 36.084062);
}

double speed_of_sound(double tm) { return std::sqrt(gamma * Rstar / M0 * tm); }
double viscosity(double t) { return kSutherlandBeta * t * std::sqrt(t) / (t + kSutherlandS); }

// Values above 90 km for a and mu (ATMOS3 000244-000245, ratios .791785926 and .67974 of
// the sea-level values), i.e. their 90 km values: computed once, not on every call.
struct Above90km {
  double a_m_s, mu_kg_m_s;
};
const Above90km& above_90km() {
  static const Above90km v{speed_of_sound(180.65), viscosity(180.65)};
  return v;
}

AtmosphereSI out_of_range() {
  AtmosphereSI a;
  const Above90km& v = above_90km();
  a.speed_of_sound_m_s = v.a_m_s;
  a.viscosity_kg_m_s = v.mu_kg_m_s;
  return a;
}

// What both forms share at Z: TM, p and g as given, the molecular weight and kinetic
// temperature, and above 90 km a and mu (their 90 km values). The density, and a and mu up
// to 90 km, each form sets itself (ATMOS3 has its own fits), so nothing is computed twice.
void fill_common(AtmosphereSI& a, double z, double tm, double p, double g) {
  a.molecular_temperature_K = tm;
  a.pressure_Pa = p;
  a.gravity_m_s2 = g;
  if (z <= z_90_m) {
    a.molecular_weight = M0;
    a.temperature_K = tm;
  } else {
    const Above90km& v = above_90km();
    a.molecular_weight = molecular_weight_above_90km(z * 1e-3);
    a.temperature_K = tm * a.molecular_weight / M0;
    a.speed_of_sound_m_s = v.a_m_s;
    a.viscosity_kg_m_s = v.mu_kg_m_s;
  }
}

// The defining equations' atmosphere at Z: the common part, their density, and a and mu up
// to 90 km.
AtmosphereSI defined_atmosphere(double z, double tm, double p, double g) {
  AtmosphereSI a;
  fill_common(a, z, tm, p, g);
  a.density_kg_m3 = kMR * p / tm;
  if (z <= z_90_m) {
    a.speed_of_sound_m_s = speed_of_sound(tm);
    a.viscosity_kg_m_s = viscosity(tm);
  }
  return a;
}

}  // namespace

AtmosphereSI us1962(double z) {
  if (!(z >= z_min_m && z <= z_max_m)) return out_of_range();
  const Bases& b = bases();
  if (z <= z_90_m) {
    const double h = geopotential_m(z);
    std::size_t i = 0;
    while (i + 2 < b.hb.size() && h >= b.hb[i + 1]) ++i;
    const double lapse = b.lapse_h[i];
    const double dh = h - b.hb[i];
    const double tm = kTMh[i] + lapse * dh;
    return defined_atmosphere(z, tm, std::exp(b.ln_p_h[i] + ln_p_ratio_h(kTMh[i], lapse, dh)),
                              gravity_exact(z));
  }
  std::size_t i = 0;
  while (i + 2 < kZb.size() && z >= kZb[i + 1]) ++i;
  const double lapse = b.lapse_z[i];
  const double tm = kTMz[i] + lapse * (z - kZb[i]);
  // ln_p_ratio_z with the base-level integral from the table.
  const double ln_ratio = -kMR * (gravity_integral(kTMz[i], lapse, kZb[i], z) - b.gi_base_z[i]);
  return defined_atmosphere(z, tm, std::exp(b.ln_p_z[i] + ln_ratio), gravity_exact(z));
}

// ATMOS3 as printed (listing subroutine ATMOS3, addresses relative to the subroutine).
// Decisions on the scan: TMB lists 23 values for DIMENSION 24 -- the 180.65 K at ZB(1) =
// 90 km is missing (N = M+10 must index 180.65 for M = 1, and ALP(10) = ALP(11) = ln p(90
// km) says both levels have the same base); the statements between 000036 and 000064 are
// garbled -- read as: Z < -5 km -> out of range; Z >= 90 km -> the ZB branch (20); else the
// HB layer with HB(N) <= H < HB(N+1).
AtmosphereSI us1962_atmos3(double z, double zmax_m) {
  static constexpr std::array<double, 10> hb = {-5000.0, 0.0,     11000.0, 20000.0, 32000.0,
                                                47000.0, 52000.0, 61000.0, 79000.0, 88743.0};
  static constexpr std::array<double, 24> tmb = {
      320.65, 288.15, 216.65, 216.65, 228.65, 270.65,  270.65,  252.65,
      180.65, 180.65, 180.65, 210.65, 260.65, 360.65,  960.65,  1110.65,
      1210.65, 1350.65, 1550.65, 1830.65, 2160.65, 2420.65, 2590.65, 2700.65};
  static constexpr std::array<double, 24> alp = {
      12.087778,  11.526088,  10.027120,  8.6079235,  6.7662077,  4.7086738,
      4.0775458,  2.9019653,  .37006732E-1, -1.8055744, -1.8055744, -3.5040610,
      -4.9124564, -5.9828218, -7.5886378, -7.9035491, -8.1833670, -8.6884559,
      -9.5726883, -10.879634, -12.421644, -13.724116, -14.879663, -15.942630};
  static constexpr std::array<double, 14> gb = {9.535, 9.505, 9.476, 9.447, 9.360,
                                                9.331, 9.302, 9.246, 9.134, 8.942,
                                                8.679, 8.428, 8.187, 7.956};
  if (z > zmax_m || z < z_min_m || z > z_max_m) return out_of_range();
  // 000012: gravity, 000025: geopotential altitude, both as polynomials in Z.
  const double g =
      (((((-5.5905936E-33) * z + 2.972462E-26) * z - 1.5167771E-19) * z + 7.2539455E-13) * z -
       3.0854195E-6) * z + 9.80665;
  const double hgp = ((((((-9.5013649E-35 * z) + 6.0621354E-28) * z - 3.8667054E-21) * z +
                        2.4656553E-14) * z - 1.5731262E-7) * z + 1.0) * z;
  AtmosphereSI a;
  double tm = 0.0, alpp = 0.0;
  if (z < 90000.0) {
    std::size_t n = 0;  // zero-based N-1
    while (n + 2 < hb.size() && hgp >= hb[n + 1]) ++n;
    const double al = (tmb[n + 1] - tmb[n]) / (hb[n + 1] - hb[n]);
    tm = tmb[n] + al * (hgp - hb[n]);
    alpp = (al != 0.0) ? alp[n] - 3.41631947E-2 * std::log(tm / tmb[n]) / al
                       : alp[n] - 3.41631947E-2 * (hgp - hb[n]) / tmb[n];
  } else {
    std::size_t m = 0;  // zero-based M-1
    while (m + 2 < kZb.size() && z >= kZb[m + 1]) ++m;
    const std::size_t n = m + 10;
    const double al = (tmb[n + 1] - tmb[n]) / (kZb[m + 1] - kZb[m]);
    const double gg = 0.5 * (g + gb[m]);
    tm = tmb[n] + al * (z - kZb[m]);
    alpp = (al != 0.0)
               ? alp[n] - 3.48367635E-3 * gg * std::log((z - kZb[m] + tmb[n] / al) * al / tmb[n]) / al
               : alp[n] - 3.48367635E-3 * gg * (z - kZb[m]) / tmb[n];
  }
  const double p = std::exp(alpp);
  fill_common(a, z, tm, p, g);
  // ATMOS3's own constant (2.84381743E-3 = M0/R*/1.225) and sound-speed/viscosity fits.
  a.density_kg_m3 = 2.84381743E-3 * p / tm * kRho0;
  if (z <= z_90_m) {
    a.speed_of_sound_m_s = .589102444E-1 * std::sqrt(tm) * 340.294;
    a.viscosity_kg_m_s = 8.14785279E-2 * a.temperature_K * std::sqrt(a.temperature_K) /
                         (a.temperature_K + 110.4) * 1.7894e-5;
  }
  return a;
}

AtmosphereSI apply_dispersion(AtmosphereSI a, const AtmosphereDispersion& d) {
  a.density_kg_m3 *= d.density_scale;
  if (d.temperature_offset_K != 0.0 && a.temperature_K > 0.0) {
    a.temperature_K += d.temperature_offset_K;
    a.molecular_temperature_K += d.temperature_offset_K;
    if (a.molecular_weight == us1962_const::M0) {  // a and mu are defined (Z <= 90 km)
      a.speed_of_sound_m_s = speed_of_sound(a.molecular_temperature_K);
      a.viscosity_kg_m_s = viscosity(a.temperature_K);
    }
  }
  return a;
}

AtmosphereEnglish to_english(const AtmosphereSI& a) {
  constexpr double ft = 0.3048;
  constexpr double slug_kg = 14.593902937206364;
  constexpr double lbf_N = 4.4482216152605;
  AtmosphereEnglish e;
  // The listing's TAMB = 518.67*T/288.16 (001661 with ATMOS3's DUM2 = 288.16) is 3.5e-5
  // low; the exact 1.8 degR/K is used here.
  e.temperature_R = 1.8 * a.temperature_K;
  e.pressure_lbf_ft2 = a.pressure_Pa * ft * ft / lbf_N;
  e.density_slug_ft3 = a.density_kg_m3 * ft * ft * ft / slug_kg;
  e.speed_of_sound_ft_s = a.speed_of_sound_m_s / ft;
  e.gravity_ft_s2 = a.gravity_m_s2 / ft;
  e.molecular_weight = a.molecular_weight;
  e.viscosity_slug_ft_s = a.viscosity_kg_m_s * ft / slug_kg;
  return e;
}

AtmosphereEnglish us1962_english(double altitude_ft, const AtmosphereDispersion& d) {
  return to_english(apply_dispersion(us1962(altitude_ft * 0.3048), d));
}

}  // namespace arfds::physics
