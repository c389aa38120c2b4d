# Entry guidance constants, NASA TM X-3496 appendix A (table AI) and the listing.
#
# Every value is {value, unit}; the comment gives the listing address it comes from.
# Ranges are in nautical miles as in the listing (TRANGE is nmi: 002265), so RPT and
# RPT1 are the DATA values in nmi; table AI prints them converted to feet
# (1.3841391e6 ft = 227.8 nmi, 75 951.4 ft = 12.5 nmi at CNMFS).
# Read by models/orbiter/guidance_constants.cpp; the loader checks every unit.

table_ai:
  GS:     {value: 32.2,          unit: ft/s^2}   # 000007 DATA GS/32.2/
  CNMFS:  {value: 1.6457883e-4,  unit: nmi/ft}   # 000007 DATA CNMFS  feet -> nautical miles
  ATK:    {value: 3437.746771,   unit: nmi}      # 000007 DATA ATK  Earth radius in nmi (= 180*60/pi, nmi per radian)
  GSTART: {value: 0.05,          unit: g}        # 000007 DATA GSTART/.05/
  RPT:    {value: 227.8,         unit: nmi}      # 000007 DATA RPT/227.8/  (table AI: 1.3841391e6 ft)
  VSAT:   {value: 25766.1973,    unit: ft/s}     # 000007 DATA VSAT  (table AI rounds to 25 766.2)
  VQ:     {value: 7000.0,        unit: ft/s}     # 000007 DATA VQ/7000./
  ALMN1:  {value: 0.7986355,     unit: "-"}      # 000007 DATA ALMNI (= ALMN1, cos 37 deg), outside deadband
  ALFM:   {value: 25.0,          unit: ft/s^2}   # 000007 DATA ALFM/25./
  RPT1:   {value: 12.5,          unit: nmi}      # 000007 DATA RPT1/12.5/  (table AI: 75 951.4 ft)
  RAZ:    {value: -0.7679448709, unit: rad}      # 000007 DATA RAZ  runway azimuth (-44 deg)
  # RTE: table AI prints 2.090977347e7 ft, the listing DATA 20909773.5 ft. They differ by
  # 0.03 ft; the listing is the ground truth, so its value is used.
  RTE:    {value: 20909773.5,    unit: ft}       # 000007 DATA RTE /20909773.5/
  DBAR:   {value: 48000.0,       unit: ft}       # 000007 DATA DBAR
  RTURN:  {value: 15200.0,       unit: ft}       # 000007 DATA RTURN
  ALMN2:  {value: 0.9659258262,  unit: "-"}      # 000007 DATA ALMN2 (cos 15 deg), inside deadband
  EEF4:   {value: 2.0e6,         unit: ft^2/s^2} # 000007 DATA EEF4
  DF:     {value: 19.09,         unit: ft/s^2}   # 000007 DATA DF/19.09/
  GCLATT: {value: 34.55577617,   unit: deg}      # 000263 GCLATT=DTR*34.55577617 (geocentric)
  RLONT:  {value: -120.5338,     unit: deg}      # 000254 RLONT=DTR*(-120.5338)
  PI:     {value: 3.1415926535,  unit: "-"}      # 000241 PI=3.1415926535 (the listing's truncated pi; DTR, RTD, HPI, TPI follow)

# Values the reset section gives the guidance state (000575-000610).
reset:
  VBB: {value: 20500.0,      unit: ft/s}         # 000607 VBB=20500.
  YB:  {value: 0.3054326191, unit: rad}          # 000610 YB=.3054326191 (17.5 deg)
  BA1: {value: 0.0,          unit: deg}          # 000606 BAI=0. (= BA1)

# Sampling test at 002072: guidance runs when AMOD(T+.0025,GUIDDT)-.005 <= 0.
sampling:
  offset: {value: 0.0025, unit: s}
  window: {value: 0.005,  unit: s}

aero:
  XLOD_MIN: {value: 0.5, unit: "-"}              # 002113 IF(XLOD-.5) ... XLOD=.5

