-- Expected metrics of regression case nominal (scenarios/regression/nominal.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0 (Release build).
return {
  ["interface.delanud_deg"] = -0.8124683016081719,
  ["interface.h_ft"] = 67355.01322133123,
  ["interface.range_nmi"] = 24.426131734863496,
  ["interface.t_s"] = 1877.4399473454087,
  ["peak.abs_beta_deg"] = 0.8643562084733296,
  ["peak.qbar_psf"] = 226.85197354933283,
  ["peak.shr_btu_ft2_s"] = 90.04970777975954,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 351.44,
  ["phase.t_change.2"] = 992.4,
  ["phase.t_change.3"] = 1123.2,
  ["phase.t_change.4"] = 1495.6000000000001,
  ["rcs_fuel_lb"] = 475.9090909091028,
  ["saturation.any_s"] = 10.999999999999941,
  ["saturation.left_elevon_s"] = 9.279999999999978,
  ["saturation.right_elevon_s"] = 9.519999999999973,
  ["saturation.rudder_s"] = 1.3200000000000005,
  ["stop_reason"] = "interface",
}
