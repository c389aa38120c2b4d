# A diagram whose input u no block computes (tests/linear/test_cli.cpp: no loop to break at u).
diagram: free_input
inputs: [u]
blocks:
  - {name: x, type: integrator, inputs: {u: u}}
