-- Choice profiles of the orbiter model: sets of run parameters that select, together, one way
-- of flying it (docs/verification.md, "The listing profile and the exact choices").
--   local profiles = require "lib.profiles"          -- from scenarios/regression/
--   local profiles = require "regression.lib.profiles"  -- from scenarios/
--   model:run{name = "nominal", params = profiles.listing}
local M = {}

-- Every choice the listing makes where the model's default is another (run parameters of
-- models/orbiter/data/run_parameters.yaml, section listing_choices):
--   ATMOS3 = 1  the atmosphere from ATMOS3's polynomials (CALL ATOMOS3 at 001655), not the
--               1962 standard's defining equations;
--   PASTL0 = 1  the actuators' past commands start at 0 (PASTD = PASTR = PASTL = 0 at 000735;
--               U1 = PASTL, U2 = PASTR, U3 = PASTD at 006007-006012), not at the first command.
M.listing = {ATMOS3 = 1, PASTL0 = 1}

-- The model's defaults: the more exact choices.
M.exact = {ATMOS3 = 0, PASTL0 = 0}

-- A copy of profile `p` with `extra` parameters added (extra wins).
function M.with(p, extra)
  local t = {}
  for k, v in pairs(p) do t[k] = v end
  for k, v in pairs(extra or {}) do t[k] = v end
  return t
end

return M
