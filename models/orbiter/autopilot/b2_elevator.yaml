# Figure B2 - elevator command. Listing 004014-004076 (ERRALP limit, q-bar < 2 psf logic,
# GKAL schedule 004033-004051, SBTERM 004053-004060, DELET latch 004063-004064, DLEC 004066).
# Integral ERALI = int(ERRALPD) is DERINT row 13 (IGRATE1).
# Scan decisions: 004027 "ERALE=0." and 004066 "-.1*ERALE" are ERALI (cross-reference: ERALI at
# 000744, 004027, 004067); 000733 "ERALPD=0." is ERRALPD.
diagram: elevator
doc: "Figure B2 - elevator command delta_e,c = DLEC; listing 004014-004076"
parameters:
  CONTROL_DT: {value: 0.04, unit: s, doc: "control-system sample interval: RCS logic and once-per-cycle control code (listing: one integration step, 1/IDELT)"}
  DELEIC: {value: 1.0, unit: deg, doc: "initial elevator setting delta_e,t (listing 000466)"}
inputs: [alpha_cmd_deg, alpha_deg, q_deg_s, vr_ft_s, mach, qbar_psf, delsb_deg]
blocks:
  # ERRALP = LIMIT(ALPHAC - ALPDG, +-2) (004014-004021)
  - {name: alpha_error, type: sum, inputs: [alpha_cmd_deg, alpha_deg], params: {signs: "+-"}}
  - {name: erralp, type: limiter, inputs: {u: alpha_error}, params: {min: -2.0, max: 2.0}, units: {y: deg}}
  # q-bar < 2 psf switch (004024)
  - {name: two_psf, type: constant, params: {value: 2.0}, units: {y: lbf/ft^2}}
  - {name: qbar_lt_2, type: compare, inputs: {a: qbar_psf, b: two_psf}, params: {op: lt}}
  - {name: qbar_ge_2, type: logic, inputs: [qbar_lt_2], params: {op: not}}
  # K_alpha = GKAL(VR): 2 above 12000 ft/s, 6 below 10000, linear between (004033-004051)
  - name: k_alpha
    type: schedule
    inputs: {u: vr_ft_s}
    params: {points: [[10000, 6], [12000, 2]]}
  - {name: erralpd_now, type: product, inputs: [k_alpha, erralp]}
  # ERRALPD is only computed with q-bar >= 2 and keeps its last value (reset 0) otherwise.
  - name: erralpd
    units: {y: deg}
    type: sample_hold
    inputs: {u: erralpd_now, trigger: qbar_ge_2}
    params: {initial: 0.0}
  # ERALI (DERINT row 13). The listing also zeroes it on every pass with q-bar < 2 (004027);
  # the integrator has no reset, so it holds instead (only differs if q-bar falls back below 2).
  - name: erali
    units: {y: deg*s}
    type: integrator
    inputs: {u: erralpd}
    params: {k: 1.0, initial: 0.0}
  # SBTERM = 0 for M > 7, else .25*(85 - DELSB) (004053-004060)
  - {name: mach_7, type: constant, params: {value: 7.0}}
  - {name: mach_gt_7, type: compare, inputs: {a: mach, b: mach_7}, params: {op: gt}}
  - name: sbterm_low_mach     # .25*(85 - DELSB) = 21.25 - .25*DELSB
    type: sum
    inputs: [delsb_deg]
    params: {signs: "-", gains: [0.25], bias: 21.25}
  - {name: zero, type: constant, params: {value: 0.0}}
  - {name: sbterm, type: switch, inputs: {cond: mach_gt_7, a: zero, b: sbterm_low_mach}, units: {y: deg}}
  # DELET: DELEIC + SBTERM at the initial-condition pass (INT = 0, 004063-004064), DELEIC
  # whenever q-bar < 2 (004030), else held: a latch sampled on (first step OR q-bar < 2).
  - {name: deleic, type: constant, params: {value: DELEIC}}
  - {name: deleic_plus_sbterm, type: sum, inputs: [deleic, sbterm]}
  - {name: delet_sample, type: switch, inputs: {cond: qbar_lt_2, a: deleic, b: deleic_plus_sbterm}}
  - {name: first_step_flag, type: unit_delay, inputs: {u: zero}, params: {initial: 1.0}, rate: {sampled: CONTROL_DT}}
  - {name: half, type: constant, params: {value: 0.5}}
  - {name: first_step, type: compare, inputs: {a: first_step_flag, b: half}, params: {op: gt}, rate: {sampled: CONTROL_DT}}
  - {name: delet_trigger, type: logic, inputs: [first_step, qbar_lt_2], params: {op: or}, rate: {sampled: CONTROL_DT}}
  - name: delet
    units: {y: deg}
    type: sample_hold
    inputs: {u: delet_sample, trigger: delet_trigger}
    params: {initial: 0.0}
    rate: {sampled: CONTROL_DT}
  # DLEC = -ERRALPD - .1*ERALI + 6*QDG - SBTERM + DELET (004066); DELEIC when q-bar < 2 (004030)
  - name: dlec_law
    type: sum
    inputs: [erralpd, erali, q_deg_s, sbterm, delet]
    params: {signs: "--+-+", gains: [1, 0.1, 6, 1, 1]}
  - {name: dlec, type: switch, inputs: {cond: qbar_lt_2, a: deleic, b: dlec_law}, units: {y: deg}}
outputs:
  dlec_deg: dlec.y
  erralp_deg: erralp.y
  erralpd_deg: erralpd.y
  erali_deg_x_s: erali.y
  gkal: k_alpha.y
  sbterm_deg: sbterm.y
  delet_deg: delet.y
