-- Tolerances, |actual - expected| <= abs + rel*|expected| (docs/regression.md justifies each).
local M = {}

-- A case against its own baseline. Measured round-off sensitivity of the nominal (the listing
-- profile; 12 runs with the initial state moved by ~1e-11 relative,
-- scenarios/regression/_roundoff_ensemble.lua; docs/verification.md), the largest deviations
-- from the unperturbed run: interface t 0.44 s, h 14 ft, range 0.0056 nmi, RCS fuel 14.5 lb
-- (3 %), peak q-bar 0.29 psf, last phase change 0.24 s, saturation 0.28 s; peak heating
-- 6e-9 and |beta| 2e-9 relative. About 2-3x those, so a different compiler or libm passes
-- and a real change fails.
-- Phase 3 (constant drag) starts where the drag reference DREFP crosses T2 almost
-- tangentially: 1e-11 relative moves it by 0.04 s, but 1 cm of initial altitude by 2 to 9.7 s
-- (the same script). Its 2 s tolerance is the one place a change of millimetres in the state
-- shows; read a phase-3 failure with that in mind.
M.baseline = {
  ["interface.t_s"] = {abs = 1.0},
  ["interface.h_ft"] = {abs = 30},
  ["interface.range_nmi"] = {abs = 0.01},
  ["rcs_fuel_lb"] = {abs = 5, rel = 0.05},
  ["peak.qbar_psf"] = {rel = 0.005},
  ["peak.shr_btu_ft2_s"] = {rel = 1e-5},
  ["peak.abs_beta_deg"] = {abs = 0.005},
  ["phase.t_change.*"] = {abs = 1.0},
  ["phase.t_change.3"] = {abs = 2.0},   -- the near-tangent crossing (above)
  ["saturation.*"] = {abs = 0.5},
  ["interface.delanud_deg"] = {abs = 0.25},   -- DELANUD moves in GNUD = 0.1 deg counts
  ["trim.*"] = {abs = 0.25},            -- up-down counter aileron trim, deg (0.1 deg counts)
  ["step.overshoot_pct"] = {abs = 1.0}, -- percentage points
  ["step.settling_s"] = {abs = 0.5},
  ["step.*"] = {abs = 0.01},            -- other step-response numbers, deg
}

-- The nominal (regression.nominal) against its own baseline, tighter: a change of outcome of
-- 0.14 s at the interface or 0.5 lb of RCS fuel fails. Above the round-off spread proper: the
-- initial state moved by 1-4 units in the last place (_roundoff_ensemble.lua, 12 runs) moves
-- the interface by 3.4e-8 s, 1.1e-4 ft and 1.4e-8 nmi, and the fuel, phase changes and
-- saturation times not at all. Below the 1e-11 sensitivity above: a platform whose libm
-- rounds differently may have to re-baseline (tools/rebaseline, after review).
M.nominal = {}
for k, v in pairs(M.baseline) do M.nominal[k] = v end
M.nominal["interface.t_s"] = {abs = 0.1}
M.nominal["interface.h_ft"] = {abs = 5}
M.nominal["interface.range_nmi"] = {abs = 0.002}
M.nominal["rcs_fuel_lb"] = {abs = 0.4}
M.nominal["peak.qbar_psf"] = {abs = 0.05}
M.nominal["phase.t_change.*"] = {abs = 0.1}   -- 2 steps of 0.04 s
M.nominal["phase.t_change.3"] = {abs = 0.1}
M.nominal["saturation.*"] = {abs = 0.1}

-- The step-size study: a run with another scheme or step against RK2 at 25 Hz. What the
-- trajectory must keep (the report: RK2 at 1/25 s "provided accurate results").
M.study = {
  ["interface.t_s"] = {abs = 3.0},
  ["interface.h_ft"] = {abs = 1000},
  ["interface.range_nmi"] = {abs = 0.5},
  ["rcs_fuel_lb"] = {rel = 0.10},
  ["peak.qbar_psf"] = {rel = 0.02},
  ["peak.shr_btu_ft2_s"] = {rel = 0.01},
  ["peak.abs_beta_deg"] = {abs = 0.25},
  ["phase.t_change.1"] = {abs = 1.0},
  ["phase.t_change.2"] = {abs = 2.0},
  ["phase.t_change.3"] = {abs = 30.0},  -- a near-tangent crossing of DREFP and T2 (doc)
  ["phase.t_change.4"] = {abs = 2.0},
  ["saturation.left_elevon_s"] = {abs = 5.0},
  ["saturation.right_elevon_s"] = {abs = 5.0},
  ["saturation.any_s"] = {abs = 5.0},
  ["saturation.rudder_s"] = {abs = 1.0},
}
M.STUDY_METRICS = {"stop_reason", "interface.t_s", "interface.h_ft",
  "interface.range_nmi", "rcs_fuel_lb", "peak.qbar_psf", "peak.shr_btu_ft2_s",
  "peak.abs_beta_deg", "phase.sequence", "phase.t_change.1", "phase.t_change.2",
  "phase.t_change.3", "phase.t_change.4", "saturation.left_elevon_s",
  "saturation.right_elevon_s", "saturation.rudder_s", "saturation.any_s"}

return M
