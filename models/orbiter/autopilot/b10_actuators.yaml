# Figure B10 - actuators: (a) elevon panels, (b) rudder (MODLAG, once per step after the step).
# Listing 005275-005351 (elevon hinge moments and rate limits DEMXR/DEMXL), 006007-006016 (commands
# stored at the major pass), 006166-006226 (CALL MODLAG, rates ELERL/ELERR/RUDR), 000552-000555
# (position limits), 001023-001035 (initial positions).
# Scan decisions: 005324 "RLIMITR(1)==DEMXR" = RLIMITR(1)=-DEMXR; 001035 "X3=DELRL" = X3=DELR.
# The rudder rate limit +-DRMX comes from figure B6 (b6_rudder.yaml).
diagram: actuators
doc: "Figure B10 - elevon and rudder actuators with hinge-moment rate limits; listing 005275-005351, 006166-006226"
parameters:
  DELEIC: {value: 1.0, unit: deg, doc: "initial elevator setting (listing 000466)"}
  DELRIC: {value: 0.0, unit: deg, doc: "initial rudder deflection (listing 000465)"}
  GCHE: {value: 1.0, unit: "-", doc: "gain on the elevon hinge-moment coefficient (listing 000514)"}
  PASTL0:  {value: 0, unit: bool, doc: "1: the actuators' past commands start at 0 (PASTD = PASTR = PASTL = 0 at 000735, U1 = PASTL at 006007); 0: at the first command"}
inputs: [dlecl_deg, dlecr_deg, delrc_deg, qbar_psf, cher, chel, rudder_rate_min_deg_s,
         rudder_rate_max_deg_s]
blocks:
  # HMEC = 19047*QB*GCHE; HMER = HMEC*CHER; HMEL = HMEC*CHEL (005275-005302)
  - {name: gche, type: constant, params: {value: GCHE}}
  - {name: hmer, type: product, inputs: [qbar_psf, gche, cher], params: {k: 19047.0}}
  - {name: hmel, type: product, inputs: [qbar_psf, gche, chel], params: {k: 19047.0}}
  # DEMX, per panel (005304-005351): 005304 IF(ABS(HMER)-1.17E6)893,892,892 -- at or above
  # 1.17E6: 892 DEMXR=0.; below: 893 DEMXR=32.*SQRT(1.-HMER/1.17E6), then 005320
  # IF(DEMXR-20.)876,876,875 / 875 DEMXR=20. (a cap at 20 deg/s). The [0, 2] limiter before
  # the square root changes nothing on the branch taken (|HM| < 1.17E6 puts 1 - HM/1.17E6 in
  # (0, 2)); it keeps the branch not taken finite.
  - {name: hm_max_elevon, type: constant, params: {value: 1.17e6}}  # units of HMER
  - {name: zero, type: constant, params: {value: 0.0}}
  - {name: hmer_abs, type: abs, inputs: {u: hmer}}
  - {name: hmer_stalled, type: compare, inputs: {a: hmer_abs, b: hm_max_elevon}, params: {op: ge}}
  - {name: hmer_ratio, type: divide, inputs: {a: hmer, b: hm_max_elevon}}
  - {name: hmer_margin, type: sum, inputs: [hmer_ratio], params: {signs: "-", bias: 1.0}}
  - {name: hmer_margin_real, type: limiter, inputs: {u: hmer_margin}, params: {min: 0.0, max: 2.0}}
  - {name: hmer_root, type: math_function, inputs: {u: hmer_margin_real}, params: {fn: sqrt}}
  - {name: demxr_law, type: gain, inputs: {u: hmer_root}, params: {k: 32.0}}
  - {name: demxr_capped, type: limiter, inputs: {u: demxr_law}, params: {min: 0.0, max: 20.0}}
  - {name: demxr, type: switch, inputs: {cond: hmer_stalled, a: zero, b: demxr_capped}, units: {y: deg/s}}
  - {name: hmel_abs, type: abs, inputs: {u: hmel}}
  - {name: hmel_stalled, type: compare, inputs: {a: hmel_abs, b: hm_max_elevon}, params: {op: ge}}
  - {name: hmel_ratio, type: divide, inputs: {a: hmel, b: hm_max_elevon}}
  - {name: hmel_margin, type: sum, inputs: [hmel_ratio], params: {signs: "-", bias: 1.0}}
  - {name: hmel_margin_real, type: limiter, inputs: {u: hmel_margin}, params: {min: 0.0, max: 2.0}}
  - {name: hmel_root, type: math_function, inputs: {u: hmel_margin_real}, params: {fn: sqrt}}
  - {name: demxl_law, type: gain, inputs: {u: hmel_root}, params: {k: 32.0}}
  - {name: demxl_capped, type: limiter, inputs: {u: demxl_law}, params: {min: 0.0, max: 20.0}}
  - {name: demxl, type: switch, inputs: {cond: hmel_stalled, a: zero, b: demxl_capped}, units: {y: deg/s}}
  - {name: demxr_neg, type: gain, inputs: {u: demxr}, params: {k: -1.0}}
  - {name: demxl_neg, type: gain, inputs: {u: demxl}, params: {k: -1.0}}
  # CALL MODLAG(PASTL,DELEL,10.,RLIMITL,OLIMITE,U1,X1) etc. (006166-006204). Initial panels
  # DELEL = DELER = DELEIC (001027-001031 with DELAIC = 0, see docs/autopilot.md).
  - name: left_elevon
    units: {y: deg, rate: deg/s}
    type: modlag
    inputs: {u: dlecl_deg, rate_min: demxl_neg, rate_max: demxl}
    params: {gain: 10.0, min: -35.0, max: 20.0, initial: DELEIC, past_zero: PASTL0}
  - name: right_elevon
    units: {y: deg, rate: deg/s}
    type: modlag
    inputs: {u: dlecr_deg, rate_min: demxr_neg, rate_max: demxr}
    params: {gain: 10.0, min: -35.0, max: 20.0, initial: DELEIC, past_zero: PASTL0}
  - name: rudder
    units: {y: deg, rate: deg/s}
    type: modlag
    inputs: {u: delrc_deg, rate_min: rudder_rate_min_deg_s, rate_max: rudder_rate_max_deg_s}
    params: {gain: 20.0, min: -22.8, max: 22.8, initial: DELRIC, past_zero: PASTL0}
  # DELE = .5*(DELER + DELEL), DELA = .5*(DELEL - DELER) (003762-003765)
  - {name: dele, type: sum, inputs: [left_elevon, right_elevon], params: {gains: [0.5, 0.5]}, units: {y: deg}}
  - {name: dela, type: sum, inputs: [left_elevon, right_elevon], params: {signs: "+-", gains: [0.5, 0.5]}, units: {y: deg}}
outputs:
  delel_deg: left_elevon.y
  deler_deg: right_elevon.y
  delr_deg: rudder.y
  elerl_deg_s: left_elevon.rate
  elerr_deg_s: right_elevon.rate
  rudr_deg_s: rudder.rate
  dele_deg: dele.y
  dela_deg: dela.y
  demxl_deg_s: demxl.y
  demxr_deg_s: demxr.y
