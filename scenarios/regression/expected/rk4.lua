-- Expected metrics of regression case rk4 (scenarios/regression/rk4.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["interface.delanud_deg"] = -1.0091950591441359,
  ["interface.h_ft"] = 67353.7064921186,
  ["interface.range_nmi"] = 24.42646266799017,
  ["interface.t_s"] = 1877.9194980354534,
  ["peak.abs_beta_deg"] = 0.9542428888574362,
  ["peak.qbar_psf"] = 227.1618756424884,
  ["peak.shr_btu_ft2_s"] = 90.16375854274254,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 351.44,
  ["phase.t_change.2"] = 991.64,
  ["phase.t_change.3"] = 1124.08,
  ["phase.t_change.4"] = 1496.08,
  ["rcs_fuel_lb"] = 485.33057851240613,
  ["saturation.any_s"] = 12.43999999999991,
  ["saturation.left_elevon_s"] = 10.799999999999946,
  ["saturation.right_elevon_s"] = 10.799999999999946,
  ["saturation.rudder_s"] = 1.2400000000000004,
  ["stop_reason"] = "interface",
}
