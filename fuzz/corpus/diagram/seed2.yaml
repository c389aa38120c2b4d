blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: f, type: convolution_first_order, inputs: {u: c}, params: {form: "K/(s+W)", K: 1, W: 2}}
  - {name: m, type: modlag, inputs: {u: f}, params: {gain: 10, rate_min: -20, rate_max: 20, min: -35, max: 20}}
  - {name: e, type: expression, inputs: {a: m, b: c}, params: {expr: "a*sin(b)+(a>0?1:2)"}}
  - {name: t, type: lookup, inputs: [c], params: {breakpoints: [[0, 1, 2]], values: [0, 1, 4]}}
  - {name: h, type: hysteresis, inputs: {u: t}, params: {type: 2, on: 0.2, off: 0.05}}
  - {name: a, type: sample_hold, inputs: {u: e, trigger: q}}
  - {name: q, type: compare, inputs: [c, t], params: {op: lt}}
  - {name: x, type: unit_delay, inputs: {u: a}}
