-- Regression case: the nominal entry with the model's defaults, the more exact choices (the
-- 1962 defining equations, actuators' past commands at the first command). The study cases
-- (rk4, eom_50hz, ...) fly these choices and are compared with this case's baseline.
local profiles = require "lib.profiles"
return require("lib.entry").case("nominal_exact", {{name = "nominal_exact", scheme = "RK2", steps_per_second = 25,
                                                   params = profiles.exact}})
