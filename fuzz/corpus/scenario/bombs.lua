-- Resource bombs (bounded by the harness's instruction and memory budgets).
local ok1 = pcall(string.rep, "x", 1 << 40)
local ok2 = pcall(function() local t = {} for i = 1, 1e9 do t[i] = i end end)
local ok3 = pcall(function() local function f() return f() + 1 end return f() end)
local ok4 = pcall(function() local s = "x" while true do s = s .. s end end)
return {ok1, ok2, ok3, ok4}
