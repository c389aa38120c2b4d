-- Expected metrics of regression case alpha_step (scenarios/regression/alpha_step.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["alpha_1400/step.band_deg"] = 0.10257319019413665,
  ["alpha_1400/step.delta0_deg"] = -2.051463803882733,
  ["alpha_1400/step.final_error_deg"] = -0.006860021134038163,
  ["alpha_1400/step.overshoot_pct"] = 7.49839849214184,
  ["alpha_1400/step.settling_s"] = 13.200000000000045,
  ["alpha_1400/step.t_s"] = 1400,
  ["alpha_1400/stop_reason"] = "window",
  ["alpha_700/step.band_deg"] = 0.09907485123869471,
  ["alpha_700/step.delta0_deg"] = -1.9814970247738941,
  ["alpha_700/step.final_error_deg"] = -0.028584421924676917,
  ["alpha_700/step.overshoot_pct"] = 4.259612955776312,
  ["alpha_700/step.settling_s"] = 5.519999999999982,
  ["alpha_700/step.t_s"] = 700,
  ["alpha_700/stop_reason"] = "window",
}