# Atmosphere scale height HS(V), 002126-002151.
scale_height:
  V_LOW:    {value: 15000.0, unit: ft/s}         # 002126 IF(V-15000.)
  V_HIGH:   {value: 22000.0, unit: ft/s}         # 002130 IF(V-22000.)
  LOW_A:    {value: 19777.7, unit: ft}           # 002133 HS=19777.7 +.48148*V
  LOW_B:    {value: 0.48148, unit: s}
  HIGH_A:   {value: 62750.0, unit: ft}           # 002137 HS=62750. -1.625*V
  HIGH_B:   {value: 1.625,   unit: s}
  HS_MIN:   {value: 20500.0, unit: ft}           # 002142 IF(HS-20500.) ... HS=20500.
  HS_MID:   {value: 27000.0, unit: ft}           # 002147 HS=27000.

targeting:
  TAP_MIN: {value: 1.0e-10, unit: ft}            # 002323 IF(ABS(TAP(J))-1.E-10)

# Lateral deadband YB(V) and minimum-roll L/D limit LMN, 002365-002421.
lateral:
  YB_FREEZE: {value: 0.0890117918,   unit: rad}     # 002365 IF(YB -.0890117918) (5.1 deg)
  YB_A:      {value: -0.1308996939,  unit: rad}     # 002370 YB=-.1308996939 +.0001090830783*V
  YB_B:      {value: 0.0001090830783, unit: rad/(ft/s)}
  YB_MAX:    {value: 0.3054326191,   unit: rad}     # 002373 (17.5 deg)
  YB_MIN:    {value: 0.0872664626,   unit: rad}     # 002376 (5 deg)
  LMN_MARGIN: {value: 0.03,          unit: rad}     # 002407 IF(ABS(DELAZ) -(YB-.03))
  V_LMN_LOW: {value: 3500.0,         unit: ft/s}    # 002416 IF(V-3500.)
  ALMN_LOW:  {value: 0.93969,        unit: "-"}     # 002421 LMN=.93969*XLOD (cos 20 deg)

# Controller gains C16(DRAG), C17(DRAG), 002423-002462.
gains:
  C17_A:      {value: 0.00678,   unit: s/ft}        # 002423 C17=.00678 -.000264*DRAG
  C17_B:      {value: 0.000264,  unit: s^3/ft^2}
  DRAG_HIGH:  {value: 40.0,      unit: ft/s^2}      # 002426 IF(DRAG-40.)
  C16_HIGH:   {value: 0.065,     unit: s^2/ft}      # 002431 C16=.065
  DRAG_MID:   {value: 20.0,      unit: ft/s^2}      # 002433 IF(DRAG-20.)
  C16_MID_A:  {value: 0.105,     unit: s^2/ft}      # 002436 C16=.105 -.001*DRAG
  C16_MID_B:  {value: 0.001,     unit: s^4/ft^2}
  DRAG_LOW:   {value: 7.5,       unit: ft/s^2}      # 002442 IF(DRAG-7.5)
  C16_LOW_A:  {value: 0.1794,    unit: s^2/ft}      # 002445 C16=.1794 -.00472*DRAG
  C16_LOW_B:  {value: 0.00472,   unit: s^4/ft^2}
  C16_MIN_A:  {value: 0.35,      unit: s^2/ft}      # 002451 C16=.35 -.0274667*DRAG
  C16_MIN_B:  {value: 0.0274667, unit: s^4/ft^2}
  C17_MIN_A:  {value: 0.014,     unit: s/ft}        # 002454 C17=.014 -.00122667*DRAG
  C17_MIN_B:  {value: 0.00122667, unit: s^3/ft^2}
  C17_FLOOR:  {value: 0.003,     unit: s/ft}        # 002457 IF(C17-.003) ... C17=.003

# Altitude-rate bias C4 + C5*V, 002464-002527: segment i applies while V > V_BREAK[i]
# (first match); below the last break the last pair applies. The printed breaks 6845
# and 5800 leave small steps in C4+C5*V (-65 vs -67.1 at 6845; -100 vs -106.0 at 5800)
# where the other breaks are continuous; the scan is kept as printed (no other source).
rdot_bias:
  V_BREAK: {values: [13600.0, 13100.0, 6845.0, 6375.0, 5800.0], unit: ft/s}
  C4:      {values: [0.0, -1768.0, -65.0, -546.25, -100.0, 83.1], unit: ft/s}
  C5:      {values: [0.0, 0.13, 0.0, 0.07, 0.0, -0.03261],      unit: "-"}

