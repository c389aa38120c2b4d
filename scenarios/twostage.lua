-- NASA's two-stage rocket (models/twostage, from its DAVE-ML files) launched east from
-- 28.5 deg N, 80.6 deg W along its pitch program, separating 22.6 s after stage-1 burnout (at
-- 60.0 s) onto the upper stage's own aerodynamic data; flown to 300 s (both
-- stages burnt out at 37.4 s and 121.2 s). At the end the script computes the orbit from
-- the inertial position and velocity (WGS-84 mu) and fails unless the perigee is above
-- 100 km.
-- Run: arfds run scenarios/twostage.lua --out runs/twostage
local model = arfds.load("../models/twostage/twostage.yaml")
local run = model:run{
  name = "twostage_ascent",
  scheme = "RK4",
  steps_per_second = 50,
  params = {
    ["body.ic_lat_gd_deg"] = 28.5, ["body.ic_lon_deg"] = -80.6, ["body.ic_height_ft"] = 10.0,
    ["body.ic_vn_ft_s"] = 0.0, ["body.ic_ve_ft_s"] = 0.0, ["body.ic_vd_ft_s"] = 0.0,
    ["body.ic_roll_deg"] = 0.0, ["body.ic_pitch_deg"] = 89.5, ["body.ic_yaw_deg"] = 90.0,
    ["body.ic_p_deg_s"] = 0.0, ["body.ic_q_deg_s"] = 0.0, ["body.ic_r_deg_s"] = 0.0,
  },
}
run:record{signals = {"body.height_gd_ft", "body.V_ft_s", "body.pitch_ned_deg", "pitch_cmd", "inertia.XMASS",
                      "used1_kg", "used2_kg", "prop.thrust", "frames.gamma_gd_deg", "staged"}, every = 0.1}
local result = run:go(300.0)
if (result.steps or 0) == 0 then return result end  -- `arfds check`: nothing was flown
local x, y, z = run:get("body.x_ft"), run:get("body.y_ft"), run:get("body.z_ft")
local vx, vy, vz = run:get("body.vx_ft_s"), run:get("body.vy_ft_s"), run:get("body.vz_ft_s")
local mu, re = 1.407644175720511e16, 20925646.32546            -- WGS-84, ft^3/s^2 and ft
local r = math.sqrt(x * x + y * y + z * z)
local v2 = vx * vx + vy * vy + vz * vz
local hx, hy, hz = y * vz - z * vy, z * vx - x * vz, x * vy - y * vx
local h2 = hx * hx + hy * hy + hz * hz
local energy = v2 / 2 - mu / r
local a = -mu / (2 * energy)
local e = math.sqrt(math.max(0, 1 + 2 * energy * h2 / (mu * mu)))
local perigee_km, apogee_km = (a * (1 - e) - re) * 0.3048 / 1000, (a * (1 + e) - re) * 0.3048 / 1000
print(string.format("orbit: perigee %.1f km, apogee %.1f km (above the equatorial radius); mass %.0f kg",
                    perigee_km, apogee_km, run:get("inertia.XMASS")))
run:log("orbit", {perigee_km = perigee_km, apogee_km = apogee_km})
if not (perigee_km > 100) then error(string.format("not in orbit: perigee %.1f km", perigee_km)) end
return result
