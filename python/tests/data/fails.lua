-- A scenario that fails at line 4 (an unknown signal).
local m = arfds.load("growth.yaml")
local r = m:run{name = "one"}
r:record{signals = {"no_such_signal"}}
return r:go(1)
