-- Regression case: RK4 at 25 steps/s. Own baseline, and the step-size study: the same
-- outcome as RK2 at 25 steps/s (expected/nominal.lua) within the study tolerances.
return require("lib.entry").case("rk4", {{name = "rk4", scheme = "RK4", steps_per_second = 25}},
                                 {study = true})
