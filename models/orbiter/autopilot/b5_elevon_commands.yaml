# Figure B5 - right and left elevon panel commands. Listing 003762-003765 (DELE, DELA from the
# panel positions), 005207-005272 (DLEC limit, f(delta_e) aileron limit ABDA, rate limits
# RATELIM relative to the panel positions, position limits).
# q-bar < 2 psf (004771 "IF(QB -2.1665,550,550" = IF(QB-2.)665,550,550): the jump to 665 skips
# the DLEC limit and the DELAC computation, DELAC keeps its value (reset 0, 000727).
# RATELIM = H*20. (000616): the command may move 20 deg/s times the control cycle (h, or the
# autopilot's sample interval when it is sampled), so it follows the run's step.
diagram: elevon_commands
doc: "Figure B5 - left/right elevon commands DLECL, DLECR; listing 003762, 005207-005272"
parameters:
  ELEVON_CMD_RATE_deg_s: {value: 20.0, unit: deg/s, doc: "elevon command rate limit; RATELIM = 20 h per cycle (listing 000616)"}
inputs: [dlec_deg, delac_cmd_deg, qbar_psf, delel_deg, deler_deg]
blocks:
  - {name: two_psf, type: constant, params: {value: 2.0}, units: {y: lbf/ft^2}}
  - {name: qbar_ge_2, type: compare, inputs: {a: qbar_psf, b: two_psf}, params: {op: ge}}
  # CALL LIMIT(DLEC,-35.,20.) (005211), on the q-bar >= 2 path only
  - {name: dlec_limited, type: limiter, inputs: {u: dlec_deg}, params: {min: -35.0, max: 20.0}}
  - {name: dlec_used, type: switch, inputs: {cond: qbar_ge_2, a: dlec_limited, b: dlec_deg}}
  # DELE = .5*(DELER + DELEL), DELA = .5*(DELEL - DELER) (003762-003765)
  - {name: dele, type: sum, inputs: [delel_deg, deler_deg], params: {gains: [0.5, 0.5]}, units: {y: deg}}
  - {name: dela, type: sum, inputs: [delel_deg, deler_deg], params: {signs: "+-", gains: [0.5, 0.5]}, units: {y: deg}}
  # f(delta_e) = ABDA: 20 - DELE above 5, 35 + DELE below -20, 15 between (005214-005232);
  # the schedule equals it on DELE in [-35, 20], the panels' position limits.
  - name: abda
    units: {y: deg}
    type: schedule
    inputs: {u: dele}
    params: {points: [[-35, 0], [-20, 15], [5, 15], [20, 0]]}
  - {name: delac_limited, type: variable_limiter, inputs: {u: delac_cmd_deg, limit: abda}}
  - name: delac
    units: {y: deg}
    type: sample_hold
    inputs: {u: delac_limited, trigger: qbar_ge_2}
    params: {initial: 0.0}
  - {name: cycle, type: sample_period}
  - {name: ratelim, type: gain, inputs: {u: cycle}, params: {k: ELEVON_CMD_RATE_deg_s}, units: {y: deg}}
  # left: DLECL = DLEC + DELAC, within RATELIM of DELEL, then LIMIT(-35, 20) (005241-005250, 005267)
  - {name: left_raw, type: sum, inputs: [dlec_used, delac]}
  - {name: left_change, type: sum, inputs: [left_raw, delel_deg], params: {signs: "+-"}}
  - {name: left_change_limited, type: variable_limiter, inputs: {u: left_change, limit: ratelim}}
  - {name: left_rate_limited, type: sum, inputs: [delel_deg, left_change_limited]}
  - {name: dlecl, type: limiter, inputs: {u: left_rate_limited}, params: {min: -35.0, max: 20.0}, units: {y: deg}}
  # right: DLECR = DLEC - DELAC, within RATELIM of DELER, then LIMIT (005254-005263, 005272)
  - {name: right_raw, type: sum, inputs: [dlec_used, delac], params: {signs: "+-"}}
  - {name: right_change, type: sum, inputs: [right_raw, deler_deg], params: {signs: "+-"}}
  - {name: right_change_limited, type: variable_limiter, inputs: {u: right_change, limit: ratelim}}
  - {name: right_rate_limited, type: sum, inputs: [deler_deg, right_change_limited]}
  - {name: dlecr, type: limiter, inputs: {u: right_rate_limited}, params: {min: -35.0, max: 20.0}, units: {y: deg}}
outputs:
  dlecl_deg: dlecl.y
  dlecr_deg: dlecr.y
  delac_deg: delac.y
  abda_deg: abda.y
  dele_deg: dele.y
  dela_deg: dela.y
