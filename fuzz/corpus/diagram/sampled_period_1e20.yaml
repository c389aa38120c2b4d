diagram: sampled_1e20
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: h, type: sample_hold, inputs: {u: c}, rate: {sampled: 1e20}}
outputs:
  y: h.y
