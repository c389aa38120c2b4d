-- Regression case: bank-angle step commands. guidance.bank_cmd_deg is overridden by its value
-- plus 20 deg (toward wings level) at t = 700 s (M 25: bank flown by the yaw jets, figure B9(b))
-- and, in a second run, at t = 1750 s (M < 5, alpha < 18 deg: the ailerons, figure B3(a));
-- body.phi_deg is watched for 60 s. Settling band: 5% of the step but at least 3 deg, the
-- bank-error deadband of the yaw-jet logic (ERPHLM = |ERRPHI| - 3, listing 004315), which
-- holds the bank only to +-3 deg at high Mach.
return require("lib.steps").case("bank_step", "guidance.bank_cmd_deg", "body.phi_deg", 3.0,
  {{name = "bank_700", t = 700, delta = 20.0, toward_level = true}, {name = "bank_1750", t = 1750, delta = 20.0, toward_level = true}})
