-- The cannonball vehicle (models/cannonball: NASA's DAVE-ML sphere) dropped from rest at
-- 30,000 ft over the Equator: the conditions of NESC check case Atmos_06 (NASA/TM-2015-218675;
-- /work/shared/reference/nesc/CASES.md section 5), recorded in the NESC CSV layout so that
-- /work/shared/reference/nesc/compare.py can judge it against the NASA tools.
-- Run: arfds run scenarios/cannonball.lua --out runs/cannonball
local model = arfds.load("../models/cannonball/cannonball.yaml")
local run = model:run{
  name = "cannonball_drop",
  scheme = "RK4",
  steps_per_second = 100,
  params = {
    ["body.ic_lat_gd_deg"] = 0.0, ["body.ic_lon_deg"] = 0.0, ["body.ic_height_ft"] = 30000.0,
    ["body.ic_vn_ft_s"] = 0.0, ["body.ic_ve_ft_s"] = 0.0, ["body.ic_vd_ft_s"] = 0.0,
    ["body.ic_roll_deg"] = 0.0, ["body.ic_pitch_deg"] = 0.0, ["body.ic_yaw_deg"] = 0.0,
    ["body.ic_p_deg_s"] = 0.0, ["body.ic_q_deg_s"] = 0.0, ["body.ic_r_deg_s"] = 0.0,
  },
}
local columns = {
  {"eiPosition_ft_X", "body.x_ft"}, {"eiPosition_ft_Y", "body.y_ft"}, {"eiPosition_ft_Z", "body.z_ft"},
  {"gePosition_ft_X", "body.ecef_x_ft"}, {"gePosition_ft_Y", "body.ecef_y_ft"}, {"gePosition_ft_Z", "body.ecef_z_ft"},
  {"eiVelocity_ft_s_X", "body.vx_ft_s"}, {"eiVelocity_ft_s_Y", "body.vy_ft_s"}, {"eiVelocity_ft_s_Z", "body.vz_ft_s"},
  {"feVelocity_ft_s_X", "body.vn_ft_s"}, {"feVelocity_ft_s_Y", "body.ve_ft_s"}, {"feVelocity_ft_s_Z", "body.vd_ft_s"},
  {"altitudeMsl_ft", "body.height_gd_ft"}, {"longitude_deg", "body.lon_deg"}, {"latitude_deg", "body.lat_gd_deg"},
  {"localGravity_ft_s2", "body.gravity_ft_s2"},
  {"eulerAngle_deg_Yaw", "body.yaw_ned_deg"}, {"eulerAngle_deg_Pitch", "body.pitch_ned_deg"},
  {"eulerAngle_deg_Roll", "body.roll_ned_deg"},
  {"bodyAngularRateWrtEi_deg_s_Roll", "body.p_deg_s"}, {"bodyAngularRateWrtEi_deg_s_Pitch", "body.q_deg_s"},
  {"bodyAngularRateWrtEi_deg_s_Yaw", "body.r_deg_s"},
  {"speedOfSound_ft_s", "atm.a_ft_s"}, {"airDensity_slug_ft3", "atm.rho_slug_ft3"},
  {"ambientPressure_lbf_ft2", "atm.p_lbf_ft2"}, {"ambientTemperature_dgR", "atm.T_R"},
  {"aero_bodyForce_lbf_X", "drag"}, {"aero_bodyForce_lbf_Y", "drag_y"}, {"aero_bodyForce_lbf_Z", "drag_z"},
  {"mach", "airdata.mach"}, {"dynamicPressure_lbf_ft2", "airdata.qbar_lbf_ft2"},
}
local signals, names = {}, {}
for k, c in ipairs(columns) do names[k], signals[k] = c[1], c[2] end
run:record{signals = signals, columns = names, time_column = "time", every = 0.01}
return run:go(30.0)
