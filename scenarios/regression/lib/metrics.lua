-- Outcome metrics of one closed-loop orbiter entry, sampled once per integration step
-- (docs/regression.md defines every metric). Used by every case in scenarios/regression/.
--
--   local metrics = require "lib.metrics"
--   local run = metrics.entry_run(model, {name = "nominal", steps_per_second = 25})
--   local tracker = metrics.track(run, 25)
--   local m = tracker:finish(run:go(metrics.T_MAX))
local M = {}

M.T_MAX = 3000          -- s; the nominal reaches the interface at ~1878 s
M.POS_EPS_DEG = 1e-6    -- a surface "at" a position limit: within this of it (modlag clamps exactly)

-- Position limits (listing 000552-000555, figures B5, B6, B10), deg.
M.ELEVON_MIN, M.ELEVON_MAX = -35.0, 20.0
M.RUDDER_LIM = 22.8

-- Signals read every step (full paths in models/orbiter/).
local S = {
  phase = "phase", qbar = "qbar_psf", shr = "viscous.SHR", beta = "body.beta_deg",
  left = "autopilot.actuators.left_elevon.y", right = "autopilot.actuators.right_elevon.y",
  rudder = "autopilot.actuators.rudder.y",
  -- the command rate limiters: the change asked for, and what the limiter let through
  left_change = "autopilot.elevon_commands.left_change.y",
  left_change_lim = "autopilot.elevon_commands.left_change_limited.y",
  right_change = "autopilot.elevon_commands.right_change.y",
  right_change_lim = "autopilot.elevon_commands.right_change_limited.y",
  rudder_change = "autopilot.rudder.change.y",
  rudder_change_lim = "autopilot.rudder.change_limited.y",
  rudder_active = "autopilot.rudder.active.y",   -- the rudder law runs (q >= 2, alpha <= 18, M <= 5)
}
M.SIGNALS = S

-- Signals interpolated to the interface crossing (run:report).
M.REPORTED = {"h_ft", "V_fps", "range_nmi", "rcs.FUELUSE", "mach", "qbar_psf",
              "autopilot.up_down_counter.delanud.y"}

-- A run of the orbiter flown to the terminal-area interface, stopped like
-- scenarios/nominal_entry.lua: the later of h < 70,000 ft and V < 1,500 ft/s, or impact.
function M.entry_run(model, opts)
  local run = model:run(opts)
  run:report(M.REPORTED)   -- a plain list (a {signals = ...} table is silently ignored)
  -- Both thresholds crossed; the distance is the larger term (47 ft per ft/s weighs V
  -- like h near the interface, for the crossing interpolation). Native: no script call.
  run:stop_when("interface", {all = {{signal = "h_ft", below = 70000},
                                     {signal = "V_fps", below = 1500, scale = 47}}})
  run:stop_when("impact", {signal = "h_ft", below = 0})
  return run
end

local function at_elevon_limit(x)
  return math.abs(x - M.ELEVON_MIN) <= M.POS_EPS_DEG or math.abs(x - M.ELEVON_MAX) <= M.POS_EPS_DEG
end

local function limited(asked, passed) return asked ~= passed end

-- Installs a once-per-step observer on `run`; steps_per_second is the run's step rate.
function M.track(run, steps_per_second)
  local h = 1.0 / steps_per_second
  local t = {h = h, phases = {}, changes = {}, last_phase = nil,
             qbar = -math.huge, shr = -math.huge, beta = 0.0,
             sat = {left_elevon = 0.0, right_elevon = 0.0, rudder = 0.0, any = 0.0},
             n = 0}
  run:every(h, function(r)
    t.n = t.n + 1
    local p = r:get(S.phase)
    if p ~= t.last_phase then
      t.phases[#t.phases + 1] = p
      if t.last_phase ~= nil then t.changes[#t.changes + 1] = r:time() end
      t.last_phase = p
    end
    local q = r:get(S.qbar); if q > t.qbar then t.qbar = q end
    local s = r:get(S.shr); if s > t.shr then t.shr = s end
    local b = math.abs(r:get(S.beta)); if b > t.beta then t.beta = b end
    -- Saturation: at a position limit, or the command's rate limiter is cutting it.
    local l = at_elevon_limit(r:get(S.left)) or limited(r:get(S.left_change), r:get(S.left_change_lim))
    local rr = at_elevon_limit(r:get(S.right)) or limited(r:get(S.right_change), r:get(S.right_change_lim))
    local ru = math.abs(math.abs(r:get(S.rudder)) - M.RUDDER_LIM) <= M.POS_EPS_DEG
    if not ru and r:get(S.rudder_active) ~= 0 then
      ru = limited(r:get(S.rudder_change), r:get(S.rudder_change_lim))
    end
    if l then t.sat.left_elevon = t.sat.left_elevon + h end
    if rr then t.sat.right_elevon = t.sat.right_elevon + h end
    if ru then t.sat.rudder = t.sat.rudder + h end
    if l or rr or ru then t.sat.any = t.sat.any + h end
  end)

  function t:finish(result)
    local m = {}
    m["stop_reason"] = result.stop_reason
    m["interface.t_s"] = result.t
    m["interface.h_ft"] = result.h_ft
    -- V at the interface is the stop's threshold, not an outcome: kept for the crossing
    -- assertion (lib/entry.lua), not a metric.
    self.interface_V_fps = result.V_fps
    m["interface.range_nmi"] = result.range_nmi
    m["rcs_fuel_lb"] = result["rcs.FUELUSE"]
    m["interface.delanud_deg"] = result["autopilot.up_down_counter.delanud.y"]
    m["peak.qbar_psf"] = self.qbar
    m["peak.shr_btu_ft2_s"] = self.shr
    m["peak.abs_beta_deg"] = self.beta
    local seq = {}
    for i, p in ipairs(self.phases) do seq[i] = string.format("%d", p) end
    m["phase.sequence"] = table.concat(seq, ",")
    for i, tc in ipairs(self.changes) do m[string.format("phase.t_change.%d", i)] = tc end
    m["saturation.left_elevon_s"] = self.sat.left_elevon
    m["saturation.right_elevon_s"] = self.sat.right_elevon
    m["saturation.rudder_s"] = self.sat.rudder
    m["saturation.any_s"] = self.sat.any
    return m
  end
  return t
end

-- Prefix every key of metrics table `m` with "<run>/" (cases with several runs).
function M.prefixed(prefix, m, into)
  into = into or {}
  for k, v in pairs(m) do into[prefix .. "/" .. k] = v end
  return into
end

return M
