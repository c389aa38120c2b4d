diagram: brick
doc: >
  NASA's tumbling brick (the NESC check cases' brick, NASA/TM-2015-218675) built from its
  DAVE-ML files: brick_inertia.dml gives the mass and inertia, read as signals by the rigid
  body; brick_aero.dml gives the reference area and lengths, a constant CD and the damping
  moment coefficients from the body rates relative to the air (the Earth: still air). Forces: drag along the air-relative velocity;
  moments L = qbar S b Cl, M = qbar S c Cm, N = qbar S b Cn about the CG (the file's
  reference point is the CG: brick_inertia.dml's DXCG..DZCG are 0). AERO scales all of it
  (0: the torque-free brick of NESC Atmos_02). The airspeed the rate terms divide by is at
  least 0.001 ft/s (the brick starts at rest). Rotating WGS-84 Earth, J2 gravity, 1962 U.S.
  Standard Atmosphere, still air; initial state from the body.ic_* parameters.
  Files copied unchanged from NASA (nasa/simupy-flight NESC_data/All_models).
parameters:
  AERO: {value: 1.0, unit: "-", doc: "scale on every aerodynamic force and moment (0 = none)"}
blocks:
  - name: inertia
    type: daveml
    params: {file: brick_inertia.dml}
  - name: v_floor
    type: constant
    params: {value: 0.001}
  - name: vrw
    type: max
    inputs: [body.V_ft_s, v_floor]
  - name: aero
    type: daveml
    params: {file: brick_aero.dml}
    inputs: {VRW: vrw, PB: frames.p_e_rad_s, QB: frames.q_e_rad_s, RB: frames.r_e_rad_s}
  - name: frames                        # Earth-relative rates (= air-relative: still air), flight path
    type: local_frame_kinematics
    inputs: {p_rad_s: body.p_rad_s, q_rad_s: body.q_rad_s, r_rad_s: body.r_rad_s,
             lat_gd_deg: body.lat_gd_deg, lon_deg: body.lon_deg, height_ft: body.height_gd_ft,
             vn_ft_s: body.vn_ft_s, ve_ft_s: body.ve_ft_s, vd_ft_s: body.vd_ft_s,
             roll_deg: body.roll_ned_deg, pitch_deg: body.pitch_ned_deg, yaw_deg: body.yaw_ned_deg}
  - name: body
    type: rigid_body_6dof
    inputs: {Fx_lbf: fx, Fy_lbf: fy, Fz_lbf: fz, L_ftlbf: roll_moment, M_ftlbf: pitch_moment, N_ftlbf: yaw_moment,
             mass_slug: inertia.XMASS, Ixx_slugft2: inertia.XIXX, Iyy_slugft2: inertia.XIYY,
             Izz_slugft2: inertia.XIZZ, Ixy_slugft2: inertia.XIXY, Ixz_slugft2: inertia.XIZX,
             Iyz_slugft2: inertia.XIYZ}
    params: {initial_conditions: geodetic_ned, earth: wgs84}
  - name: atm
    type: atmosphere_1962
    inputs: {altitude_ft: body.height_gd_ft}
  - name: airdata
    type: air_data
    inputs: {V_ft_s: body.V_ft_s, rho_slug_ft3: atm.rho_slug_ft3, a_ft_s: atm.a_ft_s, mu_slug_ft_s: atm.mu_slug_ft_s}
    params: {RNREF: 0.66667}
  - name: qs                            # AERO * qbar * S, lbf
    type: product
    inputs: [aero_scale, airdata.qbar_lbf_ft2, aero.SWING]
  - name: aero_scale
    type: constant
    params: {value: AERO}
  - name: fx
    type: expression
    inputs: {qs: qs, CD: aero.CD, u: body.ub_ft_s, V: body.V_ft_s}
    params: {expr: "V > 0 ? -qs*CD*u/V : 0"}
    units: {y: lbf}
  - name: fy
    type: expression
    inputs: {qs: qs, CD: aero.CD, v: body.vb_ft_s, V: body.V_ft_s}
    params: {expr: "V > 0 ? -qs*CD*v/V : 0"}
    units: {y: lbf}
  - name: fz
    type: expression
    inputs: {qs: qs, CD: aero.CD, w: body.wb_ft_s, V: body.V_ft_s}
    params: {expr: "V > 0 ? -qs*CD*w/V : 0"}
    units: {y: lbf}
  - name: roll_moment
    type: product
    inputs: [qs, aero.BSPAN, aero.Cl]
  - name: pitch_moment
    type: product
    inputs: [qs, aero.CBAR, aero.Cm]
  - name: yaw_moment
    type: product
    inputs: [qs, aero.BSPAN, aero.Cn]
