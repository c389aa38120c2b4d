# Figure B1 - body-flap and speed-brake schedules.
# Listing 003727-003762 (DELSB function of VR), 000436 (DELBF = -11.7, no other assignment).
# The five DELSB branches meet at their corners (85+.0425*(8000-10000) = 0, 55+.06*500 = 85),
# so one clamped piecewise-linear schedule reproduces them. 003750 "IF(VR-4000.1677,677,676":
# ".1" is the scan's ")".
diagram: speedbrake_bodyflap
doc: "Figure B1 - speed brake vs Earth-relative velocity, body flap constant; listing 003727-003762, 000436"
parameters:
  DELBF: {value: -11.7, unit: deg, doc: "body-flap deflection, positive down (listing 000436)"}
inputs: [vr_ft_s]
blocks:
  - name: delsb
    units: {y: deg}
    type: schedule
    inputs: {u: vr_ft_s}
    params: {points: [[4000, 55], [4500, 85], [8000, 85], [10000, 0]]}
  - name: delbf
    units: {y: deg}
    type: constant
    params: {value: DELBF}
outputs:
  delsb_deg: delsb.y
  delbf_deg: delbf.y
