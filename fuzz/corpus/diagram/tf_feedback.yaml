diagram: tf_loop
blocks:
  - {name: r, type: constant, params: {value: 1}}
  - {name: e, type: sum, inputs: [r, tf], params: {signs: "+-"}}
  - {name: tf, type: transfer_function, inputs: {u: e}, params: {num: [2], den: [1, 3, 2]}}
outputs:
  y: tf.y