# Phase switching velocities and margins.
phases:
  V_EQ_GLIDE:   {value: 20500.0, unit: ft/s}    # 002574, 002671, 002720, 003057, 003221
  V_TRANSITION: {value: 9000.0,  unit: ft/s}    # 002651, 003242
  DRAG_MARGIN:  {value: 2.0,     unit: ft/s^2}  # 002653 IF(DREFP-(T2-2.))

# Equilibrium-glide bank-angle iteration and reference, 002660-003220.
equilibrium_glide:
  LOD_EQ:       {value: 1.4,  unit: "-"}   # 002700 TEMP=1.4*VSATS*COSBA/GS; 003161 COSBADD=1.4*COS(BAD*DTR)
  BA_START:     {value: 60.0, unit: deg}   # 002664 BA=60.*DTR, BA1=60.
  DBB:          {value: 5.0,  unit: deg}   # 003114 DBB=-5. / 003120 DBB=5.
  BA_DBB_SWITCH: {value: 35.0, unit: deg}  # 003116 IF(BA1-35.)
  BAD_MIN:      {value: 0.0,  unit: deg}   # 003141
  BAD_MAX:      {value: 85.0, unit: deg}   # 003145

# Constant-heat-rate drag polynomial C21 + C22*V + C23*V^2, 002723-002741.
heat_rate:
  AK_FACTOR:   {value: 3.5,      unit: "-"}    # 002734 AK=-3.5*D23/VBB
  C23_SCALE:   {value: 11000.0,  unit: ft/s}   # 002736 C23=-AK/11000.
  C22_FACTOR:  {value: -52000.0, unit: ft/s}   # 002740 C22=-52000.*C23

# Altitude-rate reference blending after a phase change, 003255-003257, 003453-003455.
blend:
  DV:   {value: 500.0, unit: ft/s}   # 003255 V1OLD=VOLD -500.
  RATE: {value: 0.002, unit: s/ft}   # 003257 RDC=.002*(RDTREF -RDTOLD)  (1/500)

transition:
  DREFP_BAND:  {value: 0.01, unit: ft/s^2}  # 003323-003333 keep DREFP off DF by .01
  DREFP_FLOOR: {value: 0.01, unit: ft/s^2}  # 003340, 003403
  SECANT_STEP: {value: 1.0,  unit: ft/s^2}  # 003370 DREFP=DREFP+1.
  DLIM_G:      {value: 2.0,  unit: "-"}     # 003407 DLIM=2.*GS/SQRT(1. +XLODS)
  V_GAIN:      {value: 7600.0, unit: ft/s}  # 003423 IF(V-7600.)
  C16_FACTOR:  {value: 2.0,  unit: "-"}     # 003426 C16=2.*C16
  C17_FACTOR:  {value: 0.9,  unit: "-"}     # 003430 C17=0.9*C17

controller:
  OBLATE_K: {value: 1.5389e-17, unit: 1/ft^2}  # 003521 RDTREF=RDTREF -1.5389E-17*HDSER*COSGAM*COSPSIE

# Angle-of-attack schedule and roll limit, 003603-003641.
commands:
  V_ALPHA_HIGH:  {value: 13600.0,   unit: ft/s}        # 003603
  ALPHA_HIGH:    {value: 34.25,     unit: deg}         # 003605
  V_ALPHA_MID:   {value: 9000.0,    unit: ft/s}        # 003607
  ALPHA_MID_A:   {value: 16.836,    unit: deg}         # 003612 ALPCMD=16.836 +.00128*V
  ALPHA_MID_B:   {value: 0.00128,   unit: deg/(ft/s)}
  V_ROLL_LIMIT:  {value: 8000.0,    unit: ft/s}        # 003616
  ROLL_LIMIT:    {value: 1.22173,   unit: rad}         # 003621 (70 deg)
  V_ALPHA_LOW:   {value: 5000.0,    unit: ft/s}        # 003630
  ALPHA_QUAD_A:  {value: 4.3516,    unit: deg}         # 003633 ALPCMD=4.3516 +.0040563*V -1.543E-7*VS
  ALPHA_QUAD_B:  {value: 0.0040563, unit: deg/(ft/s)}
  ALPHA_QUAD_C:  {value: -1.543e-7, unit: deg/(ft/s)^2}
  ALPHA_LOW_A:   {value: 5.385,     unit: deg}         # 003641 ALPCMD=5.385 +.003077*V
  ALPHA_LOW_B:   {value: 0.003077,  unit: deg/(ft/s)}
