-- Regression case: lateral c.g. offsets YOFF = 0.5 ft and 1.0 ft (nominal 0.125 ft, 1.5 in right).
-- The offset gives a rolling moment L_off = -YOFF*F_Z (aero_forces, listing "-(YOFF*FZ-ZOFF*FY)");
-- the up-down counter (figure B4) must trim the aileron against it: DELANUD settles non-zero
-- with Cl_da*DELANUD of the sign opposite to L_off. Checked from first principles here (not
-- only against the baseline), as the mean over 800-1600 s (q-bar 40-170 psf) of
--   moment_ratio = (q S b GCLDA Cl_da DELANUD) / L_off           (must be < 0)
-- YOFF = 1.0 ft needs more than the counter's +-5 deg authority (listing 004674-004703): it
-- sits at the limit and the RCS carries the rest (the fuel shows it); 0.5 ft is within it.
local entry = require "lib.entry"
local metrics = require "lib.metrics"
local check = require "lib.check"
local tol = require "lib.tolerances"

local S_FT2, SPAN_FT = 2690.0, 78.056666667   -- models/orbiter/data/vehicle.yaml
local T0, T1 = 800, 1600
local model = arfds.load(entry.MODEL)
local all, asserts = {}, {}
for _, yoff in ipairs({0.5, 1.0}) do
  local name = string.format("yoff_%g", yoff)
  local acc = {trim = 0, off = 0, ud = 0, n = 0, ud_min = math.huge, ud_max = -math.huge}
  local m, first = entry.fly(model, {name = name, params = {YOFF = yoff}, setup = function(run)
    run:every(1.0, function(r)
      local t = r:time()
      if t < T0 or t > T1 then return end
      local ud = r:get("autopilot.up_down_counter.delanud.y")
      acc.trim = acc.trim + r:get("qbar_psf") * S_FT2 * SPAN_FT * r:get("db.CLDA") * ud
      acc.off = acc.off - yoff * r:get("aero.Fz")
      acc.ud, acc.n = acc.ud + ud, acc.n + 1
      acc.ud_min, acc.ud_max = math.min(acc.ud_min, ud), math.max(acc.ud_max, ud)
    end)
  end})
  m["trim.delanud_mean_deg"] = acc.ud / acc.n
  m["trim.delanud_min_deg"], m["trim.delanud_max_deg"] = acc.ud_min, acc.ud_max
  m["trim.moment_ratio"] = acc.trim / acc.off      -- GCLDA = 1 in these runs
  metrics.prefixed(name, m, all)
  entry.append(asserts, first)
  asserts[#asserts + 1] = {name .. "/trim.moment_ratio < 0", m["trim.moment_ratio"] < 0,
    string.format("aileron trim moment / offset moment = %.3f (must oppose: < 0)", m["trim.moment_ratio"])}
  asserts[#asserts + 1] = {name .. "/trim.delanud_mean_deg non-zero", math.abs(m["trim.delanud_mean_deg"]) > 0.1,
    string.format("mean DELANUD %.3f deg over %d-%d s", m["trim.delanud_mean_deg"], T0, T1)}
end
local t = {}
for k, v in pairs(tol.baseline) do t[k] = v end
t["trim.moment_ratio"] = {abs = 0.02}
return check.run("cg_offset", all, t, nil, asserts)
