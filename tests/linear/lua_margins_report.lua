-- run:report{margins = {...}} (tests/linear/test_lua_linear.cpp): the pitch loop's margins
-- along the nominal entry from 1500 to 1560 s, and its Bode and Nichols charts at 1530 s,
-- shown in the run's report.html.
local model = arfds.load("../../models/orbiter/orbiter.yaml")
local r = model:run{name = "entry"}
r:stop_when("interface", {all = {{signal = "h_ft", below = 70000}, {signal = "V_fps", below = 1500}}})
r:record{signals = {"h_ft", "V_fps", "mach"}, every = 10}
r:go(1561)
r:report{margins = {breaks = {"autopilot.elevator.dlec.y"}, from = 1500, to = 1560, every = 30,
                    hold = {"guidance.alpha_cmd_deg", "guidance.bank_cmd_deg"},
                    stop = {"h_ft<70000", "V_fps<1500"}, bode_at = {1530}}}
