diagram: cannonball
doc: >
  NASA's cannonball (the sphere of the NESC check cases, NASA/TM-2015-218675) built from its
  DAVE-ML files: cannonball_inertia.dml gives the mass and inertia, read as signals by the
  rigid body; cannonball_aero.dml gives the reference area and the coefficients (drag only:
  CL, CY and the moment coefficients are 0, and the file gives no reference length, so the
  aerodynamic moment is zero). Drag acts along the air-relative velocity. Over the rotating
  WGS-84 Earth with J2 gravity and the 1962 U.S. Standard Atmosphere, still air. The initial
  state is the rigid body's geodetic_ned parameters (body.ic_*), set by a scenario.
  Files copied unchanged from NASA (nasa/simupy-flight NESC_data/All_models).
blocks:
  - name: inertia
    type: daveml
    params: {file: cannonball_inertia.dml}
  - name: aero
    type: daveml
    params: {file: cannonball_aero.dml}
  - name: body
    type: rigid_body_6dof
    inputs: {Fx_lbf: drag, Fy_lbf: drag_y, Fz_lbf: drag_z,
             L_ftlbf: no_moment, M_ftlbf: no_moment, N_ftlbf: no_moment,
             mass_slug: inertia.XMASS, Ixx_slugft2: inertia.XIXX, Iyy_slugft2: inertia.XIYY,
             Izz_slugft2: inertia.XIZZ, Ixy_slugft2: inertia.XIXY, Ixz_slugft2: inertia.XIZX,
             Iyz_slugft2: inertia.XIYZ}
    params: {initial_conditions: geodetic_ned, earth: wgs84}
  - name: atm
    type: atmosphere_1962
    inputs: {altitude_ft: body.height_gd_ft}
  - name: airdata
    type: air_data
    inputs: {V_ft_s: body.V_ft_s, rho_slug_ft3: atm.rho_slug_ft3, a_ft_s: atm.a_ft_s, mu_slug_ft_s: atm.mu_slug_ft_s}
    params: {RNREF: 0.5}
  - name: D                             # drag, lbf
    type: expression
    inputs: {q: airdata.qbar_lbf_ft2, S: aero.SWING, CD: aero.CD}
    params: {expr: "q*S*CD"}
    units: {y: lbf}
  - name: drag                          # body axes: -D v/|v|, zero at rest
    type: expression
    inputs: {D: D, u: body.ub_ft_s, V: body.V_ft_s}
    params: {expr: "V > 0 ? -D*u/V : 0"}
    units: {y: lbf}
  - name: drag_y
    type: expression
    inputs: {D: D, v: body.vb_ft_s, V: body.V_ft_s}
    params: {expr: "V > 0 ? -D*v/V : 0"}
  - name: drag_z
    type: expression
    inputs: {D: D, w: body.wb_ft_s, V: body.V_ft_s}
    params: {expr: "V > 0 ? -D*w/V : 0"}
  - name: no_moment
    type: constant
    params: {value: 0.0}
outputs:
  Fx_lbf: drag
  Fy_lbf: drag_y
  Fz_lbf: drag_z
