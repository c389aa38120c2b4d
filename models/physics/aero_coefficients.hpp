// Identifiers of the aerodynamic data-base functions and of the flight variables
// they depend on, resolved once at load so the per-step path indexes arrays.
//
// Coefficient order is the listing's COMMON/FUNCNAM (000003). Its 25th name reads
// "CHQ" in the scan, but the cross-reference map puts CMQ (used at 005622) at that
// common offset (C07 +30 octal, between CHB +27 and CNR +31) and lists no CHQ: the
// scan garbled CMQ. The aero folder also ships a CHQ table (hinge-moment damping
// estimate); no listing equation uses it, so it is kept last as an extra.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace arfds {

enum class AeroCoef : std::uint8_t {
  CL, CD, CM, CYB, CNB, CLB, CYDR, CLDR, CNDR, CLE, CDE, CME,
  CYDA, CLDA, CNDA, CLSB, CDSB, CMSB, CYBSB, CNBSB, CLBSB, CHSB, CHR, CHB, CMQ,
  CNR, CLR, CNP, CLP, CLBF, CDBF, CMBF, CHBF, CHER, CHEL, CHQ,
  kCount
};
inline constexpr std::size_t kAeroCoefCount = static_cast<std::size_t>(AeroCoef::kCount);

inline constexpr std::array<std::string_view, kAeroCoefCount> kAeroCoefNames = {
    "CL",   "CD",   "CM",   "CYB",  "CNB",   "CLB",   "CYDR",  "CLDR", "CNDR",
    "CLE",  "CDE",  "CME",  "CYDA", "CLDA",  "CNDA",  "CLSB",  "CDSB", "CMSB",
    "CYBSB", "CNBSB", "CLBSB", "CHSB", "CHR", "CHB",  "CMQ",   "CNR",  "CLR",
    "CNP",  "CLP",  "CLBF", "CDBF", "CMBF",  "CHBF",  "CHER",  "CHEL", "CHQ"};

inline std::optional<AeroCoef> aero_coef_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kAeroCoefCount; ++i)
    if (kAeroCoefNames[i] == name) return static_cast<AeroCoef>(i);
  return std::nullopt;
}

// DATAFUN's independent variables (COMMON/DRIVER/ALPDG,MACH,DELSB,DELE,DELBF,DELEL,DELER).
enum class FlightVar : std::uint8_t { Mach, AlphaDeg, DeDeg, DsbDeg, DbfDeg, DelDeg, DerDeg, kCount };
inline constexpr std::size_t kFlightVarCount = static_cast<std::size_t>(FlightVar::kCount);
inline constexpr std::array<std::string_view, kFlightVarCount> kFlightVarNames = {
    "mach", "alpha_deg", "de_deg", "dsb_deg", "dbf_deg", "del_deg", "der_deg"};

inline std::optional<FlightVar> flight_var_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kFlightVarCount; ++i)
    if (kFlightVarNames[i] == name) return static_cast<FlightVar>(i);
  return std::nullopt;
}

// One flight condition: values indexed by FlightVar.
struct FlightCondition {
  std::array<double, kFlightVarCount> v{};
  double& operator[](FlightVar f) { return v[static_cast<std::size_t>(f)]; }
  double operator[](FlightVar f) const { return v[static_cast<std::size_t>(f)]; }
};

// Every data-base function evaluated at one flight condition.
struct AeroCoefficients {
  std::array<double, kAeroCoefCount> v{};
  double& operator[](AeroCoef c) { return v[static_cast<std::size_t>(c)]; }
  double operator[](AeroCoef c) const { return v[static_cast<std::size_t>(c)]; }
};

}  // namespace arfds
