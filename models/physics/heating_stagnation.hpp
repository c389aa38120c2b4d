// Stagnation-point heating rate and total enthalpy as the viscous-interaction
// model uses them (listing 001737-001743; appendix C "Viscous Equations").
#pragma once

#include <cmath>

namespace arfds {

// 001743 SHR=17700.*SQRT(RHO)*(V*.0001)**3.07, Btu/ft^2-s; rho in slug/ft^3,
// V in ft/s. (Appendix C prints the SI form with a garbled constant; the
// listing's English-unit form is used.)
inline double stagnation_heating_btu_ft2s(double rho_slugft3, double v_fps) {
  return 17700.0 * std::sqrt(rho_slugft3) * std::pow(v_fps * 1.0e-4, 3.07);
}

// 001737 HO=.24*TAMB +VS/50063., Btu/lbm: c_p T + V^2/2 with c_p = 0.24 Btu/lbm-R
// and 50063 = 2 * 778.16 ft-lbf/Btu * 32.174 lbm/slug.
inline double total_enthalpy_btu_lbm(double t_amb_degR, double v_fps) {
  return 0.24 * t_amb_degR + v_fps * v_fps / 50063.0;
}

}  // namespace arfds
