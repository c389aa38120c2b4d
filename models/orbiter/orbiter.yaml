# The Space Shuttle orbiter's automatic entry (NASA TM X-3496), as one diagram: the
# environment and equations of motion (appendix C), the aerodynamic data base with its
# gains, viscous interaction and RCS interference, the entry guidance (appendix A) and the
# entry digital autopilot (appendix B, subsystem `autopilot`, figures B1-B10).
# Figure 6 of the report ("variable flow between guidance and control systems and equations
# of motion") is what this file wires; the listing's main program (appendix E) is the order.
diagram: orbiter
doc: "Orbiter automatic entry: environment, aerodynamics, guidance, autopilot, actuators, EOM"
parameters_from:
  - {file: data/vehicle.yaml, sections: [mass_properties, reference_geometry, cg_offsets]}
  - {file: data/run_parameters.yaml, sections: [aero_gains, initial_conditions, switches, integration, recording, guidance, listing_choices]}
# The listing's names for the run options (INTEG(3), INTEG(4), function switches 2 and 3,
# TABLE(15)-(17)): a scenario's `steps_per_second`, `scheme`, ... are copied into them.
run_options: {steps_per_second: IDELT, scheme: ISKEM, predictor_only: FS2, single_step: FS3, t0: TIC,
              record_every_step_until: CNGRATE, record_every: OFTEN}
