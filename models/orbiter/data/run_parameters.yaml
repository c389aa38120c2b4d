# Run parameters of the orbiter model: the listing's TABLE, INTEG and LOGIC items and the
# function switches, with their defaults (listing constants section 000221-000563).
# orbiter.yaml declares them (parameters_from); a scenario sets any of them by name.

aero_gains:   # TABLE(39)-TABLE(72): a multiplying gain on every stability and control parameter
  GCLP: {value: 1.0, unit: "-", doc: "gain on Cl_p (TABLE(39), 000473-000540)"}
  GCLR: {value: 1.0, unit: "-", doc: "gain on Cl_r (TABLE(40), 000473-000540)"}
  GCLB: {value: 1.0, unit: "-", doc: "gain on Cl_beta (TABLE(41), 000473-000540)"}
  GCLDA: {value: 1.0, unit: "-", doc: "gain on Cl_delta_a (TABLE(42), 000473-000540)"}
  GCLDR: {value: 1.0, unit: "-", doc: "gain on Cl_delta_r (TABLE(43), 000473-000540)"}
  GCM: {value: 1.0, unit: "-", doc: "gain on Cm (TABLE(44), 000473-000540)"}
  GCMQ: {value: 1.0, unit: "-", doc: "gain on Cm_q (TABLE(45), 000473-000540)"}
  GCME: {value: 1.0, unit: "-", doc: "gain on Cm_delta_e (TABLE(46), 000473-000540)"}
  GCNB: {value: 1.0, unit: "-", doc: "gain on Cn_beta (TABLE(47), 000473-000540)"}
  GCNP: {value: 1.0, unit: "-", doc: "gain on Cn_p (TABLE(48), 000473-000540)"}
  GCNR: {value: 1.0, unit: "-", doc: "gain on Cn_r (TABLE(49), 000473-000540)"}
  GCNDR: {value: 1.0, unit: "-", doc: "gain on Cn_delta_r (TABLE(50), 000473-000540)"}
  GCNDA: {value: 1.0, unit: "-", doc: "gain on Cn_delta_a (TABLE(51), 000473-000540)"}
  GCL: {value: 1.0, unit: "-", doc: "gain on CL (TABLE(52), 000473-000540)"}
  GCD: {value: 1.0, unit: "-", doc: "gain on CD (TABLE(53), 000473-000540)"}
  GCLE: {value: 1.0, unit: "-", doc: "gain on CL_delta_e (TABLE(54), 000473-000540)"}
  GCDE: {value: 1.0, unit: "-", doc: "gain on CD_delta_e (TABLE(55), 000473-000540)"}
  GCYB: {value: 1.0, unit: "-", doc: "gain on CY_beta (TABLE(56), 000473-000540)"}
  GCYDR: {value: 1.0, unit: "-", doc: "gain on CY_delta_r (TABLE(57), 000473-000540)"}
  GCYDA: {value: 1.0, unit: "-", doc: "gain on CY_delta_a (TABLE(58), 000473-000540)"}
  GCLBF: {value: 1.0, unit: "-", doc: "gain on CL_delta_BF (TABLE(59), 000473-000540)"}
  GCDBF: {value: 1.0, unit: "-", doc: "gain on CD_delta_BF (TABLE(60), 000473-000540)"}
  GCMBF: {value: 1.0, unit: "-", doc: "gain on Cm_delta_BF (TABLE(61), 000473-000540)"}
  GCHBF: {value: 1.0, unit: "-", doc: "gain on body-flap hinge moment (TABLE(62), 000473-000540)"}
  GCLSB: {value: 1.0, unit: "-", doc: "gain on CL_delta_SB (TABLE(63), 000473-000540)"}
  GCDSB: {value: 1.0, unit: "-", doc: "gain on CD_delta_SB (TABLE(64), 000473-000540)"}
  GCMSB: {value: 1.0, unit: "-", doc: "gain on Cm_delta_SB (TABLE(65), 000473-000540)"}
  GCYBSB: {value: 1.0, unit: "-", doc: "gain on CY_beta,delta_SB (TABLE(66), 000473-000540)"}
  GCNBSB: {value: 1.0, unit: "-", doc: "gain on Cn_beta,delta_SB (TABLE(67), 000473-000540)"}
  GCLBSB: {value: 1.0, unit: "-", doc: "gain on Cl_beta,delta_SB (TABLE(68), 000473-000540)"}
  GCHSB: {value: 1.0, unit: "-", doc: "gain on speed-brake hinge moment (TABLE(69), 000473-000540)"}
  GCHE: {value: 1.0, unit: "-", doc: "gain on elevon hinge moment (TABLE(70), 000473-000540)"}
  GCHR: {value: 1.0, unit: "-", doc: "gain on rudder hinge moment (delta_r) (TABLE(71), 000473-000540)"}
  GCHB: {value: 1.0, unit: "-", doc: "gain on rudder hinge moment (beta) (TABLE(72), 000473-000540)"}

