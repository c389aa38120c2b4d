# Figure B4 - up-down counter (once per step, inside the INT <= 1 block).
# Listing 004076-004103 (previous-step jet counts), 004617-004706 (NUDCTR, GNUD, DELANUD).
# Scan decisions: 004101 "YAWN=YAWN" is YAWNL=YAWN; 004620 "IF(YAWN-YAWN-.1)" is
# IF(YAWN-YAWNL-.1); 004624 "NUDCTR=YAWN-YAWN+.1" is YAWN-YAWNL+.1 (the +-.1 guards the integer
# truncation and has the sign of the difference, as at 832, 834, 836); 004672 "GNUD=RQ8" is
# GNUD=ROQB = 2/(QB+10) (001701; ROQB is referenced at 004672, no RQ8 exists). Counts are whole
# numbers, so truncating d +- .1 gives d: the expression uses d. Initial DELANUD = 0: 000604
# DELANUD=DELNDIC is overwritten by 000732 DELANUD=0.
diagram: up_down_counter
doc: "Figure B4 - up-down counter delta_a,UD = DELANUD; listing 004076-004103, 004617-004706"
rate: {sampled: CONTROL_DT}
parameters:
  CONTROL_DT: {value: 0.04, unit: s, doc: "control-system sample interval: RCS logic and once-per-cycle control code (listing: one integration step, 1/IDELT)"}
inputs: [yaw_neg_jets, yaw_pos_jets, roll_neg_jets, roll_pos_jets, vr_ft_s, qbar_psf]
blocks:
  - {name: yawn_prev, type: unit_delay, inputs: {u: yaw_neg_jets}, params: {initial: 0.0}}
  - {name: yawp_prev, type: unit_delay, inputs: {u: yaw_pos_jets}, params: {initial: 0.0}}
  - {name: roln_prev, type: unit_delay, inputs: {u: roll_neg_jets}, params: {initial: 0.0}}
  - {name: rolp_prev, type: unit_delay, inputs: {u: roll_pos_jets}, params: {initial: 0.0}}
  # NUDCTR: + new negative yaw jets, - new positive yaw jets, - new negative roll jets,
  # + new positive roll jets (only rises count; one yaw and one roll term at most)
  - name: nud_count
    type: expression
    inputs: {yn: yaw_neg_jets, ynl: yawn_prev, yp: yaw_pos_jets, ypl: yawp_prev,
             rn: roll_neg_jets, rnl: roln_prev, rp: roll_pos_jets, rpl: rolp_prev}
    params:
      expr: "(yn - ynl > 0.1 ? yn - ynl : (yp - ypl > 0.1 ? ypl - yp : 0)) + (rn - rnl > 0.1 ? rnl - rn : (rp - rpl > 0.1 ? rp - rpl : 0))"
  # GNUD = .1 for VR <= 10000 ft/s, else ROQB = 2/(QB+10) (004665-004672)
  - name: gnud
    type: expression
    inputs: {vr: vr_ft_s, qb: qbar_psf}
    params: {expr: "vr <= 10000 ? 0.1 : 2/(qb + 10)"}
  # DELANUD = LIMIT(DELANUD + GNUD*NUDCTR, +-5) (004674-004703)
  - {name: delanud_prev, type: unit_delay, inputs: {u: delanud}, params: {initial: 0.0}}
  - name: delanud_sum
    type: expression
    inputs: {prev: delanud_prev, g: gnud, n: nud_count}
    params: {expr: "prev + g*n"}
  - {name: delanud, type: limiter, inputs: {u: delanud_sum}, params: {min: -5.0, max: 5.0}}
outputs:
  delanud_deg: delanud.y
  nudctr: nud_count.y
  gnud_deg: gnud.y
