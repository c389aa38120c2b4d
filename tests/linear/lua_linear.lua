-- model:trim and model:linearize from a scenario (tests/linear/test_lua_linear.cpp): the
-- small airframe's steady rolling turn against its hand solution, and the second-order
-- convolution filter's sampled poles against s = -D/2 +- j sqrt(E - D^2/4).
local m = arfds.load("three_axis.yaml")
local r = m:trim{
  free = {{"de", -30, 30, 0}, {"da", -30, 30, 0}, {"dr", -30, 30, 0}, {"q.x[0]", -10, 10}, {"beta.x[0]", -20, 20}},
  equations = {{"d/dt:alpha.x[0]", 0, 1e-12}, {"d/dt:beta.x[0]", 0, 1e-12}, {"d/dt:p.x[0]", 0, 1e-12},
               {"d/dt:q.x[0]", 0, 1e-12}, {"d/dt:r.x[0]", 0, 1e-12}},
  force = {["alpha.x[0]"] = 10, ["p.x[0]"] = 0.2, ["r.x[0]"] = 0.5},
}
assert(r.converged, r.message)
local q = -(-0.5 * 10 + 4.9)
local beta = (0.98 * 0.5 - 0.17 * 0.2) / -0.1
local de = -(0.6 - 0.9 * 10 - 0.7 * q + 0.05 * 0.2 * 0.5) / -1.2
local function near(a, b, what) if math.abs(a - b) > 1e-9 then error(what .. ": " .. a .. " against " .. b) end end
near(r.values["q.x[0]"], q, "q")
near(r.values["beta.x[0]"], beta, "beta")
near(r.values.de, de, "de")
for name, res in pairs(r.residuals) do if math.abs(res) > 1e-12 then error(name .. " residual " .. res) end end
print(string.format("trim: de %.9f deg, q %.9f deg/s, beta %.9f deg in %d iterations", r.values.de, r.values["q.x[0]"],
                    r.values["beta.x[0]"], r.iterations))

local f = arfds.load("second_order.yaml")
local lin = f:linearize{at = 1.0, inputs = {"u"}, outputs = {"filter.y"}, discrete = true}
assert(#lin.A == #lin.states and #lin.B[1] == 1 and #lin.C == 1, "matrix shapes")
local wd = math.sqrt(4 - 0.8 * 0.8 / 4)
local found = false
for _, md in ipairs(lin.modes) do
  if not md.deadbeat and math.abs(md.s_re + 0.4) < 1e-6 and math.abs(md.s_im - wd) < 1e-6 then found = true end
end
assert(found, "the filter's poles")
assert(#lin.held == 1 and lin.held[1]:find("^relay %(hysteresis%)"), "the held hysteresis")
print(string.format("linearize: %d states, h = %.4f s, poles -0.4 +- %.6fj found", #lin.states, lin.h, wd))
