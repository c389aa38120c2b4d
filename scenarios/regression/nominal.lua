-- Regression case: the nominal entry (RK2, 25 steps/s, the listing profile), as
-- scenarios/nominal_entry.lua flies it. Baseline: expected/nominal.lua (docs/regression.md).
local profiles = require "lib.profiles"
return require("lib.entry").case("nominal", {{name = "nominal", scheme = "RK2", steps_per_second = 25,
                                             params = profiles.listing}})
