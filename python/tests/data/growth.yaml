# x' = K x (x(0) = 1): RK2 (Heun) multiplies x by exactly 1 + hK + (hK)^2/2 per step.
diagram: growth
parameters:
  K: {value: -1.0, unit: "1/s", doc: growth rate}
blocks:
  - {name: x, type: integrator, inputs: {u: g}, params: {initial: 1.0}}
  - {name: g, type: gain, inputs: {u: x}, params: {k: K}}
