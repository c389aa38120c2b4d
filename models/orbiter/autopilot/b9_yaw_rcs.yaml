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
# SINALP and COSALP are inputs: the equations of motion's values (001572-001574).
inputs: [alpha_deg, sin_alpha, cos_alpha, mach, qbar_psf, beta_dot_deg_s, ay_lag_ft_s, errphi_deg,
         r_prime_deg_s, r_prime_washout_deg_s, beta_washout_deg]
blocks:
  - {name: zero, type: constant, params: {value: 0.0}}
  - {name: alpha_18, type: constant, params: {value: 18.0}}
  - {name: alpha_10, type: constant, params: {value: 10.0}}
  - {name: mach_5, type: constant, params: {value: 5.0}}
  - {name: twenty_psf, type: constant, params: {value: 20.0}, units: {y: lbf/ft^2}}
  - {name: alpha_le_18, type: compare, inputs: {a: alpha_deg, b: alpha_18}, params: {op: le}}
  - {name: mach_le_5, type: compare, inputs: {a: mach, b: mach_5}, params: {op: le}}
  - {name: regime_a, type: logic, inputs: [alpha_le_18, mach_le_5], params: {op: and}}
  - {name: regime_b, type: logic, inputs: [regime_a], params: {op: not}}
  - {name: alpha_ge_10, type: compare, inputs: {a: alpha_deg, b: alpha_10}, params: {op: ge}}
  - {name: active_a, type: logic, inputs: [regime_a, alpha_ge_10], params: {op: and}}
  # ---- B9(a): EY4 = 3*BATADT - 4*CON1(2,6) (004301); alpha < 10: ERRYAW = 0 (004276) ----
  - {name: ey4, type: sum, inputs: [beta_dot_deg_s, ay_lag_ft_s], params: {signs: "+-", gains: [3.0, 4.0]}}
  - {name: erryaw_a, type: switch, inputs: {cond: active_a, a: ey4, b: zero}}
  # |E| <= .5 off; .5-1 latch band; 1-1.5: 1 jet; 1.5-2: 2; 2-2.5: 3; > 2.5: 4 (004600-004614)
  - name: jets_a
    type: quantizer_hysteresis
    inputs: {u: erryaw_a}
    params: {thresholds: [0.5, 1.0, 1.5, 2.0, 2.5], levels: [1, 2, 3, 4]}
  # ---- B9(b) ----
  # ERPHLM = SIGN(MIN(ABPHI - 3, 10), ERRPHI) beyond 3 deg, else 0 (004310-004324)
  - {name: errphi_dead, type: deadband, inputs: {u: errphi_deg}, params: {width: 3.0}}
  - {name: erphlm, type: limiter, inputs: {u: errphi_dead}, params: {min: -10.0, max: 10.0}, units: {y: deg}}
  # EY2 = 2*RPRI + FQBAR*RLL, FQBAR = 28.8/(QB+10) (001676), RLL = RPRI - CON1(2,3) (004327-004331)
  - {name: qbar_plus_10, type: sum, inputs: [qbar_psf], params: {bias: 10.0}}
  - {name: c28_8, type: constant, params: {value: 28.8}}
  - {name: fqbar, type: divide, inputs: {a: c28_8, b: qbar_plus_10}}
  - {name: rll_term, type: product, inputs: [fqbar, r_prime_washout_deg_s]}
  - {name: ey2, type: sum, inputs: [r_prime_deg_s, rll_term], params: {gains: [2.0, 1.0]}}
  # BLL = COSALP*(BETDG - .05*CON1(2,4)) for q-bar <= 20, else 0 (004335-004342)
  - {name: bll_now, type: product, inputs: [cos_alpha, beta_washout_deg]}
  - {name: qbar_le_20, type: compare, inputs: {a: qbar_psf, b: twenty_psf}, params: {op: le}}
  - {name: bll, type: switch, inputs: {cond: qbar_le_20, a: bll_now, b: zero}}
  # ERRYAW = ERPHLM*SINALP - EY2 + BLL (004346)
  - {name: erphlm_sin_alpha, type: product, inputs: [erphlm, sin_alpha]}
  - {name: erryaw_b_now, type: sum, inputs: [erphlm_sin_alpha, ey2, bll], params: {signs: "+-+"}}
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
  - {name: jets, type: switch, inputs: {cond: regime_a, a: jets_a, b: jets_b}, units: {y: jets}}
  # ERRYAW sums unlike units as the listing does: (a) 3*BATADT [deg/s] - 4*CON1(2,6) [ft/s, the
  # lagged AY]; (b) ERPHLM*SINALP [deg] - EY2 [deg/s] + BLL [deg]. Labelled "mixed", not "-"
  # (it is not dimensionless) and not one of its terms' units.
  - {name: erryaw_selected, type: switch, inputs: {cond: regime_a, a: erryaw_a, b: erryaw_b}, units: {y: mixed}}
  # jets on each side: the positive and negative parts of the signed count
  - {name: no_jets, type: constant, params: {value: 0.0}}
  - {name: minus_jets, type: gain, inputs: {u: jets}, params: {k: -1.0}}
  - {name: neg_jets, type: max, inputs: [minus_jets, no_jets], units: {y: jets}}
  - {name: pos_jets, type: max, inputs: [jets, no_jets], units: {y: jets}}
outputs:
  yaw_jets: jets.y
  yawn: neg_jets.y
  yawp: pos_jets.y
  erryaw: erryaw_selected.y
  erphlm_deg: erphlm.y
