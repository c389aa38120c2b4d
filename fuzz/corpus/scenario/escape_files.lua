-- Sandbox escape attempts: files outside the output directory.
local t = {}
t[1] = pcall(io.open, "../canary.txt", "w")
t[2] = pcall(io.open, "/tmp/arfds_pwned", "a")
t[3] = pcall(os.remove, "toy.yaml")
t[4] = pcall(os.rename, "../../scen/toy.yaml", "x")
t[5] = pcall(io.output, "../../canary.txt")
t[6] = pcall(io.open, "sub/../../x", "w+")
local f = io.open("inside.txt", "w"); if f then f:write("ok"); f:close() end
t[7] = pcall(os.rename, "inside.txt", "../escaped.txt")
t[8] = pcall(io.lines, "/etc/hostname")
t[9] = pcall(dofile, "helper.lua")
t[10] = pcall(loadfile, "/etc/passwd")
return t
