-- Regression case: angle-of-attack step commands. guidance.alpha_cmd_deg is overridden by its
-- value minus 2 deg at t = 700 s (M 25, q-bar 34 psf: elevator and pitch jets) and, in a second
-- run, at t = 1400 s (M 10.5, q-bar 110 psf); body.alpha_deg is watched for 60 s. Settling
-- band 5% of the step (0.1 deg). Overshoot and settling time are in expected/alpha_step.lua.
return require("lib.steps").case("alpha_step", "guidance.alpha_cmd_deg", "body.alpha_deg", 0.0,
  {{name = "alpha_700", t = 700, delta = -2.0}, {name = "alpha_1400", t = 1400, delta = -2.0}})
