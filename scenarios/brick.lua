-- The brick vehicle (models/brick: NASA's DAVE-ML brick) tumbling from rest at 30,000 ft with
-- body rates (10, 20, 30) deg/s and no aerodynamics (AERO = 0): the conditions of NESC check
-- case Atmos_02 (NASA/TM-2015-218675; /work/shared/reference/nesc/CASES.md section 5),
-- recorded in the NESC CSV layout for /work/shared/reference/nesc/compare.py.
-- Run: arfds run scenarios/brick.lua --out runs/brick
local model = arfds.load("../models/brick/brick.yaml")
local run = model:run{
  name = "brick_tumble",
  scheme = "RK4",
  steps_per_second = 100,
  params = {
    AERO = 0.0,
    ["body.ic_lat_gd_deg"] = 0.0, ["body.ic_lon_deg"] = 0.0, ["body.ic_height_ft"] = 30000.0,
    ["body.ic_vn_ft_s"] = 0.0, ["body.ic_ve_ft_s"] = 0.0, ["body.ic_vd_ft_s"] = 0.0,
    ["body.ic_roll_deg"] = 0.0, ["body.ic_pitch_deg"] = 0.0, ["body.ic_yaw_deg"] = 0.0,
    ["body.ic_p_deg_s"] = 10.0, ["body.ic_q_deg_s"] = 20.0, ["body.ic_r_deg_s"] = 30.0,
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
  {"aero_bodyForce_lbf_X", "fx"}, {"aero_bodyForce_lbf_Y", "fy"}, {"aero_bodyForce_lbf_Z", "fz"},
  {"aero_bodyMoment_ftlbf_L", "roll_moment"}, {"aero_bodyMoment_ftlbf_M", "pitch_moment"},
  {"aero_bodyMoment_ftlbf_N", "yaw_moment"},
  {"mach", "airdata.mach"}, {"dynamicPressure_lbf_ft2", "airdata.qbar_lbf_ft2"},
  -- frames (not NESC columns; compare.py ignores them)
  {"p_e_rad_s", "frames.p_e_rad_s"}, {"q_e_rad_s", "frames.q_e_rad_s"}, {"r_e_rad_s", "frames.r_e_rad_s"},
  {"p_n_rad_s", "frames.p_n_rad_s"}, {"q_n_rad_s", "frames.q_n_rad_s"}, {"r_n_rad_s", "frames.r_n_rad_s"},
  {"gamma_gd_deg", "frames.gamma_gd_deg"}, {"gamma_gc_deg", "frames.gamma_gc_deg"},
}
local signals, names = {}, {}
for k, c in ipairs(columns) do names[k], signals[k] = c[1], c[2] end
run:record{signals = signals, columns = names, time_column = "time", every = 0.01}
return run:go(30.0)
