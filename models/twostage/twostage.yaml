diagram: twostage
doc: >
  NASA's two-stage rocket (the NESC check cases' two-stage vehicle) built from its DAVE-ML
  files: twostage_inertia.dml (mass and inertia against the fuel used of each stage and
  the staged flag), twostage_prop.dml (thrust and propellant flow of the firing stage),
  twostage_aero.dml (the drag coefficient against total angle of attack; the other
  coefficients are left out: the attitude loop below holds the vehicle on its pitch
  program). The files are in SI; gains convert to the rigid body's slug, ft, lbf. Staging is
  an event: stage 1 fires until its 180,000 kg of fuel are used; T_COAST after that
  burnout (a timer started by it) stage 1 separates: the inertia model's staged flag is
  set, stage 2 fires until its 80,000 kg are used, and the drag comes from the upper
  stage's own data set, twostage_stage2_aero.dml (illustrative, not NASA's). Attitude: an ideal moment actuator, a PD loop on the Euler
  pitch from the local geodetic frame against pitch_program.csv (a `time_table`), with
  roll and yaw rates damped. Rotating WGS-84 Earth, J2 gravity, 1962 U.S. Standard
  Atmosphere. NASA's three files copied unchanged (nasa/simupy-flight NESC_data/All_models).
parameters:
  T_COAST: {value: 22.6, unit: s, doc: "coast from stage-1 burnout to separation and stage-2 ignition"}
  WN: {value: 3.0, unit: rad/s, doc: "attitude loop natural frequency"}
  ZETA: {value: 0.8, unit: "-", doc: "attitude loop damping ratio"}
