-- Several runs, schemes and a function stop condition.
local m = arfds.load("toy.yaml")
local out = {}
for i, s in ipairs({"RK2", "RK4", "AM2", "AM4"}) do
  local r = m:run{name = "run_" .. s, scheme = s, params = {H0_FT = 500 + 100 * i}}
  r:stop_when("low", function(run) return run:get("h_ft") - 400 end)
  out[s] = r:go(50).t
end
local r = m:run{predictor_only = true, t0 = 2}
r:reset(); r:hold()
out.hold = r:get("h_ft")
return out
