-- Errors Lua raises without a position: C stack overflow inside string.gsub, memory.
local ok, e = pcall(function()
  local function f(s) return (string.gsub(s, ".", f)) end
  return f("ab")
end)
local t = {}
for i = 1, 1000 do t[i] = string.rep("x", 1000) end
return {ok = ok, n = #t}
