-- NESC 6-DOF check case Atmos_01_DroppedSphere (NASA/TM-2015-218675; /work/shared/reference/nesc/CASES.md).
-- Dragless sphere over the rotating WGS-84 Earth, J2 gravity.
-- The case's data (its single source): CASES.md section 5 (Atmos_01) for the initial
-- conditions and run length (checked there against the first row of the NASA CSVs), section 3
-- for the vehicle, 2.4 for the Earth, 2.3 for the conventions.
-- Run: arfds run scenarios/nesc/atmos_01.lua --out runs/nesc/atmos_01
-- Judge: python3 /work/shared/reference/nesc/compare.py \
--   /work/shared/reference/nesc/Atmos_01_DroppedSphere/Atmos_01_sim_05.csv runs/nesc/atmos_01/Atmos_01_DroppedSphere/record.csv
local nesc = require "nesc_case"
return nesc.run{
  name = "Atmos_01_DroppedSphere",
  earth = "wgs84",
  vehicle = {
    mass_slug = 1.0,
    ixx = 3.6, iyy = 3.6, izz = 3.6,  -- slug ft^2
    ixy = 0.0, ixz = 0.0, iyz = 0.0,
    area_ft2 = 0.1963495,
    cd = 0.0,                     -- drag only, along the air-relative velocity
  },
  initial = {                                  -- CASES.md 2.3 conventions
    lat_gd_deg = 0.0, lon_deg = 0.0, height_ft = 30000.0,
    v_ned_ft_s = {0.0, 0.0, 0.0},      -- Earth-relative, geodetic NED
    roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0,
    p_deg_s = 0.0, q_deg_s = 0.0, r_deg_s = 0.0,  -- inertial body rates
  },
  duration_s = 30.0,
  steps_per_second = 100,                      -- RK4 at 0.01 s (the Core tool's choice, CASES.md 2.1)
  log_every_s = 0.01,                        -- every step: sim_05's 100 Hz grid
}
