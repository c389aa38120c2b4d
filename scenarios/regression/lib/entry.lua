-- One-line cases: fly runs of the orbiter to the interface, collect their metrics, check.
--   return require("lib.entry").case("rk4", {{name = "rk4", scheme = "RK4"}}, {study = true})
local metrics = require "lib.metrics"
local check = require "lib.check"
local tol = require "lib.tolerances"
local energy = require "lib.energy"
local M = {}

M.MODEL = "../../models/orbiter/orbiter.yaml"
-- Study cases fly the model's defaults (the exact choices), so they are compared with the
-- nominal flown the same way, not with the listing-profile nominal.
M.STUDY_REFERENCE = "nominal_exact"

-- The stop's crossing, for a run that reached the interface: both thresholds passed and
-- the later one is the speed (V = 1500 ft/s at the interpolated crossing, h below 70,000 ft),
-- as the report's terminal-area interface has it (70,000 ft at 1,490-1,500 ft/s). A model
-- that loses its speed too high stops on the height instead and fails.
local function crossing_assertion(prefix, m, v_fps)
  return {prefix .. "interface.crossing", math.abs(v_fps - 1500) <= 1e-6 * 1500 and m["interface.h_ft"] < 70000,
          string.format("V %.9g ft/s, h %.6g ft at the crossing", v_fps, m["interface.h_ft"])}
end

-- Fly one run spec {name, scheme, steps_per_second, params}; returns its metrics table and
-- its first-principles assertions for check.run: the work-energy balance (lib/energy.lua)
-- and, if it reached the interface, the stop's crossing.
function M.fly(model, spec)
  local sps = spec.steps_per_second or 25
  local run = metrics.entry_run(model, {name = spec.name, steps_per_second = sps,
                                        scheme = spec.scheme or "RK2", params = spec.params})
  local tracker = metrics.track(run, sps)
  local balance = energy.track(run, 1.0 / sps)
  if spec.setup then spec.setup(run, tracker) end
  local m = tracker:finish(run:go(metrics.T_MAX))
  if spec.finish then spec.finish(m, tracker) end
  local asserts = {balance:assertion(spec.name)}
  if m.stop_reason == "interface" then
    asserts[2] = crossing_assertion(spec.name and (spec.name .. "/") or "", m, tracker.interface_V_fps)
  end
  return m, asserts
end

-- Append list `b` to list `a`.
function M.append(a, b)
  for _, x in ipairs(b) do a[#a + 1] = x end
  return a
end

-- runs: list of run specs. A single run's metrics are unprefixed, several are "<run>/metric".
-- opts.tolerances: against its own baseline (default lib/tolerances.lua baseline).
-- opts.study: also compare each run with the nominal_exact baseline under the study tolerances.
function M.case(case, runs, opts)
  opts = opts or {}
  local model = arfds.load(M.MODEL)
  local all, asserts = {}, {}
  for _, spec in ipairs(runs) do
    local m, a = M.fly(model, spec)
    M.append(asserts, a)
    if #runs == 1 then all = m else metrics.prefixed(spec.name, m, all) end
  end
  local against = {}
  if opts.study then
    for _, spec in ipairs(runs) do
      against[#against + 1] = {case = M.STUDY_REFERENCE, tolerances = tol.study, metrics = tol.STUDY_METRICS,
                               prefix = (#runs == 1) and "" or (spec.name .. "/")}
    end
  end
  return check.run(case, all, opts.tolerances or tol.baseline, against, asserts)
end

return M
