# Entry digital autopilot (appendix B, figures B1-B10): control system ten of the listing,
# 003650-006226, with the six convolution filters (000232-000240, 006166) and the actuators.
# This file computes the shared signals ERRPHI's companions r' and beta-dot (004002-004010) and
# wires the figures together. Jet counts go to the RCS-moment model (rcs_moments, 004706-004731).
diagram: autopilot
doc: "Entry digital autopilot, figures B1-B10; listing 003650-006226"
inputs: [alpha_cmd_deg, phi_cmd_deg, alpha_deg, sin_alpha, cos_alpha, tan_alpha, beta_deg, phi_deg,
         sin_phi, cos_theta, p_deg_s, q_deg_s,
         r_deg_s, q_dot_rad_s2, v_ft_s, vr_ft_s, mach, qbar_psf, ay_ft_s2, chr_per_deg,
         chb_per_deg, cher, chel]
blocks:
  # FGV = RTD*GE*SINPHI*COSTHE*VI, GE = 32.217 ft/s^2, VI = 1/V; RPRI = RDG - FGV (004002-004006).
  # SINPHI and COSTHE are inputs: the listing's values from the equations of motion (001322,
  # 001331, the rigid body's sin_phi and cos_theta), not formed again from PHIDG and THEDG.
  - {name: fgv_v, type: product, inputs: [sin_phi, cos_theta], params: {k: 1845.898128572973}, units: {y: deg*ft/s^2}}  # RTD*GE = (180/pi)*32.217 deg ft/s^2
  - {name: fgv, type: divide, inputs: {a: fgv_v, b: v_ft_s}, units: {y: deg/s}}
  - {name: r_prime, type: sum, inputs: [r_deg_s, fgv], params: {signs: "+-"}, units: {y: deg/s}}
  # BATADT = PDG*SINALP - RPRI*COSALP (004010); SINALP, COSALP, TANALP are inputs (001572-001576)
  - {name: p_sin_alpha, type: product, inputs: [p_deg_s, sin_alpha], units: {y: deg/s}}
  - {name: rp_cos_alpha, type: product, inputs: [r_prime, cos_alpha], units: {y: deg/s}}
  - {name: beta_dot, type: sum, inputs: [p_sin_alpha, rp_cos_alpha], params: {signs: "+-"}, units: {y: deg/s}}
  # ERRPHI = PHICM - PHIDG (003776), used by B3(a) and B9(b)
  - {name: errphi, type: sum, inputs: [phi_cmd_deg, phi_deg], params: {signs: "+-"}, units: {y: deg}}
  # QDOT*RTD (005770)
  - {name: q_dot_deg_s2, type: gain, inputs: {u: q_dot_rad_s2}, params: {k: 57.29577951308232}, units: {y: deg/s^2}}
