-- x' = K x with K = 1e300: x overflows to infinity in the second step (a NumericalFault).
local m = arfds.load("growth.yaml")
local r = m:run{name = "blowup", params = {K = 1e300}}
r:record{signals = {"x", "g"}, every = 0}
return r:go(10)
