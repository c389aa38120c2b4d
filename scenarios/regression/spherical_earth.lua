-- Regression case: spherical Earth (the listing's LOGIC(2), report p. 8: "replace the oblate
-- Earth model with a spherical Earth model"). The rigid body chooses its Earth when the diagram
-- loads (text parameter `earth: arfds_oblate` in models/orbiter/orbiter.yaml), so a scenario
-- cannot switch it per run. The case runs when the model declares a run parameter LOGIC2, and
-- is skipped with the reason otherwise.
local entry = require "lib.entry"
local model = arfds.load(entry.MODEL)
for _, p in ipairs(model:params()) do
  if p.name == "LOGIC2" then
    return entry.case("spherical_earth", {{name = "spherical_earth", params = {LOGIC2 = 1}}})
  end
end
local reason = "the orbiter model has no run parameter LOGIC2: its rigid body reads the Earth " ..
               "model from the load-time text parameter `earth`, not switchable from a scenario"
print("REGRESSION SKIP spherical_earth: " .. reason)
return {case = "spherical_earth", status = "SKIP", reason = reason}
