-- Expected metrics of regression case eom_100hz (scenarios/regression/eom_100hz.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["interface.delanud_deg"] = -0.819837866819327,
  ["interface.h_ft"] = 67348.56728077622,
  ["interface.range_nmi"] = 24.42570439112135,
  ["interface.t_s"] = 1878.2967889844967,
  ["peak.abs_beta_deg"] = 0.8695139035435543,
  ["peak.qbar_psf"] = 226.50555335299472,
  ["peak.shr_btu_ft2_s"] = 90.3527639766681,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 351.43,
  ["phase.t_change.2"] = 991.85,
  ["phase.t_change.3"] = 1123.7,
  ["phase.t_change.4"] = 1495.43,
  ["rcs_fuel_lb"] = 495.37190082645515,
  ["saturation.any_s"] = 10.639999999999818,
  ["saturation.left_elevon_s"] = 8.879999999999855,
  ["saturation.right_elevon_s"] = 9.039999999999852,
  ["saturation.rudder_s"] = 1.280000000000001,
  ["stop_reason"] = "interface",
}
