-- Expected metrics of regression case guiddt (scenarios/regression/guiddt.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["interface.delanud_deg"] = -0.9087069153254735,
  ["interface.h_ft"] = 67361.41451603507,
  ["interface.range_nmi"] = 24.42950439642676,
  ["interface.t_s"] = 1878.037954135665,
  ["peak.abs_beta_deg"] = 0.8695363151255884,
  ["peak.qbar_psf"] = 227.02925842957072,
  ["peak.shr_btu_ft2_s"] = 90.4959292373554,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 351.44,
  ["phase.t_change.2"] = 991.64,
  ["phase.t_change.3"] = 1133.64,
  ["phase.t_change.4"] = 1495.72,
  ["rcs_fuel_lb"] = 480.3719008264582,
  ["saturation.any_s"] = 11.55999999999993,
  ["saturation.left_elevon_s"] = 9.759999999999968,
  ["saturation.right_elevon_s"] = 9.919999999999964,
  ["saturation.rudder_s"] = 1.2800000000000005,
  ["stop_reason"] = "interface",
}
