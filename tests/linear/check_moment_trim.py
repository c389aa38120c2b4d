#!/usr/bin/env python3
"""Three-axis moment trim of the orbiter from the reference tables (standard library only).

Usage: python3 check_moment_trim.py TABLE_DIR MACH ALPHA_DEG DSB_DEG BETA_DEG

With p = q = r = 0, the c.g. at the moment reference point, no RCS and no viscous
interaction, the angular accelerations are zero exactly when the three moment coefficients
(docs/linear.md, models/physics/aero_forces.cpp; all gains 1) are:
  Cm = CM + CME(de) + CMSB + CMBF(-11.7)                          -> de by check_trim.trim
  Cl = beta (CLB + CLBSB) + CLDA da + CLDR dr = 0
  Cn = beta (CNB + CNBSB) + CNDA da + CNDR dr = 0                 -> da, dr by Cramer's rule
Prints: de da dr (deg).
"""
import sys

sys.path.insert(0, sys.argv[1])
import check_trim as c  # noqa: E402

tb = c.load_all(sys.argv[1])
m, a, sb, beta = (float(x) for x in sys.argv[2:6])
de, _ = c.trim(tb, m, a, sb, c.BODY_FLAP)
f = dict(mach=m, alpha_deg=a)
clb = tb['CLB'](**f) + tb['CLBSB'](dsb_deg=sb, **f)
cnb = tb['CNB'](**f) + tb['CNBSB'](dsb_deg=sb, **f)
lda, ldr = tb['CLDA'](**f), tb['CLDR'](**f)
nda, ndr = tb['CNDA'](**f), tb['CNDR'](**f)
det = lda * ndr - ldr * nda
da = (-clb * beta * ndr + ldr * cnb * beta) / det
dr = (-lda * cnb * beta + clb * beta * nda) / det
print('%.17g %.17g %.17g' % (de, da, dr))