blocks:
  # ---- staging and propellant -------------------------------------------------
  - {name: cap1, type: constant, params: {value: 180000}}
  - {name: burnt1, type: logic, inputs: [fuel1_left], params: {op: not}}
  - {name: burnt1_r, type: switch, inputs: {cond: burnt1, a: one, b: zero}}
  - {name: coast_s, type: integrator, inputs: {u: burnt1_r}}          # time since stage-1 burnout
  - {name: t_coast, type: constant, params: {value: T_COAST}}
  - {name: staged_b, type: compare, inputs: {a: coast_s, b: t_coast}, params: {op: ge}}
  - {name: staged, type: switch, inputs: {cond: staged_b, a: one, b: zero}}
  - {name: cap2, type: constant, params: {value: 80000}}
  - {name: fuel1_left, type: compare, inputs: {a: used1_kg, b: cap1}, params: {op: lt}}
  - {name: fuel2_left, type: compare, inputs: {a: used2_kg, b: cap2}, params: {op: lt}}
  - {name: not_staged, type: logic, inputs: [staged_b], params: {op: not}}
  - {name: s1_b, type: logic, inputs: [fuel1_left, not_staged], params: {op: and}}
  - {name: s2_b, type: logic, inputs: [fuel2_left, staged_b], params: {op: and}}
  - {name: s1, type: switch, inputs: {cond: s1_b, a: one, b: zero}}
  - {name: s2, type: switch, inputs: {cond: s2_b, a: one, b: zero}}
  - {name: one, type: constant, params: {value: 1}}
  - {name: zero, type: constant, params: {value: 0}}
  - name: prop
    type: daveml
    params: {file: twostage_prop.dml}
    inputs: {stg1firing: s1, stg2firing: s2}
  - {name: mdot1, type: product, inputs: [s1, prop.mdot]}
  - {name: mdot2, type: product, inputs: [s2, prop.mdot]}
  - {name: used1_kg, type: integrator, inputs: {u: mdot1}}
  - {name: used2_kg, type: integrator, inputs: {u: mdot2}}
  - name: inertia
    type: daveml
    params: {file: twostage_inertia.dml}
    inputs: {stagedFlag: staged, stg1fuelUsed: used1_kg, stg2fuelUsed: used2_kg}
  - {name: mass_slug, type: gain, inputs: {u: inertia.XMASS}, params: {k: 0.06852176585679176}}   # kg -> slug
  - {name: ixx, type: gain, inputs: {u: inertia.XIXX}, params: {k: 0.7375621492772654}}           # kg m^2 -> slug ft^2
  - {name: iyy, type: gain, inputs: {u: inertia.XIYY}, params: {k: 0.7375621492772654}}
  - {name: izz, type: gain, inputs: {u: inertia.XIZZ}, params: {k: 0.7375621492772654}}
  - {name: thrust_lbf, type: gain, inputs: {u: prop.thrust}, params: {k: 0.22480894309971047}}      # N -> lbf
  # ---- aerodynamics: drag along the air-relative velocity -----------------------
  # Two data sets, the stack's and the upper stage's: staging switches from one to the other.
  - name: aero1
    type: daveml
    params: {file: twostage_aero.dml}
    inputs: {alpha: body.alpha_deg, beta: body.beta_deg}
  - name: aero2
    type: daveml
    params: {file: twostage_stage2_aero.dml}
    inputs: {alpha: body.alpha_deg, beta: body.beta_deg}
  - {name: cd, type: switch, inputs: {cond: staged_b, a: aero2.totalCoefficientOfDrag, b: aero1.totalCoefficientOfDrag}}
  - {name: sref_m2, type: switch, inputs: {cond: staged_b, a: aero2.sref, b: aero1.sref}}
  - {name: atm, type: atmosphere_1962, inputs: {altitude_ft: body.height_gd_ft}}
  - name: airdata
    type: air_data
    inputs: {V_ft_s: body.V_ft_s, rho_slug_ft3: atm.rho_slug_ft3, a_ft_s: atm.a_ft_s, mu_slug_ft_s: atm.mu_slug_ft_s}
    params: {RNREF: 9.84}
  - name: drag_lbf                      # qbar S CD, S in m^2 -> ft^2
    type: expression
    inputs: {q: airdata.qbar_lbf_ft2, S: sref_m2, CD: cd}
    params: {expr: "q*S*10.763910416709722*CD"}
  - {name: fx, type: expression, inputs: {T: thrust_lbf, D: drag_lbf, u: body.ub_ft_s, V: body.V_ft_s}, params: {expr: "T - (V > 0 ? D*u/V : 0)"}}
  - {name: fy, type: expression, inputs: {D: drag_lbf, v: body.vb_ft_s, V: body.V_ft_s}, params: {expr: "V > 0 ? -D*v/V : 0"}}
  - {name: fz, type: expression, inputs: {D: drag_lbf, w: body.wb_ft_s, V: body.V_ft_s}, params: {expr: "V > 0 ? -D*w/V : 0"}}
  # ---- attitude: PD on the pitch program, roll and yaw damped --------------------
  - {name: pitch_cmd, type: time_table, params: {file: pitch_program.csv}}
  - name: frames
    type: local_frame_kinematics
    inputs: {p_rad_s: body.p_rad_s, q_rad_s: body.q_rad_s, r_rad_s: body.r_rad_s,
             lat_gd_deg: body.lat_gd_deg, lon_deg: body.lon_deg, height_ft: body.height_gd_ft,
             vn_ft_s: body.vn_ft_s, ve_ft_s: body.ve_ft_s, vd_ft_s: body.vd_ft_s,
             roll_deg: body.roll_ned_deg, pitch_deg: body.pitch_ned_deg, yaw_deg: body.yaw_ned_deg}
  - name: pitch_moment
    type: expression
    inputs: {I: iyy, c: pitch_cmd, th: body.pitch_ned_deg, q: frames.q_n_rad_s, wn: wn, z: zeta}
    params: {expr: "I*(wn*wn*(c - th)*0.017453292519943295 - 2*z*wn*q)"}
  - {name: roll_moment, type: expression, inputs: {I: ixx, p: frames.p_n_rad_s, wn: wn, z: zeta}, params: {expr: "-I*2*z*wn*p"}}
  - {name: yaw_moment, type: expression, inputs: {I: izz, r: frames.r_n_rad_s, wn: wn, z: zeta}, params: {expr: "-I*2*z*wn*r"}}
  - {name: wn, type: constant, params: {value: WN}}
  - {name: zeta, type: constant, params: {value: ZETA}}
  # ---- the rigid body ---------------------------------------------------------
  - name: body
    type: rigid_body_6dof
    inputs: {Fx_lbf: fx, Fy_lbf: fy, Fz_lbf: fz, L_ftlbf: roll_moment, M_ftlbf: pitch_moment, N_ftlbf: yaw_moment,
             mass_slug: mass_slug, Ixx_slugft2: ixx, Iyy_slugft2: iyy, Izz_slugft2: izz}
    params: {initial_conditions: geodetic_ned, earth: wgs84}
