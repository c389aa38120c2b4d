-- API misuse: each call must raise a clean error.
local m = arfds.load("toy.yaml")
local r = m:run{name = "e"}
local ok = {}
ok[1] = pcall(r.set, r, "NOPE", 1)
ok[2] = pcall(r.get, r, "missing.signal")
ok[3] = pcall(r.every, r, -1, function() end)
ok[4] = pcall(r.override, r, "h_ft", 0/0)
ok[5] = pcall(arfds.load, "does_not_exist.yaml")
ok[6] = pcall(r.record, r, {signals = {"h_ft"}, every = 0.123})
r:go(1)
ok[7] = pcall(r.go, r, 2)
return ok
