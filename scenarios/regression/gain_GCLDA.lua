-- Regression case: off-nominal GCLDA (one aerodynamic gain at a time, 0.5 and 1.5). The expected
-- file records whether the autopilot survives (reaches the interface) and, if it does, the
-- interface metrics (docs/regression.md).
return require("lib.gains").case("GCLDA")
