# Figure B7 - pitch RCS error signal and jets (once per step, INT <= 1 block 004104-004771).
# Listing 004217-004264. Operative for q-bar <= 20 psf (004217); otherwise jets off and LATPIT
# released (615) - the quantiser's enable input.
diagram: pitch_rcs
doc: "Figure B7 - pitch RCS error E_P = PITERR and jet count; listing 004217-004264"
rate: {sampled: CONTROL_DT}
parameters:
  CONTROL_DT: {value: 0.04, unit: s, doc: "control-system sample interval: RCS logic and once-per-cycle control code (listing: one integration step, 1/IDELT)"}
inputs: [erralp_deg, q_washout_deg_s, qbar_psf]
blocks:
  # EP1 = QDG - .05*CON1(2,2) (filter 2); PITERR = ERRALP - EP1 (004222-004225)
  - {name: piterr, type: sum, inputs: [erralp_deg, q_washout_deg_s], params: {signs: "+-"}, units: {y: deg}}
  - {name: twenty_psf, type: constant, params: {value: 20.0}, units: {y: lbf/ft^2}}
  - {name: qbar_le_20, type: compare, inputs: {a: qbar_psf, b: twenty_psf}, params: {op: le}}
  # |E| <= .2 off; .2 < |E| < .25 latch band; >= .25 two jets (004227-004264)
  - name: jets
    type: quantizer_hysteresis
    inputs: {u: piterr, enable: qbar_le_20}
    params: {thresholds: [0.2, 0.25], levels: [2]}
    units: {y: jets}
  # jets on each side: the positive and negative parts of the signed count
  - {name: no_jets, type: constant, params: {value: 0.0}}
  - {name: minus_jets, type: gain, inputs: {u: jets}, params: {k: -1.0}}
  - {name: neg_jets, type: max, inputs: [minus_jets, no_jets], units: {y: jets}}
  - {name: pos_jets, type: max, inputs: [jets, no_jets], units: {y: jets}}
outputs:
  pitch_jets: jets.y
  pitn: neg_jets.y
  pitp: pos_jets.y
  piterr_deg: piterr.y
