# A small rigid airframe for the 6-DOF trim test (tests/linear/test_trim.cpp): angle of attack,
# sideslip and the body rates p, q, r as continuous states (deg, deg/s), linear aerodynamic
# moments with an inertia-coupling term p*r in pitch, and the controls de, da, dr (deg) as
# free inputs. The coefficients (per s, per s^2) are the `gains` of each sum:
#   alpha' = Za alpha + q + Z0               Za = -0.5, Z0 = 4.9 deg/s
#   beta'  = Yb beta + sin(a0) p - cos(a0) r  Yb = -0.1, sin(a0) = 0.17, cos(a0) = 0.98
#   p'     = Lb beta + Lp p + Lr r + Lda da + Ldr dr     -2, -0.8, 0.3, 1.5, 0.4
#   q'     = M0 + Ma alpha + Mq q + Mde de + Mpr p r      0.6, -0.9, -0.7, -1.2, 0.05
#   r'     = Nb beta + Np p + Nr r + Nda da + Ndr dr      1.1, -0.05, -0.35, 0.1, -0.9
diagram: three_axis
inputs: [de, da, dr]
blocks:
  - {name: one, type: constant, params: {value: 1.0}}
  - {name: pr, type: product, inputs: [p, r]}
  - {name: alpha_dot, type: sum, inputs: [alpha, q, one], params: {gains: [-0.5, 1.0, 4.9]}}
  - {name: beta_dot, type: sum, inputs: [beta, p, r], params: {gains: [-0.1, 0.17, -0.98]}}
  - {name: p_dot, type: sum, inputs: [beta, p, r, da, dr], params: {gains: [-2.0, -0.8, 0.3, 1.5, 0.4]}}
  - {name: q_dot, type: sum, inputs: [one, alpha, q, de, pr], params: {gains: [0.6, -0.9, -0.7, -1.2, 0.05]}}
  - {name: r_dot, type: sum, inputs: [beta, p, r, da, dr], params: {gains: [1.1, -0.05, -0.35, 0.1, -0.9]}}
  - {name: alpha, type: integrator, inputs: {u: alpha_dot}, params: {initial: 5.0}}
  - {name: beta, type: integrator, inputs: {u: beta_dot}}
  - {name: p, type: integrator, inputs: {u: p_dot}}
  - {name: q, type: integrator, inputs: {u: q_dot}}
  - {name: r, type: integrator, inputs: {u: r_dot}}
