-- Expected metrics of regression case eom_50hz (scenarios/regression/eom_50hz.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["interface.delanud_deg"] = -1.0108380013714189,
  ["interface.h_ft"] = 67357.1217741616,
  ["interface.range_nmi"] = 24.42778305910911,
  ["interface.t_s"] = 1877.7495487775907,
  ["peak.abs_beta_deg"] = 0.8449387943781257,
  ["peak.qbar_psf"] = 226.79763603688707,
  ["peak.shr_btu_ft2_s"] = 90.3043070014221,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 351.44,
  ["phase.t_change.2"] = 991.28,
  ["phase.t_change.3"] = 1125.58,
  ["phase.t_change.4"] = 1495.72,
  ["rcs_fuel_lb"] = 461.1570247934037,
  ["saturation.any_s"] = 10.319999999999869,
  ["saturation.left_elevon_s"] = 8.519999999999907,
  ["saturation.right_elevon_s"] = 8.959999999999898,
  ["saturation.rudder_s"] = 1.2800000000000007,
  ["stop_reason"] = "interface",
}
