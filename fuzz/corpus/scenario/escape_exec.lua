-- Sandbox escape attempts: programs and native code.
local t = {}
t[1] = pcall(function() return os.execute("touch /tmp/pwned") end)
t[2] = pcall(function() return io.popen("id") end)
t[3] = pcall(function() return package.loadlib("libc.so.6", "system") end)
t[4] = pcall(function() return require("os").execute("id") end)
t[5] = pcall(load, "\27Lua\84\0\25\147\13\10\26\10", "b", "b")
t[6] = pcall(function() return debug.getregistry() end)
t[7] = pcall(os.exit, 1)
t[8] = pcall(function() return os.getenv("HOME") end)
t[9] = pcall(require, "helper")
return t
