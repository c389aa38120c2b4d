diagram: unstable_tf
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: tf, type: transfer_function, inputs: {u: c}, params: {num: [1], den: [1, -2, 5]}}
  - {name: tfd, type: transfer_function, inputs: {u: missing_signal}, params: {num: [1], dem: [1, 2]}}
outputs:
  y: tf.y
