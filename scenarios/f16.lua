-- The F-16 vehicle (models/f16: NASA's DAVE-ML F-16) in wings-level flight northward at
-- 500 ft/s, 10,000 ft, from its trim (alpha = pitch 3.4136 deg, elevator -0.6524 deg, power
-- 10.899 %: what tests/daveml/test_f16.cpp's Newton solve on the diagram's forces prints),
-- then a 1-deg elevator doublet at 2 s (no control laws: the open-loop airframe).
-- Run: arfds run scenarios/f16.lua --out runs/f16
local model = arfds.load("../models/f16/f16.yaml")
local run = model:run{
  name = "f16_doublet",
  scheme = "RK4",
  steps_per_second = 100,
  params = {
    ["body.ic_lat_gd_deg"] = 0.0, ["body.ic_lon_deg"] = 0.0, ["body.ic_height_ft"] = 10000.0,
    ["body.ic_vn_ft_s"] = 500.0, ["body.ic_ve_ft_s"] = 0.0, ["body.ic_vd_ft_s"] = 0.0,
    ["body.ic_roll_deg"] = 0.0, ["body.ic_pitch_deg"] = 3.4136, ["body.ic_yaw_deg"] = 0.0,
    EL_DEG = -0.6524, PWR_PCT = 10.899,
  },
}
run:at(2.0, function(r) r:override("el", -0.6524 - 1.0) end)
run:at(2.5, function(r) r:override("el", -0.6524 + 1.0) end)
run:at(3.0, function(r) r:release("el") end)
run:record{signals = {"body.alpha_deg", "body.V_ft_s", "body.height_gd_ft", "body.pitch_ned_deg", "frames.q_n_rad_s",
                      "frames.gamma_gd_deg", "engine.FEX", "el"}, every = 0.05}
return run:go(6.0)
