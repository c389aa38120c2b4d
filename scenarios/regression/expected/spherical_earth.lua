-- Expected metrics of regression case spherical_earth (scenarios/regression/spherical_earth.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["interface.delanud_deg"] = -0.8112589103891673,
  ["interface.h_ft"] = 66707.94106260125,
  ["interface.range_nmi"] = 24.030085844039313,
  ["interface.t_s"] = 1884.3140703411739,
  ["peak.abs_beta_deg"] = 1.1050956232629536,
  ["peak.qbar_psf"] = 240.42753795522043,
  ["peak.shr_btu_ft2_s"] = 85.21514674862422,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 290.76,
  ["phase.t_change.2"] = 989.6800000000001,
  ["phase.t_change.3"] = 1142.3600000000001,
  ["phase.t_change.4"] = 1512.68,
  ["rcs_fuel_lb"] = 473.67768595041713,
  ["saturation.any_s"] = 12.399999999999912,
  ["saturation.left_elevon_s"] = 10.839999999999945,
  ["saturation.right_elevon_s"] = 10.879999999999944,
  ["saturation.rudder_s"] = 1.2800000000000005,
  ["stop_reason"] = "interface",
}