blocks:
  # ---- equations of motion (001260-001717, 005352-005760) ----
  - name: body
    type: rigid_body_6dof
    inputs: {Fx_lbf: aero.Fx, Fy_lbf: aero.Fy, Fz_lbf: aero.Fz, L_ftlbf: aero.L, M_ftlbf: aero.M, N_ftlbf: aero.N}
    # geodetic_outputs: false - the listing works in geocentric terms; the NESC geodetic set is not needed here
    params: {earth: arfds_oblate, geodetic_outputs: false, LOGIC2: LOGIC2, WEIGHT: WEIGHT, EX: EX, EY: EY, EZ: EZ, EXY: EXY, EXZ: EXZ, EYZ: EYZ, TIC: TIC, HAIC: HAIC, GCLDGIC: GCLDGIC, RLONDIC: RLONDIC, VIC: VIC, GAMDGIC: GAMDGIC, PSIEDIC: PSIEDIC, ALPDGIC: ALPDGIC, BETDGIC: BETDGIC, PHIDGIC: PHIDGIC, PDGIC: PDGIC, QDGIC: QDGIC, RDGIC: RDGIC, WXRG: WXRG, WYRG: WYRG, WZRG: WZRG}
  - name: body_accel
    type: angular_acceleration
    inputs: {p_rad_s: body.p_rad_s, q_rad_s: body.q_rad_s, r_rad_s: body.r_rad_s,
             L_ftlbf: aero.L, M_ftlbf: aero.M, N_ftlbf: aero.N}
    params: {WEIGHT: WEIGHT, EX: EX, EY: EY, EZ: EZ, EXY: EXY, EXZ: EXZ, EYZ: EYZ}
  # ---- atmosphere and air data (001655-001711) ----
  - name: atmos
    type: atmosphere_1962
    inputs: {altitude_ft: body.altitude_ft}
    params: {polynomial: ATMOS3}
  - name: air
    type: air_data
    inputs: {V_ft_s: body.V_ft_s, rho_slug_ft3: atmos.rho_slug_ft3, a_ft_s: atmos.a_ft_s, mu_slug_ft_s: atmos.mu_slug_ft_s}
    params: {RNREF: RNREF}
  # ---- aerodynamic data base (DATAFUN 001725, 003774): every pass, or with function switch 5
  # on the first pass of a step only (001721 IF(LDISI(37))800,801; 800 IF(INT-1)801,801,802:
  # the coefficients hold through the later passes, the same gate at 003770 for DATAFUN(2)) ----
  - name: db
    type: aero_database
    rate: {step: true, when: FS5}
    inputs: {mach: air.mach, alpha_deg: body.alpha_deg, de_deg: autopilot.dele_deg, dsb_deg: autopilot.delsb_deg,
             dbf_deg: autopilot.delbf_deg, del_deg: autopilot.delel_deg, der_deg: autopilot.deler_deg}
    params: {vehicle: data/vehicle.yaml}
  # ---- SINALP, COSALP, TANALP (001572-001576): once per pass, for the viscous interaction,
  # the force equations and the autopilot (004010, B3, B8, B9) ----
  - {name: sin_alpha, type: trig, inputs: {u: body.alpha_rad}, params: {fn: sin}}
  - {name: cos_alpha, type: trig, inputs: {u: body.alpha_rad}, params: {fn: cos}}
  - {name: tan_alpha, type: trig, inputs: {u: body.alpha_rad}, params: {fn: tan}}
  # ---- viscous interaction (001733-002063) ----
  - name: viscous
    type: viscous_interaction
    inputs: {mach: air.mach, V_fps: body.V_ft_s, rho_slugft3: atmos.rho_slug_ft3, T_amb_R: atmos.T_R,
             mu_slugfts: atmos.mu_slug_ft_s, alpha_rad: body.alpha_rad, CL: db.CL, CD: db.CD,
             sin_alpha: sin_alpha, cos_alpha: cos_alpha}
    params: {vehicle: data/vehicle.yaml, GCL: GCL, GCD: GCD, LOGIC1: LOGIC1}
  # ---- RCS moments with aerodynamic interference (003650-003725, 004706-004762), once per step ----
  - name: rcs
    type: rcs_moments
    rate: {sampled: CONTROL_DT}
    inputs: {ROLP: autopilot.rolp, ROLN: autopilot.roln, PITP: autopilot.pitp, PITN: autopilot.pitn,
             YAWP: autopilot.yawp, YAWN: autopilot.yawn, qbar_psf: air.qbar_lbf_ft2, mach: air.mach}
    params: {vehicle: data/vehicle.yaml}
  # ---- forces and moments (005424-005672) ----
  - name: aero
    type: aero_forces
    inputs: {"*": db, qbar_psf: air.qbar_lbf_ft2, V_fps: body.V_ft_s, alpha_rad: body.alpha_rad, beta_rad: body.beta_rad,
             p_radps: body.p_rad_s, q_radps: body.q_rad_s, r_radps: body.r_rad_s,
             delta_a_deg: autopilot.dela_deg, delta_r_deg: autopilot.delr_deg,
             sin_alpha: sin_alpha, cos_alpha: cos_alpha,
             CLV: viscous.CLV, CDV: viscous.CDV, CMV: viscous.CMV, EMX: rcs.EMX, EMY: rcs.EMY, EMZ: rcs.EMZ}
    params: {vehicle: data/vehicle.yaml, WEIGHT: WEIGHT, S: S, CHORD: CHORD, SPAN: SPAN, XOFF: XOFF, YOFF: YOFF, ZOFF: ZOFF,
             GCLP: GCLP, GCLR: GCLR, GCLB: GCLB, GCLDA: GCLDA, GCLDR: GCLDR, GCM: GCM, GCMQ: GCMQ, GCME: GCME, GCNB: GCNB, GCNP: GCNP, GCNR: GCNR, GCNDR: GCNDR, GCNDA: GCNDA, GCL: GCL, GCD: GCD, GCLE: GCLE, GCDE: GCDE, GCYB: GCYB, GCYDR: GCYDR, GCYDA: GCYDA, GCLBF: GCLBF, GCDBF: GCDBF, GCMBF: GCMBF, GCHBF: GCHBF, GCLSB: GCLSB, GCDSB: GCDSB, GCMSB: GCMSB, GCYBSB: GCYBSB, GCNBSB: GCNBSB, GCLBSB: GCLBSB, GCHSB: GCHSB, GCHE: GCHE, GCHR: GCHR, GCHB: GCHB}
  # ---- guidance inputs (002100): CCL1 = GCL*CL + CLV, CCD1 = GCD*CD + CDV (001727-002063),
  # formed here rather than taken from `aero` so that the guidance does not depend on the RCS
  # moments that `aero` also sums (it does not in the listing either) ----
  - {name: gcl_cl, type: gain, inputs: {u: db.CL}, params: {k: GCL}}
  - {name: ccl1, type: sum, inputs: [gcl_cl, viscous.CLV]}
  - {name: gcd_cd, type: gain, inputs: {u: db.CD}, params: {k: GCD}}
  - {name: ccd1, type: sum, inputs: [gcd_cd, viscous.CDV]}
  - {name: cy_beta, type: product, inputs: [db.CYB, body.beta_deg]}
  - {name: cy_side, type: gain, inputs: {u: cy_beta}, params: {k: GCYB}}
  - {name: ref_area, type: constant, params: {value: S}, units: {y: ft^2}}
  - {name: weight, type: constant, params: {value: WEIGHT}, units: {y: lb}}
  # QB*S*32.174 (lbf ft/s^2): divided by the weight in lb it is QB*S over the mass
  - {name: qs_g0, type: product, inputs: [air.qbar_lbf_ft2, ref_area], params: {k: 32.174}, units: {y: lbf*ft/s^2}}
  - {name: qs_over_mass, type: divide, inputs: {a: qs_g0, b: weight}, units: {y: ft/s^2}}    # QSO = QB*S*OMASSI, OMASS = WEIGHT/32.174 (000667, 001703)
  # ---- entry guidance (002065-003646): every pass, or every GUIDDT with function switch 1 ----
  - name: guidance
    type: entry_guidance
    rate: {sampled: GUIDDT, when: FS1}
    inputs: {v_fps: body.V_ft_s, vinert_fps: body.VINERT_ft_s, ha_ft: body.altitude_ft, hadot_fps: body.altitude_rate_ft_s,
             reh_ft: body.radius_ft, sin_gclat: body.sin_lat_gc, cos_gclat: body.cos_lat_gc, rlon_rad: body.lon_rad, psie_rad: body.psie_rad,
             gamma_rad: body.gamma_rad, cl_total: ccl1, cd_total: ccd1, cy_side: cy_side,
             qs_over_mass_fps2: qs_over_mass}
    params: {constants: data/guidance.yaml, ISLECIC: ISLECIC, NSTRT: NSTRT}
