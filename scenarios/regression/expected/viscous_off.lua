-- Expected metrics of regression case viscous_off (scenarios/regression/viscous_off.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["interface.delanud_deg"] = -0.7037982169454374,
  ["interface.h_ft"] = 67909.83054466941,
  ["interface.range_nmi"] = 24.54784894077365,
  ["interface.t_s"] = 1862.762722987698,
  ["peak.abs_beta_deg"] = 0.7577050730936719,
  ["peak.qbar_psf"] = 227.51358099276354,
  ["peak.shr_btu_ft2_s"] = 96.62977357701801,
  ["phase.sequence"] = "0,1,2,3,4",
  ["phase.t_change.1"] = 359.56,
  ["phase.t_change.2"] = 992.0400000000001,
  ["phase.t_change.3"] = 1087.28,
  ["phase.t_change.4"] = 1483.28,
  ["rcs_fuel_lb"] = 449.50413223141754,
  ["saturation.any_s"] = 8.439999999999996,
  ["saturation.left_elevon_s"] = 7.080000000000005,
  ["saturation.right_elevon_s"] = 6.680000000000005,
  ["saturation.rudder_s"] = 1.3200000000000005,
  ["stop_reason"] = "interface",
}
