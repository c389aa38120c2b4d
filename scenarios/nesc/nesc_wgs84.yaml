diagram: nesc_wgs84
doc: >
  NESC atmospheric check cases (NASA/TM-2015-218675, /work/shared/reference/nesc/CASES.md)
  over the rotating WGS-84 ellipsoid with J2 gravitation (CASES.md 2.4, 2.5): Atmos_01, 02, 06. A rigid body started in the NESC convention (section 2.3: geodetic position,
  Earth-relative NED velocity, Euler angles from geodetic NED, inertial body rates) with the
  drag-only aerodynamics and atmosphere of nesc_air.yaml. Mass, inertia, CD, S and the initial
  state are run parameters, set by the scenarios atmos_0N.lua.
blocks:
  - name: body
    type: rigid_body_6dof
    inputs: {Fx_lbf: air.Fx_lbf, Fy_lbf: air.Fy_lbf, Fz_lbf: air.Fz_lbf,
             L_ftlbf: air.moment_ftlbf, M_ftlbf: air.moment_ftlbf, N_ftlbf: air.moment_ftlbf}
    # WEIGHT in lbm (mass = WEIGHT/32.174 slug); inertia in slug ft^2 (the sphere of CASES.md 3)
    params: {initial_conditions: geodetic_ned, earth: wgs84,
             WEIGHT: 32.174, EX: 3.6, EY: 3.6, EZ: 3.6}
subsystems:
  - name: air
    file: nesc_air.yaml
    inputs: {height_ft: body.height_gd_ft, V_ft_s: body.V_ft_s, u_ft_s: body.ub_ft_s,
             v_ft_s: body.vb_ft_s, w_ft_s: body.wb_ft_s, vd_ft_s: body.vd_ft_s}
