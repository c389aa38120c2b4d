-- Expected metrics of regression case alpha_step (scenarios/regression/alpha_step.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["alpha_1400/step.band_deg"] = 0.10257319019374106,
  ["alpha_1400/step.delta0_deg"] = -2.051463803874821,
  ["alpha_1400/step.final_error_deg"] = -0.0068600211579230574,
  ["alpha_1400/step.overshoot_pct"] = 7.498398492354676,
  ["alpha_1400/step.settling_s"] = 13.200000000000045,
  ["alpha_1400/step.t_s"] = 1400,
  ["alpha_1400/stop_reason"] = "window",
  ["alpha_700/step.band_deg"] = 0.09907485123869648,
  ["alpha_700/step.delta0_deg"] = -1.9814970247739296,
  ["alpha_700/step.final_error_deg"] = -0.028584421924676917,
  ["alpha_700/step.overshoot_pct"] = 4.259612955794882,
  ["alpha_700/step.settling_s"] = 5.519999999999982,
  ["alpha_700/step.t_s"] = 700,
  ["alpha_700/stop_reason"] = "window",
}
