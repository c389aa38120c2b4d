-- Expected metrics of regression case aero_first_pass (scenarios/regression/aero_first_pass.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["interface.delanud_deg"] = -0.9082715137710219,
  ["interface.h_ft"] = 67357.83432274894,
  ["interface.range_nmi"] = 24.426748678924184,
  ["interface.t_s"] = 1877.672103864172,
  ["peak.abs_beta_deg"] = 0.9230291177190502,
  ["peak.qbar_psf"] = 227.1408944537069,
  ["peak.shr_btu_ft2_s"] = 90.39076426381652,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 351.40000000000003,
  ["phase.t_change.2"] = 991.88,
  ["phase.t_change.3"] = 1128.08,
  ["phase.t_change.4"] = 1495.88,
  ["rcs_fuel_lb"] = 483.47107438017537,
  ["saturation.any_s"] = 11.799999999999924,
  ["saturation.left_elevon_s"] = 9.879999999999965,
  ["saturation.right_elevon_s"] = 10.239999999999958,
  ["saturation.rudder_s"] = 1.3200000000000005,
  ["stop_reason"] = "interface",
}
