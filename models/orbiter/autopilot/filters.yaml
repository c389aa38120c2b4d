# The six convolution filters of the autopilot (appendix D, first-order 1/(s+W) states).
# Listing: W = CON1(6,n) 000233-000240; NTERM = 2 000627 (scan "2B" = "2."); reset
# 000625-000644; u, udot stored once per step 005764-006006; CALL CONVOL 006166.
# Outputs are the listing's uses: BETDG - .05*CON1(2,n) etc. = Ks/(s+W) with K = 1 and the
# current-pass input (table DI), and CON1(2,6) itself for filter 6.
diagram: autopilot_filters
doc: "Convolution filters 1-6 of control system ten; listing 000232-000240, 005761-006006, 006166"
inputs: [beta_deg, beta_dot_deg_s, q_deg_s, q_dot_deg_s2, r_prime_deg_s, ay_ft_s2]
blocks:
  # 1: beta washout for the roll RCS (ER1, 004112); udot = BATADT (005764).
  - name: f1_beta_roll_rcs
    units: {y: deg}
    type: convolution_first_order
    inputs: {u: beta_deg, udot: beta_dot_deg_s}
    params: {form: "Ks/(s+W)", W: 0.05, K: 1.0, nterm: 2, reconstruction: a}
  # 2: pitch-rate washout for the pitch RCS (EP1, 004222); udot = QDOT*RTD (005770).
  - name: f2_q_pitch_rcs
    units: {y: deg/s}
    type: convolution_first_order
    inputs: {u: q_deg_s, udot: q_dot_deg_s2}
    params: {form: "Ks/(s+W)", W: 0.05, K: 1.0, nterm: 2, reconstruction: a}
  # 3: r' washout, W = 1, for the yaw RCS (RLL, 004327); udot = backward difference (005775).
  - name: f3_rprime_yaw_rcs
    units: {y: deg/s}
    type: convolution_first_order
    inputs: {u: r_prime_deg_s}
    params: {form: "Ks/(s+W)", W: 1.0, K: 1.0, nterm: 2, reconstruction: a}
  # 4: beta washout for the yaw RCS (BLL, 004342); udot = BATADT.
  - name: f4_beta_yaw_rcs
    units: {y: deg}
    type: convolution_first_order
    inputs: {u: beta_deg, udot: beta_dot_deg_s}
    params: {form: "Ks/(s+W)", W: 0.05, K: 1.0, nterm: 2, reconstruction: a}
  # 5: beta washout for the aileron turn coordination (EDELA1, 005127); udot = BATADT.
  - name: f5_beta_aileron
    units: {y: deg}
    type: convolution_first_order
    inputs: {u: beta_deg, udot: beta_dot_deg_s}
    params: {form: "Ks/(s+W)", W: 0.05, K: 1.0, nterm: 2, reconstruction: a}
  # 6: side-acceleration lag 1/(s+2) (CON1(2,6), 004301 and 005041); udot = backward difference (005772).
  - name: f6_ay_lag
    units: {y: ft/s}
    type: convolution_first_order
    inputs: {u: ay_ft_s2}
    params: {form: "1/(s+W)", W: 2.0, K: 1.0, nterm: 2, reconstruction: a}
outputs:
  beta_washout_roll_deg: f1_beta_roll_rcs.y
  q_washout_deg_s: f2_q_pitch_rcs.y
  r_prime_washout_deg_s: f3_rprime_yaw_rcs.y
  beta_washout_yaw_deg: f4_beta_yaw_rcs.y
  beta_washout_aileron_deg: f5_beta_aileron.y
  ay_lag_ft_s: f6_ay_lag.y
