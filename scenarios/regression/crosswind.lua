-- Regression case: a constant 100 ft/s wind toward the east (WYRG, TABLE(37)) at every
-- altitude, a crosswind from the left on the nominal heading (336.7 deg). Own baseline.
return require("lib.entry").case("crosswind", {{name = "crosswind", params = {WYRG = 100}}})
