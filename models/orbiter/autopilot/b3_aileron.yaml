# Figure B3 - aileron command delta_a,c = DELAC. Listing 004771-005207 (ERRPHI, 003776, is
# formed in autopilot.yaml): regime test 004774-004777, B3(a) roll attitude 005002-005023 (alpha <= 18 deg
# and M <= 5), B3(b) turn coordination 005122-005206 (otherwise), DELAC = DELAC1 + DELAC2 005207.
# EA2I = int(EA2) is DERINT row 14. The q-bar < 2 psf hold (004771 "IF(QB -2.1665,550,550":
# ".1" = ")", jump to 665) and the f(delta_e) limit are applied in B5 (b5_elevon_commands.yaml).
# Scan decisions: 005020 "EA21" = EA2I (cross-reference 000743, 005020); 005122
# "IF(QB -20.)1561,561,560": "1561" = ")561".
diagram: aileron
doc: "Figure B3 - aileron command (a) roll attitude, (b) turn coordination; listing 004771-005207"
# SINALP, COSALP, TANALP are inputs: the equations of motion's values (001572-001576), shared
# by the figures as in the listing.
inputs: [qbar_psf, mach, alpha_deg, sin_alpha, cos_alpha, tan_alpha, errphi_deg, p_deg_s,
         r_prime_deg_s, beta_washout_deg, delanud_deg]
blocks:
  - {name: zero, type: constant, params: {value: 0.0}}
  - {name: two_psf, type: constant, params: {value: 2.0}, units: {y: lbf/ft^2}}
  - {name: twenty_psf, type: constant, params: {value: 20.0}, units: {y: lbf/ft^2}}
  - {name: alpha_18, type: constant, params: {value: 18.0}}
  - {name: mach_5, type: constant, params: {value: 5.0}}
  - {name: qbar_ge_2, type: compare, inputs: {a: qbar_psf, b: two_psf}, params: {op: ge}}
  - {name: alpha_le_18, type: compare, inputs: {a: alpha_deg, b: alpha_18}, params: {op: le}}
  - {name: mach_le_5, type: compare, inputs: {a: mach, b: mach_5}, params: {op: le}}
  # regime (a): ALPDG <= 18 and MACH <= 5 (004774-004777)
  - {name: roll_attitude_regime, type: logic, inputs: [alpha_le_18, mach_le_5], params: {op: and}}
  - {name: turn_coordination_regime, type: logic, inputs: [roll_attitude_regime], params: {op: not}}
  - {name: active_a, type: logic, inputs: [qbar_ge_2, roll_attitude_regime], params: {op: and}}
  - {name: active_b, type: logic, inputs: [qbar_ge_2, turn_coordination_regime], params: {op: and}}
  # ---- B3(a): roll-attitude control ----
  # ERRPHI = PHICM - PHIDG (003776, autopilot.yaml); ERRPHI2 = LIMIT(ERRPHI, +-20) (005002-005012)
  - {name: errphi2, type: limiter, inputs: {u: errphi_deg}, params: {min: -20.0, max: 20.0}}
  # EA2 = .25*ERRPHI2 - PDG*COSALP - RPRI*SINALP (005012)
  - {name: p_cos_alpha, type: product, inputs: [p_deg_s, cos_alpha]}
  - {name: r_sin_alpha, type: product, inputs: [r_prime_deg_s, sin_alpha]}
  - {name: ea2_now, type: sum, inputs: [errphi2, p_cos_alpha, r_sin_alpha], params: {signs: "+--", gains: [0.25, 1.0, 1.0]}}
  # EA2 is only computed in regime (a) with q-bar >= 2; elsewhere it keeps its last value
  # (reset 0, 000745) and IGRATE1 keeps integrating that value.
  - name: ea2
    units: {y: deg/s}
    type: sample_hold
    inputs: {u: ea2_now, trigger: active_a}
    params: {initial: 0.0}
  - name: ea2i
    units: {y: deg}
    type: integrator
    inputs: {u: ea2}
    params: {k: 1.0, initial: 0.0}
  # DELAC2 = EA2 + .1*EA2I (005020)
  - {name: delac2, type: sum, inputs: [ea2, ea2i], params: {gains: [1.0, 0.1]}}
  # ---- B3(b): turn coordination ----
  # EDELA1 = BETDG - .05*CON1(2,5) for q-bar <= 20, else 0 (005122-005127)
  - {name: qbar_le_20, type: compare, inputs: {a: qbar_psf, b: twenty_psf}, params: {op: le}}
  - {name: edela1, type: switch, inputs: {cond: qbar_le_20, a: beta_washout_deg, b: zero}}
  # EDELA2 = RPRI/TANALP - PDG - EDELA1*SINALP (005132)
  - {name: r_over_tan_alpha, type: divide, inputs: {a: r_prime_deg_s, b: tan_alpha}}
  - {name: edela1_sin_alpha, type: product, inputs: [edela1, sin_alpha]}
  - {name: edela2, type: sum, inputs: [r_over_tan_alpha, p_deg_s, edela1_sin_alpha], params: {signs: "+--"}, units: {y: deg/s}}
  # The listing evaluates the hysteresis (LATDLA) only in regime (b) with q-bar >= 2; a zero
  # input elsewhere keeps its latch released, as it is when (b) is first entered.
  - {name: edela2_active, type: switch, inputs: {cond: active_b, a: edela2, b: zero}}
  # hysteresis filter type 2: off at .05 (point a), on at .2 (point b) (005137-005163)
  - name: ermp
    units: {y: deg/s}
    type: hysteresis
    inputs: {u: edela2_active}
    params: {type: 2, on: 0.2, off: 0.05, level: 0.0}
  # K_p = GKDA(q-bar): 10 up to 10 psf, 2.5 from 30 psf, slope SLPAQ = 7.5/20 between (005165-005177)
  - name: k_p
    type: schedule
    inputs: {u: qbar_psf}
    params: {points: [[10, 10], [30, 2.5]]}
  # DELAC1 = GKDA*ERMP + DELANUD (005203)
  - {name: k_p_ermp, type: product, inputs: [k_p, ermp]}
  - {name: delac1, type: sum, inputs: [k_p_ermp, delanud_deg]}
  # DELAC = DELAC1 + DELAC2 with the other one zero (005023, 005206, 005207)
  - {name: delac, type: switch, inputs: {cond: roll_attitude_regime, a: delac2, b: delac1}, units: {y: deg}}
outputs:
  delac_cmd_deg: delac.y
  ea2_deg_s: ea2.y
  ea2i_deg: ea2i.y
  edela2_deg_s: edela2.y
  ermp_deg_s: ermp.y
  gkda: k_p.y
