# A falling ramp and a commanded integrator: closed-form answers for the
# scenario tests. h_ft = H0_FT - SINK_FPS t; V_fps = integral of k*cmd.
diagram: fall
parameters:
  H0_FT: {value: 1000, unit: ft, doc: altitude at t = 0}
  SINK_FPS: {value: 30, unit: ft/s, doc: sink rate}
  ACCEL_GAIN: {value: 2, unit: "-", doc: gain from cmd to dV/dt}
  CNGRATE: {value: 1.0, unit: s, doc: record every step until this time}
  OFTEN: {value: 2.0, unit: s, doc: then record every OFTEN seconds}
  IDELT: {value: 25, unit: 1/s, doc: steps per second}
  ISKEM: {value: 1, unit: "-", doc: "integration scheme 1 RK2, 2 RK4, 3 AM2, 4 AM4"}
run_options: {steps_per_second: IDELT, scheme: ISKEM, record_every_step_until: CNGRATE, record_every: OFTEN}
inputs: [cmd]
blocks:
  - {name: clock, type: scn_clock}
  - {name: altitude, type: scn_fall, params: {y0: H0_FT, rate: SINK_FPS}}
  - {name: accel, type: scn_gain, inputs: {u: cmd}, params: {k: ACCEL_GAIN}}
  - {name: velocity, type: scn_integrator, inputs: {u: accel}}
outputs:
  h_ft: altitude.y
  V_fps: velocity.y
  t_s: clock.y