subsystems:
  # ---- entry digital autopilot (003650-006226), figures B1-B10 ----
  # CONTROL_SAMPLED = 1 holds the whole control system at CONTROL_DT (e.g. 25 Hz while the
  # equations of motion run at 50 or 100 Hz); 0 (default) is the listing: control laws every
  # pass, RCS logic once per CONTROL_DT (= once per step at the default 25 steps/s).
  - name: autopilot
    file: autopilot/autopilot.yaml
    rate: {sampled: CONTROL_DT, when: CONTROL_SAMPLED}
    inputs: {alpha_cmd_deg: guidance.alpha_cmd_deg, phi_cmd_deg: guidance.bank_cmd_deg,
             alpha_deg: body.alpha_deg, sin_alpha: sin_alpha, cos_alpha: cos_alpha, tan_alpha: tan_alpha,
             beta_deg: body.beta_deg, phi_deg: body.phi_deg,
             sin_phi: body.sin_phi, cos_theta: body.cos_theta,
             p_deg_s: body.p_deg_s, q_deg_s: body.q_deg_s, r_deg_s: body.r_deg_s, q_dot_rad_s2: body_accel.q_dot_rad_s2,
             v_ft_s: body.V_ft_s, vr_ft_s: body.VR_ft_s, mach: air.mach, qbar_psf: air.qbar_lbf_ft2, ay_ft_s2: aero.ay,
             chr_per_deg: db.CHR, chb_per_deg: db.CHB, cher: db.CHER, chel: db.CHEL}
outputs:
  # names the progress line and the scenarios use
  h_ft: body.altitude_ft
  V_fps: body.V_ft_s
  VR_fps: body.VR_ft_s
  phase: guidance.phase
  range_nmi: guidance.range_nmi
  qbar_psf: air.qbar_lbf_ft2
  mach: air.mach
