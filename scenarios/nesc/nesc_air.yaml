diagram: nesc_air
doc: >
  Environment and aerodynamics of the NESC atmospheric check cases (NASA/TM-2015-218675,
  /work/shared/reference/nesc/CASES.md): U.S. Standard Atmosphere 1962 (= 1976 below 51 km
  geopotential, section 2.6) at the geodetic height, still air; drag-only aerodynamics with a
  constant CD (section 3: sphere and brick; no lift, side force or moments); and the derived
  quantities of the NESC CSV layout (section 2.2) that the rigid body does not output.
  Included by nesc_wgs84.yaml and nesc_round_nonrotating.yaml.
parameters:
  CD: {value: 0.0, unit: "-", doc: "drag coefficient (CASES.md 3; case 1 and 2: 0)"}
  S_REF_ft2: {value: 0.1963495, unit: "ft^2", doc: "reference area (CASES.md 3: sphere 0.1963495, brick 0.22222)"}
  D_REF_ft: {value: 0.5, unit: "ft", doc: "Reynolds-number reference length (not compared)"}
inputs: [height_ft, V_ft_s, u_ft_s, v_ft_s, w_ft_s, vd_ft_s]
blocks:
  - name: atm
    type: atmosphere_1962
    inputs: {altitude_ft: height_ft}
  - name: airdata
    type: air_data
    inputs: {V_ft_s: V_ft_s, rho_slug_ft3: atm.rho_slug_ft3, a_ft_s: atm.a_ft_s, mu_slug_ft_s: atm.mu_slug_ft_s}
    params: {RNREF: D_REF_ft}
  - name: drag                          # body axes: u, v, w are the body air-relative velocity
    type: constant_drag
    inputs: {qbar_lbf_ft2: airdata.qbar_lbf_ft2, u_ft_s: u_ft_s, v_ft_s: v_ft_s, w_ft_s: w_ft_s}
    params: {CD: CD, S_ft2: S_REF_ft2}
  - name: no_moment                     # drag only: no aerodynamic moment about the CM
    type: constant
    params: {value: 0.0}
  - name: climb_rate                    # altitudeRateWrtMsl, ft/min, positive up
    type: gain
    inputs: [vd_ft_s]
    params: {k: -60.0}
  - name: true_airspeed                 # trueAirspeed_nmi_h: ft/s x 0.3048 m/ft x 3600 s/h / 1852 m/nmi
    type: gain
    inputs: [V_ft_s]
    params: {k: 0.5924838012958963}
outputs:
  Fx_lbf: drag.Fx_lbf
  Fy_lbf: drag.Fy_lbf
  Fz_lbf: drag.Fz_lbf
  moment_ftlbf: no_moment
  T_R: atm.T_R
  p_lbf_ft2: atm.p_lbf_ft2
  rho_slug_ft3: atm.rho_slug_ft3
  a_ft_s: atm.a_ft_s
  qbar_lbf_ft2: airdata.qbar_lbf_ft2
  mach: airdata.mach
  tas_kt: true_airspeed
  hdot_ft_min: climb_rate
