diagram: f16
doc: >
  NASA's F-16 (Stevens & Lewis data as NASA's DAVE-ML files give it) built from F16_aero.dml,
  F16_prop.dml and F16_inertia.dml: the aerodynamic coefficients in body axes from airspeed,
  alpha, beta, body rates relative to the Earth and the three surfaces; the engine thrust
  from the power lever, altitude and Mach; mass and inertia, and the CG's offset from the
  aerodynamic reference (35 % MAC) from CG_PCT, which moment_transfer applies. The surfaces
  and power lever are run parameters (FCS = 0) or the outputs of NASA's guidance and control
  laws, F16_gnc.dml: LQR stability augmentation (SAS_ON) and the autopilot holding
  altitude, equivalent airspeed and course (AP_ON), fed back the air data, Euler angles
  relative to the local geodetic frame, body rates relative to the Earth, and the geodetic
  latitude and longitude. FCS = 1 holds the course COURSE_CMD_DEG: the file's course
  guidance off (its cross-track gain 0, its polar navigator's base course the command),
  which is NASA's F16_control.dml bit for bit (tests/daveml/test_f16.cpp). FCS = 2 lets
  the guidance fly its circle of 3 nmi radius counterclockwise round the North Pole
  (CIRCLE_POLE = 1) or round the point where the equator meets the date line
  (CIRCLE_POLE = 0). Rotating
  WGS-84 Earth, J2 gravity, 1962 U.S. Standard Atmosphere, still air; initial state from the body.ic_* parameters. Files copied unchanged
  from NASA (nasa/simupy-flight NESC_data/All_models).
parameters:
  EL_DEG: {value: 0.0, unit: deg, doc: "elevator, trailing edge down positive"}
  AIL_DEG: {value: 0.0, unit: deg, doc: "aileron"}
  RDR_DEG: {value: 0.0, unit: deg, doc: "rudder"}
  PWR_PCT: {value: 20.0, unit: "-", doc: "power lever angle, percent (50 = military, 100 = afterburner)"}
  CG_PCT: {value: 35.0, unit: "-", doc: "CG position, percent of the mean aerodynamic chord"}
  FCS: {value: 0.0, unit: "-", doc: "surfaces and power from F16_gnc.dml holding COURSE_CMD_DEG (1) or flying its circle (2); 0: from EL_DEG..PWR_PCT"}
  CIRCLE_POLE: {value: 0.0, unit: "-", doc: "F16_gnc.dml circlePoleSW with FCS = 2: 1 circles the North Pole, 0 the equator/date-line point"}
  COURSE_LINE_GAIN: {value: -0.01, unit: deg/ft, doc: "F16_gnc.dml chiCmdYErrGain with FCS = 2: course command per foot right of the circle"}
  POLE_COURSE_DEG: {value: 90.0, unit: deg, doc: "F16_gnc.dml baseChiCmdPolar with FCS = 2: the base course round the North Pole"}
  SAS_ON: {value: 1.0, unit: "-", doc: "F16_gnc.dml sasOn: LQR stability augmentation (1 on)"}
  AP_ON: {value: 0.0, unit: "-", doc: "F16_gnc.dml apOn: autopilot (1 on; turns the SAS on too)"}
  ALT_CMD_FT: {value: 10013.0, unit: ft, doc: "autopilot altitude command (MSL)"}
  KEAS_CMD_KT: {value: 287.8088596053291, unit: "-", doc: "autopilot equivalent airspeed command, kt"}
  COURSE_CMD_DEG: {value: 0.0, unit: deg, doc: "autopilot course command with FCS = 1, clockwise from north"}
  LONG_STK_TRIM: {value: 0.1296382327486013, unit: "-", doc: "F16_gnc.dml longStkTrim: trimmed stick, +aft (el = -25 deg x stick)"}
  THROTTLE_TRIM: {value: 0.1390191130965607, unit: "-", doc: "F16_gnc.dml throttleTrim: trimmed throttle, 0-1 (PWR = 100 x throttle)"}
  DESIGN_ALPHA_DEG: {value: 2.653813535191715, unit: deg, doc: "F16_gnc.dml trimmedAlpha: the LQR's design angle of attack"}
  DESIGN_THETA_DEG: {value: 2.653813535191715, unit: deg, doc: "F16_gnc.dml trimmedTheta: the LQR's design pitch angle"}
  DESIGN_KEAS_KT: {value: 287.8088596053291, unit: "-", doc: "F16_gnc.dml trimmedKEAS: the LQR's design equivalent airspeed, kt"}
blocks:
  - {name: el_deg, type: constant, params: {value: EL_DEG}}
  - {name: ail_deg, type: constant, params: {value: AIL_DEG}}
  - {name: rdr_deg, type: constant, params: {value: RDR_DEG}}
  - {name: pwr_pct, type: constant, params: {value: PWR_PCT}}
  - {name: cg, type: constant, params: {value: CG_PCT}}
  - {name: fcs_on, type: constant, params: {value: FCS}}
  - {name: sas_on, type: constant, params: {value: SAS_ON}}
  - {name: ap_on, type: constant, params: {value: AP_ON}}
  - {name: alt_cmd, type: constant, params: {value: ALT_CMD_FT}}
  - {name: keas_cmd, type: constant, params: {value: KEAS_CMD_KT}}
  - {name: course_cmd, type: constant, params: {value: COURSE_CMD_DEG}}
  # The course guidance's switches: on with FCS = 2; with FCS = 1 the polar navigator with no
  # cross-track feedback, so the course command is its base course, COURSE_CMD_DEG.
  - {name: circle_sw, type: constant, params: {value: CIRCLE_POLE}}
  - {name: line_gain, type: constant, params: {value: COURSE_LINE_GAIN}}
  - {name: pole_course, type: constant, params: {value: POLE_COURSE_DEG}}
  - {name: navigator, type: expression, inputs: {f: fcs_on, c: circle_sw}, params: {expr: "f > 1.5 ? c : 1"}}
  - {name: cross_gain, type: expression, inputs: {f: fcs_on, k: line_gain}, params: {expr: "f > 1.5 ? k : 0"}}
  - {name: base_course, type: expression, inputs: {f: fcs_on, p: pole_course, c: course_cmd}, params: {expr: "f > 1.5 ? p : c"}}
  - {name: long_trim, type: constant, params: {value: LONG_STK_TRIM}}
  - {name: throttle_trim, type: constant, params: {value: THROTTLE_TRIM}}
  - {name: design_alpha, type: constant, params: {value: DESIGN_ALPHA_DEG}}
  - {name: design_theta, type: constant, params: {value: DESIGN_THETA_DEG}}
  - {name: design_keas, type: constant, params: {value: DESIGN_KEAS_KT}}
  # Equivalent airspeed in knots: V sqrt(rho / rho_SL), rho_SL = 0.0023768907 slug/ft^3
  # (1962 U.S. Standard Atmosphere), 1 kt = 1.6878098571 ft/s.
  - {name: keas, type: expression, inputs: {v: body.V_ft_s, rho: atm.rho_slug_ft3},
     params: {expr: "v * sqrt(rho / 0.0023768907) / 1.6878098571"}}
  # ownshipN_deg is the guidance's latitude (60 nmi a degree), ownshipE_deg its longitude.
  - name: fcs
    type: daveml
    params: {file: F16_gnc.dml}
    inputs: {sasOn: sas_on, apOn: ap_on, keasCmd: keas_cmd, altCmd: alt_cmd,
             circlePoleSW: navigator, chiCmdYErrGain: cross_gain, baseChiCmdPolar: base_course,
             ownshipN_deg: body.lat_gd_deg, ownshipE_deg: body.lon_deg,
             altMsl: body.height_gd_ft, Vequiv: keas, alpha: body.alpha_deg, beta: body.beta_deg,
             phi: body.roll_ned_deg, theta: body.pitch_ned_deg, psi: body.yaw_ned_deg,
             pb: frames.p_e_rad_s, qb: frames.q_e_rad_s, rb: frames.r_e_rad_s,
             longStkTrim: long_trim, throttleTrim: throttle_trim,
             trimmedAlpha: design_alpha, trimmedTheta: design_theta, trimmedKEAS: design_keas}
  # The surfaces and power lever: the laws' when FCS >= 1, the run parameters' if not.
  - {name: el, type: expression, inputs: {f: fcs_on, a: fcs.el, b: el_deg}, params: {expr: "f > 0.5 ? a : b"}, units: {y: deg}}
  - {name: ail, type: expression, inputs: {f: fcs_on, a: fcs.ail, b: ail_deg}, params: {expr: "f > 0.5 ? a : b"}, units: {y: deg}}
  - {name: rdr, type: expression, inputs: {f: fcs_on, a: fcs.rdr, b: rdr_deg}, params: {expr: "f > 0.5 ? a : b"}, units: {y: deg}}
  - {name: pwr, type: expression, inputs: {f: fcs_on, a: fcs.PWR, b: pwr_pct}, params: {expr: "f > 0.5 ? a : b"}}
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
