-- Regression case: the equations of motion at 50 steps/s (RK2) with the control system held
-- at 25 Hz (CONTROL_SAMPLED = 1, CONTROL_DT = 0.04 s: the whole autopilot and the RCS jets
-- sampled every 0.04 s). Own baseline, and the step-size study against RK2 at 25 steps/s.
return require("lib.entry").case("eom_50hz", {{name = "eom_50hz", scheme = "RK2", steps_per_second = 50,
                                               params = {CONTROL_SAMPLED = 1, CONTROL_DT = 0.04}}},
                                 {study = true})
