-- Expected metrics of regression case bank_step (scenarios/regression/bank_step.lua).
-- Written by tools/rebaseline: review the diff before committing. Tolerances are in
-- scenarios/regression/lib/tolerances.lua (docs/regression.md).
-- Engine arfds 0.1.0.
return {
  ["bank_1750/step.band_deg"] = 3,
  ["bank_1750/step.delta0_deg"] = 21.791285007151227,
  ["bank_1750/step.final_error_deg"] = -0.3040911216776845,
  ["bank_1750/step.overshoot_pct"] = 0,
  ["bank_1750/step.settling_s"] = 6.920000000000073,
  ["bank_1750/step.t_s"] = 1750,
  ["bank_1750/stop_reason"] = "window",
  ["bank_700/step.band_deg"] = 3,
  ["bank_700/step.delta0_deg"] = 23.349740243408192,
  ["bank_700/step.final_error_deg"] = 0.4581510333118146,
  ["bank_700/step.overshoot_pct"] = 4.28486720351502,
  ["bank_700/step.settling_s"] = 6.159999999999968,
  ["bank_700/step.t_s"] = 700,
  ["bank_700/stop_reason"] = "window",
}
