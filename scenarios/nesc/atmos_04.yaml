# NESC 6-DOF check case Atmos_04_DroppedSphereRoundNonRotation (NASA/TM-2015-218675; /work/shared/reference/nesc/CASES.md).
# Sphere with drag over a round, non-rotating Earth, inverse-square gravity.
# Read by tests/physics/test_nesc.cpp; written so it can become a scenario.
case: Atmos_04_DroppedSphereRoundNonRotation
reference_dir: nesc/Atmos_04_DroppedSphereRoundNonRotation         # under /work/shared/reference
reference: Atmos_04_sim_05.csv
earth: nesc_round_nonrotating
vehicle:
  mass_slug: 1.0
  inertia_slug_ft2: {ixx: 3.6, iyy: 3.6, izz: 3.6, ixy: 0.0, ixz: 0.0, iyz: 0.0}
  reference_area_ft2: 0.1963495
  drag_coefficient: 0.1         # drag only, along the air-relative velocity
initial:                         # CASES.md 2.3 conventions
  lat_gd_deg: 0.0
  lon_deg: 0.0
  height_ft: 30000.0
  v_ned_ft_s: [0.0, 0.0, 0.0]
  roll_deg: 0.0
  pitch_deg: 0.0
  yaw_deg: 0.0
  p_deg_s: 10.0                  # inertial body rates
  q_deg_s: 20.0
  r_deg_s: 30.0
atmosphere: us1962              # = US 1976 below 51 km geopotential; still air
run: {duration_s: 30.0, step_s: 0.01, integrator: rk4, log_every_s: 0.01}
