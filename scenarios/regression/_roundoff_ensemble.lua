-- Round-off sensitivity of the nominal: 8 runs with initial conditions moved by ~1e-11
-- relative; the spread of their metrics sets lib/tolerances.lua baseline (docs/regression.md).
--   arfds run scenarios/regression/_roundoff_ensemble.lua --out /tmp/ensemble
local metrics = require "lib.metrics"
local model = arfds.load("../../models/orbiter/orbiter.yaml")
local cases = {
  {name="ref", params={}},
  {name="haic_p", params={HAIC=400000.00001}}, {name="haic_m", params={HAIC=399999.99999}},
  {name="vic_p", params={VIC=26046.0000001}}, {name="phi_p", params={PHIDGIC=-15.0000000001}},
  {name="alp_p", params={ALPDGIC=34.2500000001}}, {name="gam_p", params={GAMDGIC=-0.840000000001}},
  {name="lon_p", params={RLONDIC=17.2000000001}},
}
local out = {}
for _, c in ipairs(cases) do
  local run = metrics.entry_run(model, {name = c.name, steps_per_second = 25, scheme = "RK2", params = c.params})
  local tr = metrics.track(run, 25)
  out[c.name] = tr:finish(run:go(metrics.T_MAX))
end
return out
