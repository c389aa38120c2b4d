-- Expected metrics of regression case nominal_exact (scenarios/regression/nominal_exact.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["interface.delanud_deg"] = -0.8087523712852224,
  ["interface.h_ft"] = 67386.68755730965,
  ["interface.range_nmi"] = 24.435482363028505,
  ["interface.t_s"] = 1877.5931459036783,
  ["peak.abs_beta_deg"] = 0.8695363151255884,
  ["peak.qbar_psf"] = 227.24714922825126,
  ["peak.shr_btu_ft2_s"] = 90.4959292373554,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 351.44,
  ["phase.t_change.2"] = 991.64,
  ["phase.t_change.3"] = 1133.6000000000001,
  ["phase.t_change.4"] = 1496.2,
  ["rcs_fuel_lb"] = 477.1487603305903,
  ["saturation.any_s"] = 11.55999999999993,
  ["saturation.left_elevon_s"] = 9.67999999999997,
  ["saturation.right_elevon_s"] = 9.839999999999966,
  ["saturation.rudder_s"] = 1.3200000000000005,
  ["stop_reason"] = "interface",
}
