diagram: dup
blocks:
  - {name: c, type: constant, params: {value: 1, value: 2}}
