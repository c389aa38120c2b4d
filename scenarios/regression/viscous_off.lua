-- Regression case: viscous interaction bypassed (LOGIC1 = 1, listing 001733): no viscous
-- CL, CD, Cm increments. Own baseline (docs/regression.md compares it with the nominal).
return require("lib.entry").case("viscous_off", {{name = "viscous_off", params = {LOGIC1 = 1}}})
