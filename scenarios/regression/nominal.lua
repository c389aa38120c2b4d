-- Regression case: the nominal entry (RK2, 25 steps/s, the listing profile), as
-- scenarios/nominal_entry.lua flies it. Baseline: expected/nominal.lua (docs/regression.md).
-- Tolerances: lib/tolerances.lua nominal (tighter than the other cases').
local profiles = require "lib.profiles"
local tol = require "lib.tolerances"
return require("lib.entry").case("nominal", {{name = "nominal", scheme = "RK2", steps_per_second = 25,
                                             params = profiles.listing}}, {tolerances = tol.nominal})
