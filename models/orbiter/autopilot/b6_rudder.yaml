# Figure B6 - rudder command delta_r,c = DELRC and rudder rate limit DRMX.
# Listing 005024-005122 (inside the q-bar >= 2, alpha <= 18 deg, M <= 5 branch 004771-004777).
# EY5I = int(EY5) is DERINT row 15. Outside the branch DELRC, EY5 and RLIMITD keep their last
# values (reset 0: 000726, 000740, 000745): sample-and-holds on the branch condition.
# Scan decisions: 005024 "IF(VR -2000.)1554,554,555" and 005030 "IF(VR -2500.)1519,518,518":
# "1554", "1519" are ")554", ")519"; 005041 "CON1(2.6)" = CON1(2,6); 3.4 kept as read;
# 005071 "HMR=QB*7331.*((CHR*DELR +CHB*BETDG)" has one "(" too many: HMR = QB*7331*(CHR*DELR +
# CHB*BETDG) (GCHR, GCHB are referenced only where they are set, 000515-000516).
# RATLIMR = H*10. (000620): 10 deg/s times the control cycle (see B5's RATELIM).
diagram: rudder
doc: "Figure B6 - rudder command and hinge-moment rate limit; listing 005024-005122"
parameters:
  RUDDER_CMD_RATE_deg_s: {value: 10.0, unit: deg/s, doc: "rudder command rate limit; RATLIMR = 10 h per cycle (listing 000620)"}
inputs: [qbar_psf, alpha_deg, mach, vr_ft_s, beta_dot_deg_s, ay_lag_ft_s, delr_deg, beta_deg,
         chr_per_deg, chb_per_deg]
blocks:
  - {name: two_psf, type: constant, params: {value: 2.0}, units: {y: lbf/ft^2}}
  - {name: alpha_18, type: constant, params: {value: 18.0}}
  - {name: mach_5, type: constant, params: {value: 5.0}}
  - {name: qbar_ge_2, type: compare, inputs: {a: qbar_psf, b: two_psf}, params: {op: ge}}
  - {name: alpha_le_18, type: compare, inputs: {a: alpha_deg, b: alpha_18}, params: {op: le}}
  - {name: mach_le_5, type: compare, inputs: {a: mach, b: mach_5}, params: {op: le}}
  - {name: active, type: logic, inputs: [qbar_ge_2, alpha_le_18, mach_le_5], params: {op: and}}
  # K_delta_r = GKR(VR): 2 up to 2000 ft/s, 4 from 2500, linear between (005024-005035)
  - name: k_delta_r
    type: schedule
    inputs: {u: vr_ft_s}
    params: {points: [[2000, 2], [2500, 4]]}
  # EY5 = GKR*(3.4*BATADT - 4.*CON1(2,6)) (005041)
  - {name: ey5_error, type: sum, inputs: [beta_dot_deg_s, ay_lag_ft_s], params: {signs: "+-", gains: [3.4, 4.0]}}
  - {name: ey5_now, type: product, inputs: [k_delta_r, ey5_error]}
  - {name: ey5, type: sample_hold, inputs: {u: ey5_now, trigger: active}, params: {initial: 0.0}, units: {y: deg/s}}
  - {name: ey5i, type: integrator, inputs: {u: ey5}, params: {k: 1.0, initial: 0.0}, units: {y: deg}}
  # DELRC = -EY5 - .05*EY5I (005046)
  - {name: delrc_law, type: sum, inputs: [ey5, ey5i], params: {signs: "--", gains: [1.0, 0.05]}}
  # within RATLIMR of the rudder position DELR (005051-005056), then LIMIT +-22.8 (005062-005066)
  - {name: cycle, type: sample_period}
  - {name: ratlimr, type: gain, inputs: {u: cycle}, params: {k: RUDDER_CMD_RATE_deg_s}, units: {y: deg}}
  - {name: change, type: sum, inputs: [delrc_law, delr_deg], params: {signs: "+-"}}
  - {name: change_limited, type: variable_limiter, inputs: {u: change, limit: ratlimr}}
  - {name: rate_limited, type: sum, inputs: [delr_deg, change_limited]}
  - {name: delrc_limited, type: limiter, inputs: {u: rate_limited}, params: {min: -22.8, max: 22.8}}
  - {name: delrc, type: sample_hold, inputs: {u: delrc_limited, trigger: active}, params: {initial: 0.0}, units: {y: deg}}
  # HMR = QB*7331*(CHR*DELR + CHB*BETDG) (005071); DRMX = 0 if |HMR| >= 9.9E5, else
  # min(21*SQRT(1 - HMR/9.9E5), 10) (005077-005115); RLIMITD = +-DRMX (005117-005121)
  - {name: chr_delr, type: product, inputs: [chr_per_deg, delr_deg]}
  - {name: chb_beta, type: product, inputs: [chb_per_deg, beta_deg]}
  - {name: ch_rudder, type: sum, inputs: [chr_delr, chb_beta]}
  - {name: hmr, type: product, inputs: [qbar_psf, ch_rudder], params: {k: 7331.0}, units: {y: ft-lbf}}
  # 005077 IF(ABS(HMR)-9.9E5): at or above, DRMX = 0; below, 21.*SQRT(1.-HMR/9.9E5) capped
  # at 10 (the pattern of DEMX, b10_actuators.yaml; the [0, 2] limiter only keeps the
  # branch not taken finite).
  - {name: hm_max_rudder, type: constant, params: {value: 9.9e5}}  # units of HMR
  - {name: drmx_zero, type: constant, params: {value: 0.0}}
  - {name: hmr_abs, type: abs, inputs: {u: hmr}}
  - {name: hmr_stalled, type: compare, inputs: {a: hmr_abs, b: hm_max_rudder}, params: {op: ge}}
  - {name: hmr_ratio, type: divide, inputs: {a: hmr, b: hm_max_rudder}}
  - {name: hmr_margin, type: sum, inputs: [hmr_ratio], params: {signs: "-", bias: 1.0}}
  - {name: hmr_margin_real, type: limiter, inputs: {u: hmr_margin}, params: {min: 0.0, max: 2.0}}
  - {name: hmr_root, type: math_function, inputs: {u: hmr_margin_real}, params: {fn: sqrt}}
  - {name: drmx_law, type: gain, inputs: {u: hmr_root}, params: {k: 21.0}}
  - {name: drmx_capped, type: limiter, inputs: {u: drmx_law}, params: {min: 0.0, max: 10.0}}
  - {name: drmx_now, type: switch, inputs: {cond: hmr_stalled, a: drmx_zero, b: drmx_capped}}
  - {name: drmx, type: sample_hold, inputs: {u: drmx_now, trigger: active}, params: {initial: 0.0}, units: {y: deg/s}}
  - {name: drmn, type: gain, inputs: {u: drmx}, params: {k: -1.0}, units: {y: deg/s}}
outputs:
  delrc_deg: delrc.y
  rudder_rate_max_deg_s: drmx.y
  rudder_rate_min_deg_s: drmn.y
  hmr_lbf_ft: hmr.y
  ey5_deg_s: ey5.y
  ey5i_deg: ey5i.y
  gkr: k_delta_r.y
