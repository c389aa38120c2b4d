-- The F-16 vehicle (models/f16) flown by NASA's guidance and control laws (F16_gnc.dml,
-- FCS = 2): from its trim at the laws' design point (565.7 ft/s, 10,013 ft, the trim
-- f16_autopilot.lua starts from), wings level 3 nmi west of the point where the equator
-- meets the date line and heading south, the file's course guidance flies its circle of
-- 3 nmi radius round that point, counterclockwise seen from above (one circle in about
-- 202 s, banked about 28 deg). The script fails unless after 300 s the airplane is within
-- 5 % of 3 nmi of the point.
-- Run: arfds run scenarios/f16_circle.lua --out runs/f16_circle
local model = arfds.load("../models/f16/f16.yaml")
local alpha, el, pwr, keas = 2.3533, -0.7393, 12.234, 287.99
local run = model:run{
  name = "f16_circle",
  scheme = "RK4",
  steps_per_second = 100,
  params = {
    ["body.ic_lat_gd_deg"] = 0.0, ["body.ic_lon_deg"] = 180.0 - 0.05, ["body.ic_height_ft"] = 10013.0,
    ["body.ic_vn_ft_s"] = -565.7, ["body.ic_yaw_deg"] = 180.0, ["body.ic_pitch_deg"] = alpha,
    FCS = 2, CIRCLE_POLE = 0, AP_ON = 1, ALT_CMD_FT = 10013.0, KEAS_CMD_KT = keas,
    LONG_STK_TRIM = -el / 25, THROTTLE_TRIM = pwr / 100,
    DESIGN_ALPHA_DEG = alpha, DESIGN_THETA_DEG = alpha, DESIGN_KEAS_KT = keas,
  },
}
run:record{signals = {"body.lat_gd_deg", "body.lon_deg", "body.roll_ned_deg", "frames.chi_gd_deg",
                      "body.height_gd_ft", "keas", "ail", "rdr"}, every = 0.5}
-- Strip charts: the bank held near 28 deg left, the course turning through 360 deg in a
-- circle (a track plot would break where the longitude jumps at the date line).
run:report{strip = {{"body.roll_ned_deg", "bank"}, {"frames.chi_gd_deg", "course"},
                    {"body.height_gd_ft", "altitude"}, {"keas", "equivalent airspeed"}}}
local result = run:go(300.0)
if (result.steps or 0) == 0 then return result end  -- `arfds check`: nothing was flown
-- Distance from the point as the file's navigation measures it (60 nmi a degree).
local lat, lon = run:get("body.lat_gd_deg"), run:get("body.lon_deg")
local e = (lon > 0 and lon - 180 or lon + 180) * 60 * math.cos(math.rad(lat))
local r_nmi = math.sqrt(e * e + (lat * 60) ^ 2)
print(string.format("after 300 s: %.3f nmi from the point (circle 3 nmi), bank %.1f deg, %.1f ft, %.2f KEAS",
                    r_nmi, run:get("body.roll_ned_deg"), run:get("body.height_gd_ft"), run:get("keas")))
if math.abs(r_nmi - 3) > 0.15 then error(string.format("off the circle: %.3f nmi from the point", r_nmi)) end
return result
