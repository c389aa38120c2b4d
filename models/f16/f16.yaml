diagram: f16
doc: >
  NASA's F-16 (Stevens & Lewis data as NASA's DAVE-ML files give it) built from F16_aero.dml,
  F16_prop.dml and F16_inertia.dml: the aerodynamic coefficients in body axes from airspeed,
  alpha, beta, body rates relative to the Earth and the three surfaces; the engine thrust
  from the power lever, altitude and Mach; mass and inertia, and the CG's offset from the
  aerodynamic reference (35 % MAC) from CG_PCT, which moment_transfer applies. Controls are
  run parameters (no control laws). Rotating WGS-84 Earth, J2 gravity, 1962 U.S. Standard
  Atmosphere, still air; initial state from the body.ic_* parameters. Files copied unchanged
  from NASA (nasa/simupy-flight NESC_data/All_models).
parameters:
  EL_DEG: {value: 0.0, unit: deg, doc: "elevator, trailing edge down positive"}
  AIL_DEG: {value: 0.0, unit: deg, doc: "aileron"}
  RDR_DEG: {value: 0.0, unit: deg, doc: "rudder"}
  PWR_PCT: {value: 20.0, unit: "-", doc: "power lever angle, percent (50 = military, 100 = afterburner)"}
  CG_PCT: {value: 35.0, unit: "-", doc: "CG position, percent of the mean aerodynamic chord"}
blocks:
  - {name: el, type: constant, params: {value: EL_DEG}}
  - {name: ail, type: constant, params: {value: AIL_DEG}}
  - {name: rdr, type: constant, params: {value: RDR_DEG}}
  - {name: pwr, type: constant, params: {value: PWR_PCT}}
  - {name: cg, type: constant, params: {value: CG_PCT}}
  - name: inertia
    type: daveml
    params: {file: F16_inertia.dml}
    inputs: {CG_PCT_MAC: cg}
  - name: frames
    type: local_frame_kinematics
    inputs: {p_rad_s: body.p_rad_s, q_rad_s: body.q_rad_s, r_rad_s: body.r_rad_s,
             lat_gd_deg: body.lat_gd_deg, lon_deg: body.lon_deg, height_ft: body.height_gd_ft,
             vn_ft_s: body.vn_ft_s, ve_ft_s: body.ve_ft_s, vd_ft_s: body.vd_ft_s,
             roll_deg: body.roll_ned_deg, pitch_deg: body.pitch_ned_deg, yaw_deg: body.yaw_ned_deg}
  - name: aero
    type: daveml
    params: {file: F16_aero.dml}
    inputs: {vt: body.V_ft_s, alpha: body.alpha_deg, beta: body.beta_deg,
             p: frames.p_e_rad_s, q: frames.q_e_rad_s, r: frames.r_e_rad_s, el: el, ail: ail, rdr: rdr}
  - name: engine
    type: daveml
    params: {file: F16_prop.dml}
    inputs: {PWR: pwr, ALT: body.height_gd_ft, RMACH: airdata.mach}
  - {name: atm, type: atmosphere_1962, inputs: {altitude_ft: body.height_gd_ft}}
  - name: airdata
    type: air_data
    inputs: {V_ft_s: body.V_ft_s, rho_slug_ft3: atm.rho_slug_ft3, a_ft_s: atm.a_ft_s, mu_slug_ft_s: atm.mu_slug_ft_s}
    params: {RNREF: 11.32}
  - {name: qs, type: product, inputs: [airdata.qbar_lbf_ft2, aero.sref]}
  - {name: fx, type: expression, inputs: {qs: qs, c: aero.cx, t: engine.FEX}, params: {expr: "qs*c + t"}, units: {y: lbf}}
  - {name: fy, type: product, inputs: [qs, aero.cy], units: {y: lbf}}
  - {name: fz, type: product, inputs: [qs, aero.cz], units: {y: lbf}}
  - {name: l_ref, type: product, inputs: [qs, aero.bspan, aero.cl]}
  - {name: m_ref, type: product, inputs: [qs, aero.cbar, aero.cm]}
  - {name: n_ref, type: product, inputs: [qs, aero.bspan, aero.cn]}
  - name: cg_moments
    type: moment_transfer
    inputs: {Fx_lbf: fx, Fy_lbf: fy, Fz_lbf: fz, L_ftlbf: l_ref, M_ftlbf: m_ref, N_ftlbf: n_ref,
             dx_ft: inertia.DXCG, dy_ft: inertia.DYCG, dz_ft: inertia.DZCG}
  - name: body
    type: rigid_body_6dof
    inputs: {Fx_lbf: fx, Fy_lbf: fy, Fz_lbf: fz,
             L_ftlbf: cg_moments.L_ftlbf, M_ftlbf: cg_moments.M_ftlbf, N_ftlbf: cg_moments.N_ftlbf,
             mass_slug: inertia.XMASS, Ixx_slugft2: inertia.XIXX, Iyy_slugft2: inertia.XIYY,
             Izz_slugft2: inertia.XIZZ, Ixy_slugft2: inertia.XIXY, Ixz_slugft2: inertia.XIZX,
             Iyz_slugft2: inertia.XIYZ}
    params: {initial_conditions: geodetic_ned, earth: wgs84, ic_height_ft: 10000, ic_vn_ft_s: 500, ic_pitch_deg: 3}
