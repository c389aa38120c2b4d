-- Round-off sensitivity of the nominal (the listing profile): 12 runs whose initial state is
-- moved by ~1e-11 relative (a few micrometres of altitude, 1e-10 deg of angle), and 4 more
-- with the initial altitude moved by 0.5 and 1 cm, and 12 moved by 1-4 units in the last place. Prints the mean, standard deviation and
-- range of every phase change time and of the interface metrics over the 12; the spread
-- sets lib/tolerances.lua baseline (docs/regression.md, docs/verification.md).
--   arfds run scenarios/regression/_roundoff_ensemble.lua --out /tmp/ensemble --no-plot
local metrics = require "lib.metrics"
local profiles = require "lib.profiles"
local model = arfds.load("../../models/orbiter/orbiter.yaml")
local ensemble = {
  {name = "ref", params = {}},
  {name = "haic_p", params = {HAIC = 400000.00001}}, {name = "haic_m", params = {HAIC = 399999.99999}},
  {name = "vic_p", params = {VIC = 26046.0000003}}, {name = "vic_m", params = {VIC = 26045.9999997}},
  {name = "phi_p", params = {PHIDGIC = -15.0000000002}}, {name = "phi_m", params = {PHIDGIC = -14.9999999998}},
  {name = "alp_p", params = {ALPDGIC = 34.2500000003}}, {name = "alp_m", params = {ALPDGIC = 34.2499999997}},
  {name = "gam_p", params = {GAMDGIC = -0.840000000001}}, {name = "gam_m", params = {GAMDGIC = -0.839999999999}},
  {name = "lon_p", params = {RLONDIC = 17.2000000002}},
}
local centimetre = {  -- 1 cm = 0.0328084 ft
  {name = "h_m1cm", params = {HAIC = 400000 - 0.0328084}}, {name = "h_m05cm", params = {HAIC = 400000 - 0.0164042}},
  {name = "h_p05cm", params = {HAIC = 400000 + 0.0164042}}, {name = "h_p1cm", params = {HAIC = 400000 + 0.0328084}},
}
-- Round-off proper: HAIC, VIC and GAMDGIC moved by 1 and 4 units in the last place (2^-52
-- relative, rounded), the size of one rounding difference of a libm or compiler.
local function ulps(x, k) return x + k * math.abs(x) * 2^-52 end
local ulp = {}
for _, k in ipairs({1, -1, 4, -4}) do
  ulp[#ulp + 1] = {name = "haic_ulp" .. k, params = {HAIC = ulps(400000, k)}}
  ulp[#ulp + 1] = {name = "vic_ulp" .. k, params = {VIC = ulps(26046, k)}}
  ulp[#ulp + 1] = {name = "gam_ulp" .. k, params = {GAMDGIC = ulps(-0.84, k)}}
end
local function fly(c)
  local run = metrics.entry_run(model, {name = c.name, steps_per_second = 25, scheme = "RK2",
                                        params = profiles.with(profiles.listing, c.params)})
  local tr = metrics.track(run, 25)
  return tr:finish(run:go(metrics.T_MAX))
end
local out = {}
for _, c in ipairs(ensemble) do out[c.name] = fly(c) end
for _, c in ipairs(centimetre) do out[c.name] = fly(c) end
for _, c in ipairs(ulp) do out[c.name] = fly(c) end

local keys = {"phase.t_change.1", "phase.t_change.2", "phase.t_change.3", "phase.t_change.4",
              "interface.t_s", "interface.h_ft", "interface.range_nmi", "rcs_fuel_lb",
              "peak.qbar_psf", "peak.shr_btu_ft2_s", "peak.abs_beta_deg", "saturation.any_s",
              "saturation.left_elevon_s", "saturation.right_elevon_s", "saturation.rudder_s"}
local stats = {}
print(string.format("%-26s %14s %10s %14s %14s %10s   (%d runs)", "metric", "mean", "std", "min", "max",
                    "max|x-ref|", #ensemble))
for _, k in ipairs(keys) do
  local n, sum, lo, hi, dev = 0, 0.0, math.huge, -math.huge, 0.0
  for _, c in ipairs(ensemble) do
    local v = out[c.name][k]
    n, sum, lo, hi = n + 1, sum + v, math.min(lo, v), math.max(hi, v)
    dev = math.max(dev, math.abs(v - out.ref[k]))
  end
  local mean, ss = sum / n, 0.0
  for _, c in ipairs(ensemble) do ss = ss + (out[c.name][k] - mean) ^ 2 end
  local std = math.sqrt(ss / (n - 1))
  stats[k] = {mean = mean, std = std, min = lo, max = hi, max_dev = dev}
  print(string.format("%-26s %14.6g %10.3g %14.6g %14.6g %10.3g", k, mean, std, lo, hi, dev))
end
print(string.format("initial state moved by 1-4 ulp (%d runs), max|x-ref|:", #ulp))
for _, k in ipairs(keys) do
  local dev = 0.0
  for _, c in ipairs(ulp) do dev = math.max(dev, math.abs(out[c.name][k] - out.ref[k])) end
  stats[k].ulp_max_dev = dev
  print(string.format("  %-26s %10.3g", k, dev))
end
print("initial altitude moved by centimetres (phase change times, s):")
for _, c in ipairs(centimetre) do
  local m = out[c.name]
  print(string.format("  %-8s %9.2f %9.2f %9.2f %9.2f", c.name, m["phase.t_change.1"], m["phase.t_change.2"],
                      m["phase.t_change.3"], m["phase.t_change.4"]))
end
out.stats = stats
return out
