-- NESC 6-DOF check case Atmos_02_TumblingBrickNoDamping (NASA/TM-2015-218675; /work/shared/reference/nesc/CASES.md).
-- Torque-free tumbling brick, no aerodynamics, rotating WGS-84 Earth.
-- The case's data (its single source): CASES.md section 5 (Atmos_02) for the initial
-- conditions and run length (checked there against the first row of the NASA CSVs), section 3
-- for the vehicle, 2.4 for the Earth, 2.3 for the conventions.
-- Run: arfds run scenarios/nesc/atmos_02.lua --out runs/nesc/atmos_02
-- Judge: python3 /work/shared/reference/nesc/compare.py \
--   /work/shared/reference/nesc/Atmos_02_TumblingBrickNoDamping/Atmos_02_sim_05.csv runs/nesc/atmos_02/Atmos_02_TumblingBrickNoDamping/record.csv
local nesc = require "nesc_case"
return nesc.run{
  name = "Atmos_02_TumblingBrickNoDamping",
  earth = "wgs84",
  vehicle = {
    mass_slug = 0.155404754,
    ixx = 0.00189422, iyy = 0.006211019, izz = 0.007194665,  -- slug ft^2
    ixy = 0.0, ixz = 0.0, iyz = 0.0,
    area_ft2 = 0.22222,
    cd = 0.0,                     -- drag only, along the air-relative velocity
  },
  initial = {                                  -- CASES.md 2.3 conventions
    lat_gd_deg = 0.0, lon_deg = 0.0, height_ft = 30000.0,
    v_ned_ft_s = {0.0, 0.0, 0.0},      -- Earth-relative, geodetic NED
    roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0,
    p_deg_s = 10.0, q_deg_s = 20.0, r_deg_s = 30.0,  -- inertial body rates
  },
  duration_s = 30.0,
  steps_per_second = 100,                      -- RK4 at 0.01 s (the Core tool's choice, CASES.md 2.1)
  log_every_s = 0.01,                        -- every step: sim_05's 100 Hz grid
}
