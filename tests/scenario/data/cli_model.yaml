# A model with no blocks (the arfds binary has no test blocks): parameters,
# a free input and the listing's record and step parameters, for CLI tests.
diagram: cli_model
parameters:
  K_GAIN: {value: 2, unit: "-", doc: a gain nobody uses}
  IDELT: {value: 10, unit: 1/s, doc: steps per second}
  FS3: {value: 0, unit: "-", doc: "function switch 3, single step"}
run_options: {steps_per_second: IDELT, single_step: FS3}
inputs: [cmd]
