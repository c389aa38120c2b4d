-- Step-command cases: at time t the guidance command `cmd` is overridden by its value then plus
-- `delta`, and the attitude `meas` is watched for WINDOW_S seconds (then the run stops).
--   delta_0 = target - meas(t)                           (the step the loop sees)
--   overshoot_pct = 100 * max(0, max over the window of sign(delta_0)*(meas - target)) / |delta_0|
--   settling_s = (last time in the window with |meas - target| > band) - t; band = max(5% of
--                |delta_0|, band_min); the window length when it never settles
--   final_error_deg = meas - target at the end of the window
-- Sampled every integration step (docs/regression.md).
local metrics = require "lib.metrics"
local check = require "lib.check"
local tol = require "lib.tolerances"
local entry = require "lib.entry"
local energy = require "lib.energy"
local M = {}
M.WINDOW_S = 60.0

local function fly_step(model, spec)
  local sps = 25
  local run = metrics.entry_run(model, {name = spec.name, steps_per_second = sps})
  local h = 1.0 / sps
  local balance = energy.track(run, h)   -- from first principles, to the end of the window
  local target, y0, t_last_out, peak, last
  local band
  run:at(spec.t, function(r)
    local c = r:get(spec.cmd)
    local delta = spec.delta
    if spec.toward_level then delta = (c > 0) and -math.abs(delta) or math.abs(delta) end
    target = c + delta
    y0 = r:get(spec.meas)
    band = math.max(0.05 * math.abs(target - y0), spec.band_min)
    r:override(spec.cmd, target)
    t_last_out, peak = r:time(), -math.huge
  end)
  run:every(h, function(r)
    if not target then return end
    local y, t = r:get(spec.meas), r:time()
    local s = (target - y0 >= 0) and 1 or -1
    if s * (y - target) > peak then peak = s * (y - target) end
    if math.abs(y - target) > band then t_last_out = t end
    last = y
    if t >= spec.t + M.WINDOW_S - 1e-9 then r:stop("window") end
  end)
  local res = run:go(metrics.T_MAX)
  local d0 = target - y0
  return {
    ["stop_reason"] = res.stop_reason,
    ["step.t_s"] = spec.t,
    ["step.delta0_deg"] = d0,
    ["step.band_deg"] = band,
    ["step.overshoot_pct"] = 100 * math.max(0, peak) / math.abs(d0),
    ["step.settling_s"] = t_last_out - spec.t,
    ["step.final_error_deg"] = last - target,
  }, balance:assertion(spec.name)
end

-- case: name; specs: list of {name, t, delta, toward_level (delta toward wings level)}; cmd, meas: signals; band_min: deg.
function M.case(case, cmd, meas, band_min, specs)
  local model = arfds.load(entry.MODEL)
  local all, asserts = {}, {}
  for _, s in ipairs(specs) do
    s.cmd, s.meas, s.band_min = cmd, meas, band_min
    local m, balance = fly_step(model, s)
    metrics.prefixed(s.name, m, all)
    asserts[#asserts + 1] = balance
  end
  return check.run(case, all, tol.baseline, nil, asserts)
end

return M
