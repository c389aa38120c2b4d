-- issue 28, findings 3 and 10: each must end quickly with an error, never hang.
local m = arfds.load('toy.yaml')
pcall(setmetatable, {}, {__gc = function() while true do end end})
pcall(table.move, {}, 1, 2^50, 2)
local e = string.rep('', 2^50)
local r = m:run{}
pcall(r.every, r, 1e-300, function() end)
pcall(r.go, r)
pcall(function() return m:run{steps_per_second = 1e300} end)
pcall(function() return m:run{name = 'a\0b'} end)
pcall(io.open, 'x\0y', 'w')
local r2 = m:run{name = 'utf'}
r2:log('\xff\xfe bad utf-8')
r2:go(0.2)
return {s = 'a\0b', bad = '\xc3\x28', e = e}
