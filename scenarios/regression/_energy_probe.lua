local metrics = require "lib.metrics"
local energy = require "lib.energy"
local model = arfds.load("../../models/orbiter/orbiter.yaml")
local out = {}
for _, c in ipairs({{name="nom", params={}}, {name="wind", params={WYRG=100}, w=100}}) do
  local run = metrics.entry_run(model, {name = c.name, steps_per_second = 25, scheme = "RK2", params = c.params})
  local tr = metrics.track(run, 25)
  local en = energy.track(run, 1/25, 182986.0, c.w)
  local m = tr:finish(run:go(metrics.T_MAX))
  local e = en:result(1e-3)
  print(c.name, m["interface.t_s"], e["energy.drop_ft2_s2"], e["energy.residual_rel"], e["energy.allowed_rel"])
end
return {}
