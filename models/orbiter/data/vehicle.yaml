# Space Shuttle orbiter vehicle data for the TM X-3496 (ARFDS) entry simulation.
#
# Sources: table I of the report (physical characteristics) and the constants the
# listing sets at 000410-000563; the RCS jet moments and aerodynamic-interference
# factors are table BI of appendix B (listing DATA statements TAB1A..TAB8A, TAB3,
# TAB7 and the FUNC1 calls at 003650-003725). Every value carries its unit; the
# comment gives the listing address (or table) it comes from.
#
# Read by models/physics/aero_vehicle.cpp (mass, geometry, offsets, hinge
# references), aero_database.cpp (aero:), rcs_interference.cpp (rcs:).

mass_properties:
  WEIGHT: {value: 182986.0, unit: lb}          # 000422 WEIGHT=182986. (table I: 83 001 kg)
  EX:  {value: 759000.0,  unit: slug-ft^2}     # 000424 EX=759000.   I_XX
  EY:  {value: 5765000.0, unit: slug-ft^2}     # 000425 EY=5765000.  I_YY
  EZ:  {value: 5912000.0, unit: slug-ft^2}     # 000427 EZ=5912000.  I_ZZ
  EXZ: {value: 131000.0,  unit: slug-ft^2}     # 000432 EXZ=131000.  I_XZ
  EXY: {value: 0.0,       unit: slug-ft^2}     # 000430 EXY=EYZ=0.
  EYZ: {value: 0.0,       unit: slug-ft^2}     # 000430 EXY=EYZ=0.
  # 000251 PTS=1./32.174: mass = WEIGHT*PTS slug (000667), ACCEL in g = |a|*PTS (005474)
  G0:  {value: 32.174,    unit: ft/s^2}        # 000251 PTS=1./32.174

reference_geometry:
  S:     {value: 2690.0,       unit: ft^2}     # 000417 S=2690.  wing reference area
  CHORD: {value: 39.5666667,   unit: ft}       # 000411 CHORD=39.5666667  mean aerodynamic chord
  SPAN:  {value: 78.056666667, unit: ft}       # 000414 SPAN=78.056666667
  RNREF: {value: 110.7,        unit: ft}       # 000421 RNREF=110.7  Reynolds-number length (001705)

# Centre-of-gravity position relative to the aero moment reference point, body
# axes, x forward, y right, z down (appendix C symbol list). Listing 005572-005672
# moves the moments with M_cg = M_ref - off x F, i.e. L gets +ZOFF*FY - YOFF*FZ.
cg_offsets:
  XOFF: {value: 0.0,   unit: ft}               # 000433 XOFF=ZOFF=0.
  YOFF: {value: 0.125, unit: ft}               # 000435 YOFF=.125  (1.5 in right)
  ZOFF: {value: 0.0,   unit: ft}               # 000433 XOFF=ZOFF=0.

control_surfaces:
  DELBF: {value: -11.7, unit: deg}             # 000436 DELBF=-11.7  body flap, fully up
  elevon_area:  {value: 210.0,  unit: ft^2}    # table I (19.51 m^2)
  elevon_chord: {value: 7.56,   unit: ft}      # table I (2.30 m)
  rudder_area:  {value: 100.15, unit: ft^2}    # table I (9.30 m^2)
  rudder_chord: {value: 6.1,    unit: ft}      # table I (1.86 m)
  bodyflap_area:  {value: 135.0, unit: ft^2}   # table I (12.54 m^2)
  bodyflap_chord: {value: 6.75,  unit: ft}     # table I (2.06 m)
  # The listing's hinge-moment constants are S*c with S in ft^2 and c in inches
  # (210 ft^2 x 90.7 in = 19047; 100.15 ft^2 x 73.2 in = 7331), so qbar*S*c*CH
  # is in in-lbf; the limits 1.17E6 (005304) and 9.9E5 (005077) use that unit.
  elevon_hinge_ref: {value: 19047.0, unit: ft^2-in}   # 005275 HMEC=19047.*QB*GCHE
  rudder_hinge_ref: {value: 7331.0,  unit: ft^2-in}   # 005071 HMR=QB*7331.*(...)

