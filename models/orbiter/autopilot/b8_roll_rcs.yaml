# Figure B8 - roll RCS error signal and jets (once per step, INT <= 1 block 004104-004771).
# Listing 004107-004216. Operative for q-bar <= 10 psf (004107); otherwise off, LATROL released
# (the quantiser's enable input).
# Scan decisions: 004112 "ERI" = ER1 (cross-reference ER1 004115, 004121); 004134
# "ROLN=ROLPL=0." = ROLN=ROLP=0. (ROLP is referenced at 004134, ROLPL is not).
diagram: roll_rcs
doc: "Figure B8 - roll RCS error E_R = ERROLL and jet count; listing 004107-004216"
rate: {sampled: CONTROL_DT}
parameters:
  CONTROL_DT: {value: 0.04, unit: s, doc: "control-system sample interval: RCS logic and once-per-cycle control code (listing: one integration step, 1/IDELT)"}
# SINALP and TANALP are inputs: the equations of motion's values (001572, 001576).
inputs: [beta_washout_deg, sin_alpha, tan_alpha, r_prime_deg_s, p_deg_s, qbar_psf]
blocks:
  # ER1 = (BETDG - .05*CON1(2,1))*SINALP; ER2 = RPRI/TANALP - PDG; ERROLL = ER2 - ER1 (004112-004121)
  - {name: r_over_tan_alpha, type: divide, inputs: {a: r_prime_deg_s, b: tan_alpha}}
  - {name: er1, type: product, inputs: [beta_washout_deg, sin_alpha]}
  - {name: erroll, type: sum, inputs: [r_over_tan_alpha, p_deg_s, er1], params: {signs: "+--"}, units: {y: deg/s}}
  - {name: ten_psf, type: constant, params: {value: 10.0}, units: {y: lbf/ft^2}}
  - {name: qbar_le_10, type: compare, inputs: {a: qbar_psf, b: ten_psf}, params: {op: le}}
  # |E| <= .05 off; .05-.2 latch band (2 jets); .2-1 two jets; > 1 four jets (004124-004216)
  - name: jets
    type: quantizer_hysteresis
    inputs: {u: erroll, enable: qbar_le_10}
    params: {thresholds: [0.05, 0.2, 1.0], levels: [2, 4]}
    units: {y: jets}
  # jets on each side: the positive and negative parts of the signed count
  - {name: no_jets, type: constant, params: {value: 0.0}}
  - {name: minus_jets, type: gain, inputs: {u: jets}, params: {k: -1.0}}
  - {name: neg_jets, type: max, inputs: [minus_jets, no_jets], units: {y: jets}}
  - {name: pos_jets, type: max, inputs: [jets, no_jets], units: {y: jets}}
outputs:
  roll_jets: jets.y
  roln: neg_jets.y
  rolp: pos_jets.y
  erroll_deg_s: erroll.y
