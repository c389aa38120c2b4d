-- The F-16 vehicle (models/f16) flown by NASA's control laws (F16_gnc.dml holding a course, FCS = 1):
-- from its trim at the laws' design point (565.7 ft/s, 10,013 ft: alpha 2.3533 deg,
-- elevator -0.7393 deg, power 12.234 %, 287.99 KEAS, what tests/daveml/test_f16.cpp's
-- Newton solve prints), the autopilot is commanded 200 ft higher at the same airspeed and
-- course; the script fails unless after 60 s the altitude is within 5 ft of the command.
-- Run: arfds run scenarios/f16_autopilot.lua --out runs/f16_autopilot
local model = arfds.load("../models/f16/f16.yaml")
local alpha, el, pwr, keas = 2.3533, -0.7393, 12.234, 287.99
local run = model:run{
  name = "f16_autopilot",
  scheme = "RK4",
  steps_per_second = 100,
  params = {
    ["body.ic_lat_gd_deg"] = 0.0, ["body.ic_lon_deg"] = 0.0, ["body.ic_height_ft"] = 10013.0,
    ["body.ic_vn_ft_s"] = 565.7, ["body.ic_ve_ft_s"] = 0.0, ["body.ic_vd_ft_s"] = 0.0,
    ["body.ic_roll_deg"] = 0.0, ["body.ic_pitch_deg"] = alpha, ["body.ic_yaw_deg"] = 0.0,
    FCS = 1, AP_ON = 1, ALT_CMD_FT = 10213.0, KEAS_CMD_KT = keas, COURSE_CMD_DEG = 0.0,
    LONG_STK_TRIM = -el / 25, THROTTLE_TRIM = pwr / 100,
    DESIGN_ALPHA_DEG = alpha, DESIGN_THETA_DEG = alpha, DESIGN_KEAS_KT = keas,
  },
}
run:record{signals = {"body.height_gd_ft", "keas", "body.alpha_deg", "body.pitch_ned_deg", "el", "pwr",
                      "frames.q_n_rad_s"}, every = 0.1}
local result = run:go(60.0)
if (result.steps or 0) == 0 then return result end  -- `arfds check`: nothing was flown
local h = run:get("body.height_gd_ft")
print(string.format("after 60 s: altitude %.1f ft (command 10213), %.2f KEAS", h, run:get("keas")))
if math.abs(h - 10213.0) > 5 then error(string.format("altitude not held: %.1f ft", h)) end
return result
