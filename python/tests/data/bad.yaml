diagram: bad
blocks:
  - {name: a, type: gain, inputs: {u: nowhere}, params: {k: 1}}
  - {name: b, type: gain, inputs: {u: nothere}, params: {k: 1}}
