-- One-line cases: fly runs of the orbiter to the interface, collect their metrics, check.
--   return require("lib.entry").case("rk4", {{name = "rk4", scheme = "RK4"}}, {study = true})
local metrics = require "lib.metrics"
local check = require "lib.check"
local tol = require "lib.tolerances"
local M = {}

M.MODEL = "../../models/orbiter/orbiter.yaml"
-- Study cases fly the model's defaults (the exact choices), so they are compared with the
-- nominal flown the same way, not with the listing-profile nominal.
M.STUDY_REFERENCE = "nominal_exact"

-- Fly one run spec {name, scheme, steps_per_second, params}; returns its metrics table.
function M.fly(model, spec)
  local sps = spec.steps_per_second or 25
  local run = metrics.entry_run(model, {name = spec.name, steps_per_second = sps,
                                        scheme = spec.scheme or "RK2", params = spec.params})
  local tracker = metrics.track(run, sps)
  if spec.setup then spec.setup(run, tracker) end
  local m = tracker:finish(run:go(metrics.T_MAX))
  if spec.finish then spec.finish(m, tracker) end
  return m
end

-- runs: list of run specs. A single run's metrics are unprefixed, several are "<run>/metric".
-- opts.study: also compare each run with the nominal_exact baseline under the study tolerances.
function M.case(case, runs, opts)
  opts = opts or {}
  local model = arfds.load(M.MODEL)
  local all = {}
  for _, spec in ipairs(runs) do
    local m = M.fly(model, spec)
    if #runs == 1 then all = m else metrics.prefixed(spec.name, m, all) end
  end
  local against = {}
  if opts.study then
    for _, spec in ipairs(runs) do
      against[#against + 1] = {case = M.STUDY_REFERENCE, tolerances = tol.study, metrics = tol.STUDY_METRICS,
                               prefix = (#runs == 1) and "" or (spec.name .. "/")}
    end
  end
  return check.run(case, all, tol.baseline, against)
end

return M
