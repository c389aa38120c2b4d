diagram: seed
parameters:
  K: {value: 2.0, unit: "-", doc: gain}
inputs: [u]
blocks:
  - {name: g, type: gain, inputs: {u: u}, params: {k: K}}
  - {name: s, type: sum, inputs: [g, u], params: {signs: "+-"}}
  - {name: l, type: limiter, inputs: {u: s}, params: {min: -1, max: 1}, rate: step}
  - {name: i, type: integrator, inputs: {u: l}, params: {k: 1, initial: 0}}
outputs:
  y: i.y