# Aerodynamic data base (DATAFUN, called at 001725). Each coefficient: its CSV
# (relative to this file) and the DRIVER-common variable (listing 000003
# COMMON/DRIVER/ALPDG,MACH,DELSB,DELE,DELBF,DELEL,DELER) bound to each CSV axis,
# in the CSV's column order. Flight variables: mach, alpha_deg, de_deg, dsb_deg,
# dbf_deg, del_deg (left panel), der_deg (right panel). A CSV axis `dpanel_deg`
# binds to del_deg or der_deg.
aero:
  directory: aero
  coefficients:
    CL:    {file: CL.csv,    args: [mach, alpha_deg]}
    CD:    {file: CD.csv,    args: [mach, alpha_deg]}
    CM:    {file: CM.csv,    args: [mach, alpha_deg]}
    CYB:   {file: CYB.csv,   args: [mach, alpha_deg]}
    CNB:   {file: CNB.csv,   args: [mach, alpha_deg]}
    CLB:   {file: CLB.csv,   args: [mach, alpha_deg]}
    CYDR:  {file: CYDR.csv,  args: [mach, alpha_deg]}
    CLDR:  {file: CLDR.csv,  args: [mach, alpha_deg]}
    CNDR:  {file: CNDR.csv,  args: [mach, alpha_deg]}
    CLE:   {file: CLE.csv,   args: [mach, alpha_deg, de_deg]}
    CDE:   {file: CDE.csv,   args: [mach, alpha_deg, de_deg]}
    CME:   {file: CME.csv,   args: [mach, alpha_deg, de_deg]}
    CYDA:  {file: CYDA.csv,  args: [mach, alpha_deg]}
    CLDA:  {file: CLDA.csv,  args: [mach, alpha_deg]}
    CNDA:  {file: CNDA.csv,  args: [mach, alpha_deg]}
    CLSB:  {file: CLSB.csv,  args: [mach, alpha_deg, dsb_deg]}
    CDSB:  {file: CDSB.csv,  args: [mach, alpha_deg, dsb_deg]}
    CMSB:  {file: CMSB.csv,  args: [mach, alpha_deg, dsb_deg]}
    CYBSB: {file: CYBSB.csv, args: [mach, alpha_deg, dsb_deg]}
    CNBSB: {file: CNBSB.csv, args: [mach, alpha_deg, dsb_deg]}
    CLBSB: {file: CLBSB.csv, args: [mach, alpha_deg, dsb_deg]}
    CHSB:  {file: CHSB.csv,  args: [mach, alpha_deg, dsb_deg]}
    CHR:   {file: CHR.csv,   args: [mach, alpha_deg]}
    CHB:   {file: CHB.csv,   args: [mach, alpha_deg]}
    CHQ:   {file: CHQ.csv,   args: [mach, alpha_deg]}   # extra: no listing equation uses it (the scan's FUNCNAM "CHQ" is CMQ)
    CNR:   {file: CNR.csv,   args: [mach, alpha_deg]}
    CLR:   {file: CLR.csv,   args: [mach, alpha_deg]}
    CNP:   {file: CNP.csv,   args: [mach, alpha_deg]}
    CLP:   {file: CLP.csv,   args: [mach, alpha_deg]}
    CMQ:   {file: CMQ.csv,   args: [mach, alpha_deg]}
    CLBF:  {file: CLBF.csv,  args: [mach, alpha_deg, dbf_deg]}
    CDBF:  {file: CDBF.csv,  args: [mach, alpha_deg, dbf_deg]}
    CMBF:  {file: CMBF.csv,  args: [mach, alpha_deg, dbf_deg]}
    CHBF:  {file: CHBF.csv,  args: [mach, alpha_deg, dbf_deg]}
    CHER:  {file: CHER.csv,  args: [mach, alpha_deg, der_deg]}   # right panel DELER
    CHEL:  {file: CHEL.csv,  args: [mach, alpha_deg, del_deg]}   # left panel DELEL

