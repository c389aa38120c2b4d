# NESC 6-DOF check case Atmos_01_DroppedSphere (NASA/TM-2015-218675; /work/shared/reference/nesc/CASES.md).
# Dragless sphere over the rotating WGS-84 Earth, J2 gravity.
# Read by tests/physics/test_nesc.cpp; written so it can become a scenario.
case: Atmos_01_DroppedSphere
reference_dir: nesc/Atmos_01_DroppedSphere         # under /work/shared/reference
reference: Atmos_01_sim_05.csv
earth: wgs84
vehicle:
  mass_slug: 1.0
  inertia_slug_ft2: {ixx: 3.6, iyy: 3.6, izz: 3.6, ixy: 0.0, ixz: 0.0, iyz: 0.0}
  reference_area_ft2: 0.1963495
  drag_coefficient: 0.0         # drag only, along the air-relative velocity
initial:                         # CASES.md 2.3 conventions
  lat_gd_deg: 0.0
  lon_deg: 0.0
  height_ft: 30000.0
  v_ned_ft_s: [0.0, 0.0, 0.0]
  roll_deg: 0.0
  pitch_deg: 0.0
  yaw_deg: 0.0
  p_deg_s: 0.0                  # inertial body rates
  q_deg_s: 0.0
  r_deg_s: 0.0
atmosphere: us1962              # = US 1976 below 51 km geopotential; still air
run: {duration_s: 30.0, step_s: 0.01, integrator: rk4, log_every_s: 0.01}
