-- Regression case: the equations of motion at 100 steps/s (RK2), control held at 25 Hz
-- (CONTROL_SAMPLED = 1, CONTROL_DT = 0.04 s). Own baseline, and the step-size study against
-- RK2 at 25 steps/s.
return require("lib.entry").case("eom_100hz", {{name = "eom_100hz", scheme = "RK2", steps_per_second = 100,
                                                params = {CONTROL_SAMPLED = 1, CONTROL_DT = 0.04}}},
                                 {study = true})
