# Figure B4 - up-down counter (once per step, inside the INT <= 1 block).
# Listing 004076-004103 (previous-step jet counts), 004617-004706 (NUDCTR, GNUD, DELANUD).
# Scan decisions: 004101 "YAWN=YAWN" is YAWNL=YAWN; 004620 "IF(YAWN-YAWN-.1)" is
# IF(YAWN-YAWNL-.1); 004624 "NUDCTR=YAWN-YAWN+.1" is YAWN-YAWNL+.1 (the +-.1 guards the integer
# truncation and has the sign of the difference, as at 832, 834, 836); 004672 "GNUD=RQ8" is
# GNUD=ROQB = 2/(QB+10) (001701; ROQB is referenced at 004672, no RQ8 exists). Counts are whole
# numbers, so truncating d +- .1 gives d. Initial DELANUD = 0: 000604
# DELANUD=DELNDIC is overwritten by 000732 DELANUD=0.
diagram: up_down_counter
doc: "Figure B4 - up-down counter delta_a,UD = DELANUD; listing 004076-004103, 004617-004706"
rate: {sampled: CONTROL_DT}
parameters:
  CONTROL_DT: {value: 0.04, unit: s, doc: "control-system sample interval: RCS logic and once-per-cycle control code (listing: one integration step, 1/IDELT)"}
inputs: [yaw_neg_jets, yaw_pos_jets, roll_neg_jets, roll_pos_jets, vr_ft_s, qbar_psf]
blocks:
  # GNUD = .1 for VR <= 10000 ft/s, else ROQB = 2/(QB+10) (004665-004672, 001701)
  - {name: vr_gnud_low, type: constant, params: {value: 10000.0}}  # ft/s
  - {name: slow, type: compare, inputs: {a: vr_ft_s, b: vr_gnud_low}, params: {op: le}}
  - {name: qb_plus_10, type: sum, inputs: [qbar_psf], params: {bias: 10.0}}
  - {name: two, type: constant, params: {value: 2.0}}
  - {name: roqb, type: divide, inputs: {a: two, b: qb_plus_10}}
  - {name: gnud_slow, type: constant, params: {value: 0.1}}  # deg/count
  - {name: gnud, type: switch, inputs: {cond: slow, a: gnud_slow, b: roqb}, units: {y: deg}}
  # NUDCTR and DELANUD = LIMIT(DELANUD + GNUD*NUDCTR, +-5) (004617-004706): the catalogue
  # up_down_counter keeps the previous jet counts YAWNL ... ROLPL (004076-004103) and the
  # accumulator. Yaw sign -1, roll sign +1: + new negative yaw jets, - new positive yaw jets,
  # - new negative roll jets, + new positive roll jets (only rises count; one yaw and one roll
  # term at most). It truncates d +- .1 to an integer as the listing does; counts are whole
  # numbers, so that is d.
  - name: delanud
    units: {y: deg}
    type: up_down_counter
    inputs: {yaw_neg: yaw_neg_jets, yaw_pos: yaw_pos_jets, roll_neg: roll_neg_jets,
             roll_pos: roll_pos_jets, gain: gnud}
    params: {limit: 5.0, yaw_sign: -1.0, roll_sign: 1.0, initial: 0.0}
outputs:
  delanud_deg: delanud.y
  nudctr: delanud.count
  gnud_deg: gnud.y
