-- The whole run API on the toy diagram: params, record, commands, stop, result.
local m = arfds.load("toy.yaml")
local r = m:run{name = "a", steps_per_second = 10, scheme = "RK4", params = {K = 3}}
r:record{signals = {"h_ft", "V_fps"}}
r:report{signals = {"alt.y"}}
r:set("cmd", 1)
r:at(1.0, function(run) run:set("cmd", -2) end)
r:every(0.5, function(run) run:log("tick", {h = run:get("h_ft")}) end)
r:when(function(run) return run:get("V_fps") < 0 end, function(run) run:override("lim.y", 5) end)
r:at(3.0, function(run) run:release("lim.y") end)
r:stop_when("ground", {signal = "h_ft", below = 900})
local res = r:go(100)
return {t = res.t, h = res.h_ft, n = #arfds.params(m), s = #arfds.signals(m), v = arfds.version}
