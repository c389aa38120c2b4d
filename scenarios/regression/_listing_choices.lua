-- What each of the listing's choices changes in the nominal: the nominal flown with the model's
-- defaults (exact), with each listing choice alone, and with the listing profile (both).
-- Prints one row per metric (docs/verification.md, "The listing profile and the exact choices").
--   arfds run scenarios/regression/_listing_choices.lua --out /tmp/choices --no-plot
local metrics = require "lib.metrics"
local profiles = require "lib.profiles"
local model = arfds.load("../../models/orbiter/orbiter.yaml")
local variants = {
  {name = "exact", params = profiles.exact},
  {name = "atmos3", params = profiles.with(profiles.exact, {ATMOS3 = 1})},
  {name = "pastl0", params = profiles.with(profiles.exact, {PASTL0 = 1})},
  {name = "listing", params = profiles.listing},
}
local out = {}
for _, v in ipairs(variants) do
  local run = metrics.entry_run(model, {name = v.name, steps_per_second = 25, scheme = "RK2", params = v.params})
  -- the first step's elevon rate (the listing's one-step kick): ELERL after step 1
  local tr = metrics.track(run, 25)
  out[v.name] = tr:finish(run:go(metrics.T_MAX))
end
local keys = {"interface.t_s", "interface.h_ft", "interface.range_nmi", "rcs_fuel_lb", "peak.qbar_psf",
              "peak.shr_btu_ft2_s", "peak.abs_beta_deg", "phase.t_change.1", "phase.t_change.2",
              "phase.t_change.3", "phase.t_change.4", "saturation.any_s", "interface.delanud_deg"}
print(string.format("%-22s %12s %12s %12s %12s", "metric", "exact", "ATMOS3=1", "PASTL0=1", "listing"))
for _, k in ipairs(keys) do
  print(string.format("%-22s %12.4f %12.4f %12.4f %12.4f", k, out.exact[k], out.atmos3[k], out.pastl0[k], out.listing[k]))
end
return out