initial_conditions:   # TABLE(15)-TABLE(38), set at 000443-000470 and used at 000774-001255
  TIC:     {value: 0.0,     unit: s,     doc: "initial time (TABLE(15), 000443)"}
  HAIC:    {value: 400000.0, unit: ft,   doc: "initial altitude (TABLE(29), 000462)"}
  GCLDGIC: {value: 47.84,   unit: deg,   doc: "initial geocentric latitude (TABLE(27), 000457)"}
  RLONDIC: {value: 17.2,    unit: deg,   doc: "initial longitude, east (TABLE(28), 000461)"}
  VIC:     {value: 26046.0, unit: ft/s,  doc: "initial Earth-relative velocity V_R (TABLE(22), 000450)"}
  GAMDGIC: {value: -0.84,   unit: deg,   doc: "initial flight-path angle (TABLE(26), 000456)"}
  PSIEDIC: {value: 336.72,  unit: deg,   doc: "initial heading, from north (TABLE(23), 000452)"}
  ALPDGIC: {value: 34.25,   unit: deg,   doc: "initial angle of attack (TABLE(24), 000453)"}
  BETDGIC: {value: 0.0,     unit: deg,   doc: "initial sideslip (TABLE(25), 000455)"}
  PHIDGIC: {value: -15.0,   unit: deg,   doc: "initial roll angle (TABLE(21), 000447)"}
  PDGIC:   {value: 0.0,     unit: deg/s, doc: "initial roll rate (TABLE(18), 000444)"}
  QDGIC:   {value: 0.0,     unit: deg/s, doc: "initial pitch rate (TABLE(19), 000444)"}
  RDGIC:   {value: 0.0,     unit: deg/s, doc: "initial yaw rate (TABLE(20), 000444)"}
  WXRG:    {value: 0.0,     unit: ft/s,  doc: "constant wind, north, relative geocentric (TABLE(36), 000440)"}
  WYRG:    {value: 0.0,     unit: ft/s,  doc: "constant wind, east (TABLE(37), 000440)"}
  WZRG:    {value: 0.0,     unit: ft/s,  doc: "constant wind, down (TABLE(38), 000440)"}

switches:
  LOGIC1:  {value: 0, unit: bool, doc: "LOGIC(1): 1 bypasses the viscous interaction (001733)"}
  LOGIC2:  {value: 0, unit: bool, doc: "LOGIC(2): 1 replaces the oblate Earth by a sphere, RE = RP = 20,902,910 ft, J = 0 (000750)"}
  FS1:     {value: 0, unit: bool, doc: "function switch 1: 1 = guidance only every GUIDDT (002065)"}
  FS2:     {value: 0, unit: bool, doc: "function switch 2: Adams-Moulton predictor only"}
  FS3:     {value: 0, unit: bool, doc: "function switch 3: single step"}
  FS5:     {value: 0, unit: bool, doc: "function switch 5: 1 = aerodynamic data base (DATAFUN) on the first pass of a step only, held on the others (001721, 003770)"}

integration:
  IDELT:   {value: 25, unit: 1/s, doc: "integration steps per second (INTEG(3), 000231)"}
  ISKEM:   {value: 1,  unit: "-", doc: "integration scheme: 1 RK2, 2 RK4, 3 AM2, 4 AM4 (INTEG(4), 000230)"}
  CONTROL_DT: {value: 0.04, unit: s, doc: "control-system sample interval: RCS logic and once-per-cycle control code (listing: one integration step, 1/IDELT)"}
  CONTROL_SAMPLED: {value: 0, unit: bool, doc: "1 samples the whole autopilot every CONTROL_DT (control held at 25 Hz while the EOM step is shorter); 0 = the listing"}

recording:
  CNGRATE: {value: 0.0, unit: s, doc: "record every step until this time (TABLE(16), 000471)"}
  OFTEN:   {value: 5.0, unit: s, doc: "then record every OFTEN seconds (TABLE(17), 000472)"}

guidance:
  GUIDDT:  {value: 0.04, unit: s, doc: "guidance sampling interval with function switch 1 (TABLE(73), 000410)"}
  ISLECIC: {value: 0, unit: "-", doc: "initial guidance phase ISLECT (INTEG(5), 000467)"}
  NSTRT:   {value: 0, unit: "-", doc: "initial ISTRT: 1 skips the constant-attitude test (INTEG(7), 000407)"}

listing_choices:   # where the project departs from the listing; the listing profile sets both to 1 (docs/verification.md)
  ATMOS3:  {value: 0, unit: bool, doc: "1: the listing's ATMOS3 polynomial atmosphere (ATMOS3, called at 001655); 0: the 1962 standard's defining equations"}
  PASTL0:  {value: 0, unit: bool, doc: "1: the actuators' past commands start at 0 (PASTD = PASTR = PASTL = 0 at 000735, U1 = PASTL at 006007); 0: at the first command"}
