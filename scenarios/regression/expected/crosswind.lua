-- Expected metrics of regression case crosswind (scenarios/regression/crosswind.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["interface.delanud_deg"] = -0.8142600078118397,
  ["interface.h_ft"] = 67262.29536675815,
  ["interface.range_nmi"] = 24.33998400003665,
  ["interface.t_s"] = 1875.553688149786,
  ["peak.abs_beta_deg"] = 0.9043419377903557,
  ["peak.qbar_psf"] = 227.67714785209736,
  ["peak.shr_btu_ft2_s"] = 90.79136667025766,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 350.96,
  ["phase.t_change.2"] = 991.72,
  ["phase.t_change.3"] = 1121.48,
  ["phase.t_change.4"] = 1495.44,
  ["rcs_fuel_lb"] = 486.9421487603397,
  ["saturation.any_s"] = 12.519999999999909,
  ["saturation.left_elevon_s"] = 10.319999999999956,
  ["saturation.right_elevon_s"] = 10.919999999999943,
  ["saturation.rudder_s"] = 1.4400000000000006,
  ["stop_reason"] = "interface",
}
