-- Sets cmd = 5 at t = 1 s and stops when it exceeds 4 (for the CLI tests).
local m = arfds.load("cli_model.yaml")
local r = m:run{params = {K_GAIN = 3}}
r:record{signals = {"cmd"}}
r:at(1.0, function(run) run:set("cmd", 5) end)
r:stop_when("cmd_high", {signal = "cmd", above = 4})
return r:go(3)
