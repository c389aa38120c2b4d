diagram: sampled_1e20
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: h, type: gain, inputs: {u: c}, params: {k: 2}, rate: {sampled: 1e20}}
outputs:
  y: h.y
