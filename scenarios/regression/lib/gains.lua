-- Off-nominal aerodynamic gain cases: the gain at 0.5 and at 1.5, everything else nominal.
-- "survived" = the run reached the interface (not impact, not t_max). A run that did not
-- survive keeps only survived, stop_reason and the time it ended: after a loss of control
-- the rest is not a property worth freezing.
local entry = require "lib.entry"
local metrics = require "lib.metrics"
local check = require "lib.check"
local tol = require "lib.tolerances"
local M = {}
M.VALUES = {0.5, 1.5}

function M.case(gain)
  local model = arfds.load(entry.MODEL)
  local all, asserts = {}, {}
  for _, v in ipairs(M.VALUES) do
    local name = string.format("%s_%g", gain, v)
    local m, a = entry.fly(model, {name = name, params = {[gain] = v}})
    entry.append(asserts, a)   -- the energy balance holds to the end of any run
    local survived = m.stop_reason == "interface"
    if not survived then
      m = {stop_reason = m.stop_reason, ["end.t_s"] = m["interface.t_s"]}
    end
    m.survived = survived
    metrics.prefixed(name, m, all)
  end
  local t = {}
  for k, v in pairs(tol.baseline) do t[k] = v end
  t["end.t_s"] = {abs = 1.0}
  return check.run("gain_" .. gain, all, t, nil, asserts)
end

return M
