-- x' = -x for 10^8 s at 25 steps/s (2.5e9 steps): a run far longer than any test waits for.
local m = arfds.load("growth.yaml")
local r = m:run{name = "long"}
return r:go(1e8)
