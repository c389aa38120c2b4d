-- A dispersion study of the nominal entry (scenarios/nominal_entry.lua): aerodynamic
-- uncertainties on the GC* gains, centre-of-gravity offsets, weight and inertia,
-- atmosphere density and temperature, winds and the entry-interface state.
--
--   arfds montecarlo scenarios/dispersions/entry_dispersions.lua --runs 1000 --seed 1 --out runs/mc
--
-- Each case flies to the terminal-area interface (h < 70,000 ft and V < 1,500 ft/s)
-- or stops on impact or at 3,000 s; a success is "interface" with range_nmi <= 30.
-- The 1-sigma values are illustrative, not a certified dispersion set. Every case flies
-- the nominal's RK2 at 25 steps/s: the integration scheme is a solver setting, not an
-- uncertainty of the vehicle or its environment (scenarios/regression/rk4.lua checks it).

local mc = montecarlo
local model = arfds.load("../../models/orbiter/orbiter.yaml")

local dispersions = {
  -- aerodynamics (gains on the table values)
  GCL  = mc.truncated_normal(1.0, 0.05, 0.85, 1.15),
  GCD  = mc.truncated_normal(1.0, 0.05, 0.85, 1.15),
  GCM  = mc.normal(1.0, 0.05),
  GCNB = mc.normal(1.0, 0.10),
  GCLB = mc.normal(1.0, 0.10),
  GCLDA = mc.normal(1.0, 0.05),
  -- mass properties
  XOFF = mc.normal(0.0, 0.10),                 -- ft
  YOFF = mc.normal(0.125, 0.02),               -- ft (nominal 1.5 in right)
  WEIGHT = mc.normal(182986, 1000),            -- lb
  EX = mc.uniform(759000 * 0.95, 759000 * 1.05),  -- slug ft^2
  -- atmosphere
  ["atmos.density_scale"] = mc.truncated_normal(1.0, 0.05, 0.85, 1.15),
  ["atmos.temperature_offset_K"] = mc.normal(0.0, 5.0),
  -- constant winds, ft/s
  WXRG = mc.normal(0.0, 20.0),
  WYRG = mc.normal(0.0, 20.0),
  -- entry-interface state
  HAIC = mc.normal(400000, 500),               -- ft
  VIC = mc.normal(26046, 10),                  -- ft/s
  GAMDGIC = mc.truncated_normal(-0.84, 0.02, -0.90, -0.78),  -- deg
}

local history_signals = {"h_ft", "V_fps", "range_nmi", "qbar_psf", "phase", "body.alpha_deg",
                         "body.phi_deg", "body.beta_deg", "viscous.SHR", "rcs.FUELUSE",
                         "autopilot.delel_deg", "autopilot.deler_deg"}

return {
  dispersions = dispersions,
  metrics = {
    final = {"range_nmi", "rcs.FUELUSE", "h_ft", "V_fps"},   -- at the interface
    peak = {"qbar_psf", "viscous.SHR"},                      -- psf, Btu/ft^2 s
    peak_abs = {"body.beta_deg"},                            -- deg
    -- elevon panels at their position limits (-35, +20 deg)
    time_outside = {
      left_elevon_sat = {signal = "autopilot.delel_deg", min = -34.99, max = 19.99},
      right_elevon_sat = {signal = "autopilot.deler_deg", min = -34.99, max = 19.99},
    },
  },
  -- A success reaches the interface within 30 nmi of the runway (range to go at the
  -- interface); the failures are counted by reason in summary.json and the report.
  success = {stop = {"interface"}, limits = {range_nmi = {max = 30}}},
  case = function(c)
    local run = model:run{name = c.name, params = c.params}
    if c.history then run:record{signals = history_signals} end
    run:report(c.report)
    -- Both thresholds crossed; the distance is the larger term (47 ft per ft/s weighs V
    -- like h near the interface, for the crossing interpolation). Native: no script call.
    run:stop_when("interface", {all = {{signal = "h_ft", below = 70000},
                                       {signal = "V_fps", below = 1500, scale = 47}}})
    run:stop_when("impact", {signal = "h_ft", below = 0})
    return run:go(3000)
  end,
}
