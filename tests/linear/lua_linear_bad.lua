-- A misspelt option of model:trim (tests/linear/test_lua_linear.cpp).
local m = arfds.load("three_axis.yaml")
m:trim{free = {{"de", -30, 30}}, equations = {"d/dt:q.x[0]"}, forse = {}}
