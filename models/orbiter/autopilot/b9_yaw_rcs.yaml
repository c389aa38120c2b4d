# Figure B9 - yaw RCS error signal and jets (once per step, INT <= 1 block 004104-004771).
# Listing 004265-004617: (a) alpha <= 18 deg and M <= 5 (EY4 equations 004273-004310, thresholds
# 004600-004614); (b) otherwise (EYA equations 004310-004352, thresholds 004354-004451, 2 jets at
# most for q-bar < 20 psf, 004446).
# Scan decision: 004611 "IF(ABYAW -2.1636,636,824" = IF(ABYAW-2.)636,636,824.
# The listing shares one latch LATYAW between (a) and (b); here each regime's quantiser has its
# own, and the inactive one sees a zero input (a one-step difference at a regime change).
diagram: yaw_rcs
doc: "Figure B9 - yaw RCS error E_Y = ERRYAW and jet count, (a) and (b); listing 004265-004617"
rate: {sampled: CONTROL_DT}
parameters:
  CONTROL_DT: {value: 0.04, unit: s, doc: "control-system sample interval: RCS logic and once-per-cycle control code (listing: one integration step, 1/IDELT)"}
inputs: [alpha_deg, mach, qbar_psf, beta_dot_deg_s, ay_lag_ft_s, errphi_deg, r_prime_deg_s,
         r_prime_washout_deg_s, beta_washout_deg]
blocks:
  - {name: zero, type: constant, params: {value: 0.0}}
  - {name: alpha_18, type: constant, params: {value: 18.0}}
  - {name: alpha_10, type: constant, params: {value: 10.0}}
  - {name: mach_5, type: constant, params: {value: 5.0}}
  - {name: twenty_psf, type: constant, params: {value: 20.0}}
  - {name: alpha_le_18, type: compare, inputs: {a: alpha_deg, b: alpha_18}, params: {op: le}}
  - {name: mach_le_5, type: compare, inputs: {a: mach, b: mach_5}, params: {op: le}}
  - {name: regime_a, type: logic, inputs: [alpha_le_18, mach_le_5], params: {op: and}}
  - {name: regime_b, type: logic, inputs: [regime_a], params: {op: not}}
  - {name: alpha_ge_10, type: compare, inputs: {a: alpha_deg, b: alpha_10}, params: {op: ge}}
  - {name: active_a, type: logic, inputs: [regime_a, alpha_ge_10], params: {op: and}}
  # ---- B9(a): EY4 = 3*BATADT - 4*CON1(2,6) (004301); alpha < 10: ERRYAW = 0 (004276) ----
  - name: ey4
    type: expression
    inputs: {bd: beta_dot_deg_s, x6: ay_lag_ft_s}
    params: {expr: "3*bd - 4*x6"}
  - {name: erryaw_a, type: switch, inputs: {cond: active_a, a: ey4, b: zero}}
  # |E| <= .5 off; .5-1 latch band; 1-1.5: 1 jet; 1.5-2: 2; 2-2.5: 3; > 2.5: 4 (004600-004614)
  - name: jets_a
    type: quantizer_hysteresis
    inputs: {u: erryaw_a}
    params: {thresholds: [0.5, 1.0, 1.5, 2.0, 2.5], levels: [1, 2, 3, 4]}
  # ---- B9(b) ----
  # ERPHLM = SIGN(MIN(ABPHI - 3, 10), ERRPHI) beyond 3 deg, else 0 (004310-004324)
  - {name: errphi_dead, type: deadband, inputs: {u: errphi_deg}, params: {width: 3.0}}
  - {name: erphlm, type: limiter, inputs: {u: errphi_dead}, params: {min: -10.0, max: 10.0}}
  # EY2 = 2*RPRI + FQBAR*RLL, FQBAR = 28.8/(QB+10) (001676), RLL = RPRI - CON1(2,3) (004327-004331)
  - name: ey2
    type: expression
    inputs: {r: r_prime_deg_s, rw: r_prime_washout_deg_s, qb: qbar_psf}
    params: {expr: "2*r + 28.8/(qb + 10)*rw"}
  # BLL = COSALP*(BETDG - .05*CON1(2,4)) for q-bar <= 20, else 0 (004335-004342)
  - name: bll_now
    type: expression
    inputs: {bw: beta_washout_deg, a: alpha_deg}
    params: {expr: "cos(a*_pi/180)*bw"}
  - {name: qbar_le_20, type: compare, inputs: {a: qbar_psf, b: twenty_psf}, params: {op: le}}
  - {name: bll, type: switch, inputs: {cond: qbar_le_20, a: bll_now, b: zero}}
  # ERRYAW = ERPHLM*SINALP - EY2 + BLL (004346)
  - name: erryaw_b_now
    type: expression
    inputs: {e: erphlm, a: alpha_deg, ey2: ey2, bll: bll}
    params: {expr: "e*sin(a*_pi/180) - ey2 + bll"}
  - {name: erryaw_b, type: switch, inputs: {cond: regime_b, a: erryaw_b_now, b: zero}}
  # |E| <= .05 off; .05-.2 latch band; .2-.5: 1 jet; .5-1: 2; 1-1.5: 3; > 1.5: 4 (004354-004451)
  - name: jets_b_full
    type: quantizer_hysteresis
    inputs: {u: erryaw_b}
    params: {thresholds: [0.05, 0.2, 0.5, 1.0, 1.5], levels: [1, 2, 3, 4]}
  # q-bar < 20: at most 2 jets (811 IF(QB-20.)636,812,812)
  - {name: qbar_lt_20, type: compare, inputs: {a: qbar_psf, b: twenty_psf}, params: {op: lt}}
  - {name: jets_b_two, type: limiter, inputs: {u: jets_b_full}, params: {min: -2.0, max: 2.0}}
  - {name: jets_b, type: switch, inputs: {cond: qbar_lt_20, a: jets_b_two, b: jets_b_full}}
  - {name: jets, type: switch, inputs: {cond: regime_a, a: jets_a, b: jets_b}}
  - {name: erryaw_selected, type: switch, inputs: {cond: regime_a, a: erryaw_a, b: erryaw_b}}
  - {name: neg_jets, type: expression, inputs: {j: jets}, params: {expr: "max(-j, 0)"}}
  - {name: pos_jets, type: expression, inputs: {j: jets}, params: {expr: "max(j, 0)"}}
outputs:
  yaw_jets: jets.y
  yawn: neg_jets.y
  yawp: pos_jets.y
  erryaw: erryaw_selected.y
  erphlm_deg: erphlm.y
