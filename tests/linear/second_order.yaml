# A second-order convolution filter 2/(s^2 + 0.8 s + 4) driven by the free input u, beside a
# type-1 hysteresis on u (tests/linear/test_discrete_states.cpp): the filter's state enters
# the sampled linear model, the hysteresis is reported as held.
diagram: second_order
inputs: [u]
blocks:
  - {name: filter, type: convolution_second_order, inputs: {u: u}, params: {form: "K/(s2+Ds+E)", K: 2.0, D: 0.8, E: 4.0}}
  - {name: relay, type: hysteresis, inputs: {u: u}, params: {type: 1, on: 0.5, off: 0.2}}