# Hypersonic viscous interaction (appendix C "Viscous Equations", listing 001733-002063).
viscous:
  mach_min:      {value: 4.0,         unit: "-"}            # 001735 IF(MACH.LT.4.)GO TO 706
  vbar_c:        {value: 0.007,       unit: "-"}            # 002031, 002037
  EA:            {value: 0.636,       unit: "-"}            # 002045 viscous axial exponent
  cm_arm:        {value: 0.11583825,  unit: "-"}            # 002057 CMV=DCAF*.11583825
  TW_start:      {value: 1000.0,      unit: degR}           # 000612 TW=1000. (appendix C: 556 K)
  TW_tolerance:  {value: 1.0,         unit: degR}           # 002002 (appendix C: 0.56 K)

rcs:
  # Ideal moment of one jet (table BI; listing 004706-004731 constants).
  roll_jet_moment:  {value: 8250.0,  unit: ft-lbf}   # L_RJ, 004706 EMX=8250.*(...)
  pitch_jet_moment: {value: 28267.5, unit: ft-lbf}   # M_PJ, 004715 EMY=28267.5*(...)
  yaw_jet_moment:   {value: 28675.5, unit: ft-lbf}   # N_YJ, 004731 EMZ=28675.5*(...)
  # Propellant per jet-second: 750 lbf / 242 s (000550 TISPH=750./242.), 004762.
  fuel_per_jet_second: {value: 3.0991735537190084, unit: lb/s}   # 000550 TISPH=750./242.
  # Interference factors, table BI. Below and at qbar 20 psf every factor is a
  # function of qbar (clamped 0..20 psf, 003653); above 20 psf C_LN and C_MN are
  # functions of Mach (clamped 2..30, 003656). Breakpoints are the listing's DATA
  # tables (TABTAB1 0,5,..,20; TABTAB2 0,2.5,5,10,15,20); table BI's 2.5-psf row
  # of the 5-point tables is their linear interpolation.
  interference:
    qbar_table_max: {value: 20.0, unit: psf}          # 003661 IF(QB-20.)511,511,512
    KL:  {x_name: qbar_psf, x: [0, 5, 10, 15, 20],      y: [0.746, 0.63, 0.533, 0.475, 0.436]}   # TAB1A
    CLN: {x_name: qbar_psf, x: [0, 2.5, 5, 10, 15, 20], y: [-0.624, -0.953, -1.069, -1.069, -1.069, -1.069]}   # TAB2A ("-624" in the scan)
    KMU: {x_name: qbar_psf, x: [0, 20],                 y: [1.0, 1.0]}                             # TAB3=1.
    KMD: {x_name: qbar_psf, x: [0, 5, 10, 15, 20],      y: [0.74, 0.616, 0.541, 0.512, 0.493]}     # TAB4A
    CMN: {x_name: qbar_psf, x: [0, 5, 10, 15, 20],      y: [0.0, 0.076, 0.114, 0.133, 0.152]}      # TAB5A
    CML: {x_name: qbar_psf, x: [0, 5, 10, 15, 20],      y: [0.13, 0.192, 0.23, 0.244, 0.253]}      # TAB6A
    KN:  {x_name: qbar_psf, x: [0, 20],                 y: [1.02, 1.02]}                           # TAB7=1.02
    CNL: {x_name: qbar_psf, x: [0, 2.5, 5, 10, 15, 20], y: [-0.141, -0.115, -0.111, -0.111, -0.111, -0.111]}   # TAB8A ("-141" in the scan)
    CLN_high_q: {x_name: mach, x: [2, 5, 10, 30], y: [-0.701, -0.934, -1.166, -1.069]}   # TAB22A ("-701" in the scan)
    CMN_high_q: {x_name: mach, x: [2, 5, 10, 30], y: [0.076, 0.076, 0.076, 0.152]}      # TAB55A
