-- Regression case: the aerodynamic data base evaluated on the first pass of each step only
-- (function switch 5, FS5 = 1: listing 001721 and 003770), its coefficients held through the
-- RK2 corrector pass, instead of on every pass (FS5 = 0: the nominal case). Own baseline, and
-- the same outcome as the nominal within the study tolerances: the coefficients move little
-- in one 0.04 s step, so holding them must not change the entry.
return require("lib.entry").case("aero_first_pass", {{name = "aero_first_pass", params = {FS5 = 1}}},
                                 {study = true})