subsystems:
  # Ordered so that every subsystem export is declared before it is used; the three feedback
  # edges from the actuators (MODLAG outputs are states) name the blocks' ports directly.
  - name: filters
    file: filters.yaml
    inputs: {beta_deg: beta_deg, beta_dot_deg_s: beta_dot, q_deg_s: q_deg_s,
             q_dot_deg_s2: q_dot_deg_s2, r_prime_deg_s: r_prime, ay_ft_s2: ay_ft_s2}
  - name: speedbrake_bodyflap
    file: b1_speedbrake_bodyflap.yaml
    inputs: {vr_ft_s: vr_ft_s}
  - name: elevator
    file: b2_elevator.yaml
    inputs: {alpha_cmd_deg: alpha_cmd_deg, alpha_deg: alpha_deg, q_deg_s: q_deg_s,
             vr_ft_s: vr_ft_s, mach: mach, qbar_psf: qbar_psf,
             delsb_deg: speedbrake_bodyflap.delsb_deg}
  - name: pitch_rcs
    file: b7_pitch_rcs.yaml
    inputs: {erralp_deg: elevator.erralp_deg, q_washout_deg_s: filters.q_washout_deg_s,
             qbar_psf: qbar_psf}
  - name: roll_rcs
    file: b8_roll_rcs.yaml
    inputs: {beta_washout_deg: filters.beta_washout_roll_deg, sin_alpha: sin_alpha, tan_alpha: tan_alpha,
             r_prime_deg_s: r_prime, p_deg_s: p_deg_s, qbar_psf: qbar_psf}
  - name: yaw_rcs
    file: b9_yaw_rcs.yaml
    inputs: {alpha_deg: alpha_deg, sin_alpha: sin_alpha, cos_alpha: cos_alpha, mach: mach, qbar_psf: qbar_psf,
             beta_dot_deg_s: beta_dot,
             ay_lag_ft_s: filters.ay_lag_ft_s, errphi_deg: errphi,
             r_prime_deg_s: r_prime, r_prime_washout_deg_s: filters.r_prime_washout_deg_s,
             beta_washout_deg: filters.beta_washout_yaw_deg}
  - name: up_down_counter
    file: b4_up_down_counter.yaml
    inputs: {yaw_neg_jets: yaw_rcs.yawn, yaw_pos_jets: yaw_rcs.yawp,
             roll_neg_jets: roll_rcs.roln, roll_pos_jets: roll_rcs.rolp,
             vr_ft_s: vr_ft_s, qbar_psf: qbar_psf}
  - name: aileron
    file: b3_aileron.yaml
    inputs: {qbar_psf: qbar_psf, mach: mach, alpha_deg: alpha_deg, sin_alpha: sin_alpha,
             cos_alpha: cos_alpha, tan_alpha: tan_alpha, errphi_deg: errphi,
             p_deg_s: p_deg_s, r_prime_deg_s: r_prime,
             beta_washout_deg: filters.beta_washout_aileron_deg,
             delanud_deg: up_down_counter.delanud_deg}
  - name: elevon_commands
    file: b5_elevon_commands.yaml
    inputs: {dlec_deg: elevator.dlec_deg, delac_cmd_deg: aileron.delac_cmd_deg,
             qbar_psf: qbar_psf, delel_deg: actuators.left_elevon.y,
             deler_deg: actuators.right_elevon.y}
  - name: rudder
    file: b6_rudder.yaml
    inputs: {qbar_psf: qbar_psf, alpha_deg: alpha_deg, mach: mach, vr_ft_s: vr_ft_s,
             beta_dot_deg_s: beta_dot, ay_lag_ft_s: filters.ay_lag_ft_s,
             delr_deg: actuators.rudder.y, beta_deg: beta_deg, chr_per_deg: chr_per_deg,
             chb_per_deg: chb_per_deg}
  - name: actuators
    file: b10_actuators.yaml
    inputs: {dlecl_deg: elevon_commands.dlecl_deg, dlecr_deg: elevon_commands.dlecr_deg,
             delrc_deg: rudder.delrc_deg, qbar_psf: qbar_psf, cher: cher, chel: chel,
             rudder_rate_min_deg_s: rudder.rudder_rate_min_deg_s,
             rudder_rate_max_deg_s: rudder.rudder_rate_max_deg_s}
outputs:
  delel_deg: actuators.delel_deg
  deler_deg: actuators.deler_deg
  delr_deg: actuators.delr_deg
  dele_deg: actuators.dele_deg
  dela_deg: actuators.dela_deg
  delsb_deg: speedbrake_bodyflap.delsb_deg
  delbf_deg: speedbrake_bodyflap.delbf_deg
  roln: roll_rcs.roln
  rolp: roll_rcs.rolp
  pitn: pitch_rcs.pitn
  pitp: pitch_rcs.pitp
  yawn: yaw_rcs.yawn
  yawp: yaw_rcs.yawp
  errphi_deg: errphi.y
  erralp_deg: elevator.erralp_deg
