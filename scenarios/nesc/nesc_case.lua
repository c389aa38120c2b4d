-- Runs one NESC atmospheric check case (NASA/TM-2015-218675; the catalogue is
-- /work/shared/reference/nesc/CASES.md) through the engine and records it in the NESC CSV
-- layout (CASES.md 2.2), which /work/shared/reference/nesc/compare.py reads directly.
-- Used by atmos_01.lua, atmos_02.lua, atmos_04.lua, atmos_06.lua: each holds its case's data
-- (the single source of it) and calls run(case).
local M = {}

-- Earth model of the case (CASES.md 2.4, 2.5) -> diagram.
local diagrams = {
  wgs84 = "nesc_wgs84.yaml",                          -- rotating ellipsoid, J2 gravitation
  round_nonrotating = "nesc_round_nonrotating.yaml",  -- sphere, inverse-square gravitation
}

-- NESC column (CASES.md 2.2, English units) -> signal. The aero moments are zero (drag only).
local columns = {
  {"eiPosition_ft_X", "body.x_ft"}, {"eiPosition_ft_Y", "body.y_ft"}, {"eiPosition_ft_Z", "body.z_ft"},
  {"gePosition_ft_X", "body.ecef_x_ft"}, {"gePosition_ft_Y", "body.ecef_y_ft"}, {"gePosition_ft_Z", "body.ecef_z_ft"},
  {"eiVelocity_ft_s_X", "body.vx_ft_s"}, {"eiVelocity_ft_s_Y", "body.vy_ft_s"}, {"eiVelocity_ft_s_Z", "body.vz_ft_s"},
  {"feVelocity_ft_s_X", "body.vn_ft_s"}, {"feVelocity_ft_s_Y", "body.ve_ft_s"}, {"feVelocity_ft_s_Z", "body.vd_ft_s"},
  {"altitudeMsl_ft", "body.height_gd_ft"},
  {"longitude_deg", "body.lon_deg"}, {"latitude_deg", "body.lat_gd_deg"},
  {"localGravity_ft_s2", "body.gravity_ft_s2"},
  {"eulerAngle_deg_Yaw", "body.yaw_ned_deg"}, {"eulerAngle_deg_Pitch", "body.pitch_ned_deg"},
  {"eulerAngle_deg_Roll", "body.roll_ned_deg"},
  {"bodyAngularRateWrtEi_deg_s_Roll", "body.p_deg_s"}, {"bodyAngularRateWrtEi_deg_s_Pitch", "body.q_deg_s"},
  {"bodyAngularRateWrtEi_deg_s_Yaw", "body.r_deg_s"},
  {"altitudeRateWrtMsl_ft_min", "air.hdot_ft_min"},
  {"speedOfSound_ft_s", "air.a_ft_s"}, {"airDensity_slug_ft3", "air.rho_slug_ft3"},
  {"ambientPressure_lbf_ft2", "air.p_lbf_ft2"}, {"ambientTemperature_dgR", "air.T_R"},
  {"aero_bodyForce_lbf_X", "air.Fx_lbf"}, {"aero_bodyForce_lbf_Y", "air.Fy_lbf"}, {"aero_bodyForce_lbf_Z", "air.Fz_lbf"},
  {"aero_bodyMoment_ftlbf_L", "air.moment_ftlbf"}, {"aero_bodyMoment_ftlbf_M", "air.moment_ftlbf"},
  {"aero_bodyMoment_ftlbf_N", "air.moment_ftlbf"},
  {"mach", "air.mach"}, {"dynamicPressure_lbf_ft2", "air.qbar_lbf_ft2"}, {"trueAirspeed_nmi_h", "air.tas_kt"},
}

local LBM_PER_SLUG = 32.174  -- the block's WEIGHT is in lbm (mass = WEIGHT/32.174 slug)

-- case = {name, earth, vehicle = {mass_slug, ixx, iyy, izz, ixy, ixz, iyz (slug ft^2),
-- area_ft2, cd}, initial = {lat_gd_deg, lon_deg, height_ft, v_ned_ft_s = {n, e, d}, roll_deg,
-- pitch_deg, yaw_deg, p_deg_s, q_deg_s, r_deg_s}, duration_s, steps_per_second, log_every_s}
function M.run(case)
  local file = diagrams[case.earth] or error("unknown earth '" .. tostring(case.earth) .. "'")
  local model = arfds.load(file)
  local v, i = case.vehicle, case.initial
  local run = model:run{
    name = case.name,
    scheme = "RK4",
    steps_per_second = case.steps_per_second,
    params = {
      ["body.WEIGHT"] = v.mass_slug * LBM_PER_SLUG,
      ["body.EX"] = v.ixx, ["body.EY"] = v.iyy, ["body.EZ"] = v.izz,
      ["body.EXY"] = v.ixy, ["body.EXZ"] = v.ixz, ["body.EYZ"] = v.iyz,
      S_REF_ft2 = v.area_ft2, CD = v.cd,
      ["body.ic_lat_gd_deg"] = i.lat_gd_deg, ["body.ic_lon_deg"] = i.lon_deg,
      ["body.ic_height_ft"] = i.height_ft,
      ["body.ic_vn_ft_s"] = i.v_ned_ft_s[1], ["body.ic_ve_ft_s"] = i.v_ned_ft_s[2],
      ["body.ic_vd_ft_s"] = i.v_ned_ft_s[3],
      ["body.ic_roll_deg"] = i.roll_deg, ["body.ic_pitch_deg"] = i.pitch_deg,
      ["body.ic_yaw_deg"] = i.yaw_deg,
      ["body.ic_p_deg_s"] = i.p_deg_s, ["body.ic_q_deg_s"] = i.q_deg_s, ["body.ic_r_deg_s"] = i.r_deg_s,
    },
  }
  local signals, names = {}, {}
  for k, c in ipairs(columns) do
    names[k], signals[k] = c[1], c[2]
  end
  run:record{signals = signals, columns = names, time_column = "time", every = case.log_every_s}
  local result = run:go(case.duration_s)
  result.case = case.name
  return result
end

return M
