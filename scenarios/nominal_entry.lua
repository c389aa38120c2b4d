-- The nominal entry of NASA TM X-3496: the listing's initial conditions (400,000 ft,
-- V_R 26,046 ft/s, gamma -0.84 deg, psi_e 336.72 deg, latitude 47.84 deg, longitude
-- 17.2 deg, alpha 34.25 deg, bank -15 deg), RK2 at 25 steps/s, flown by the entry guidance
-- and the digital autopilot to the terminal-area interface, with the listing's own choices.
--
--   arfds run scenarios/nominal_entry.lua --out runs/nominal
--
-- Stops when h < 70,000 ft and V < 1,500 ft/s (the interface: lights LDISO 111 and 112),
-- or on impact (LDISO 113). Records the listing's print list (006310-006520) on the
-- listing's schedule (every step until CNGRATE, then every OFTEN = 5 s) into record.csv,
-- the 16 strip-chart channels (DAC 1-16, 006017-006056) and the report's cross-plot
-- signals at every step into steps.f64, and logs guidance phase changes, the interface
-- lights, RCS jet firings and the RCS fuel used.

-- Flown with the listing profile: every choice the listing makes (the ATMOS3 polynomial
-- atmosphere, the actuators' past commands 0 at the start: 000735, 006007). The model's
-- defaults, the more exact choices, are profiles.exact (docs/verification.md, "The listing
-- profile and the exact choices", says what each changes).
local profiles = require "regression.lib.profiles"
local model = arfds.load("../models/orbiter/orbiter.yaml")
local run = model:run{name = "nominal", steps_per_second = 25, scheme = "RK2", params = profiles.listing}

-- Print list (listing names in comments) and strip-chart channels.
local recorded = {
  "h_ft",                           -- HA            DAC 1
  "V_fps",                          -- V             DAC 2
  "VR_fps",                         -- VR
  "body.VINERT_ft_s",               -- VINERT
  "aero.ACCEL",                     -- ACCEL (g)     DAC 3
  "body.alpha_deg",                 -- ALPDG         DAC 4
  "autopilot.elevator.erralp.y",    -- ERRALP        DAC 5
  "body.phi_deg",                   -- PHIDG         DAC 6
  "autopilot.errphi.y",             -- ERRPHI        DAC 7
  "range_nmi",                      -- TRANGE        DAC 8
  "autopilot.dela_deg",             -- DELA          DAC 9
  "autopilot.dele_deg",             -- DELE          DAC 10
  "autopilot.delr_deg",             -- DELR          DAC 11
  "body.p_deg_s",                   -- PDG           DAC 12
  "body.q_deg_s",                   -- QDG           DAC 13
  "body.r_deg_s",                   -- RDG           DAC 14
  "body.beta_deg",                  -- BETDG         DAC 15
  "body.gamma_deg",                 -- GAMDG         DAC 16
  "body.lat_gc_deg",                -- GCLATDG
  "body.lon_deg",                   -- RLONDG
  "air.reynolds",                   -- RN
  "mach",                           -- MACH
  "phase",                          -- ISLECT
  "qbar_psf",                       -- QB
  "body.theta_deg",                 -- THEDG
  "body.psi_deg",                   -- PSIDG
  "body.psie_deg",                  -- PSIEDG
  "body_accel.p_dot_rad_s2",        -- PDOT
  "body_accel.q_dot_rad_s2",        -- QDOT
  "body_accel.r_dot_rad_s2",        -- RDOT
  "autopilot.pitch_rcs.piterr.y",   -- PITERR
  "autopilot.roll_rcs.erroll.y",    -- ERROLL
  "autopilot.yaw_rcs.erryaw_selected.y",  -- ERRYAW
  "autopilot.delsb_deg",            -- DELSB
  "autopilot.delbf_deg",            -- DELBF
  "guidance.alpha_cmd_deg",         -- ALPHAC
  "guidance.bank_cmd_deg",          -- PHICM
  "autopilot.elevator.dlec.y",      -- DLEC
  "autopilot.aileron.delac.y",      -- DELAC
  "autopilot.rudder.delrc.y",       -- DELRC
  "autopilot.up_down_counter.delanud.y",  -- DELANUD
  "autopilot.r_prime.y",            -- RPRI
  "autopilot.delel_deg",            -- DELEL
  "autopilot.deler_deg",            -- DELER
  "autopilot.actuators.left_elevon.rate",   -- ELERL
  "autopilot.actuators.right_elevon.rate",  -- ELERR
  "autopilot.actuators.rudder.rate",        -- RUDR
  "aero.HMER", "aero.HMEL", "aero.HMR",     -- HMER, HMEL, HMR (in-lbf)
  "viscous.VBAR",                   -- VBAR
  "viscous.SHR",                    -- stagnation heating rate (Btu/ft^2 s)
  "guidance.drag_fps2",             -- DRAG
  "guidance.drag_ref_fps2",         -- DREFP
  "body.altitude_rate_ft_s",        -- HADOT
  "guidance.hdot_ref_fps",          -- RDTREF
  "guidance.azimuth_error_rad",     -- DELAZ
  "guidance.deadband_rad",          -- YB
  "autopilot.rolp", "autopilot.roln", "autopilot.pitp", "autopilot.pitn",
  "autopilot.yawp", "autopilot.yawn",     -- jets firing now (ROLP ... YAWN)
  "rcs.FUELUSE",                    -- FUELUSE (lb)
}
run:record{signals = recorded}

-- The run report (docs/report.md): the strip-chart recorder's 16 DAC channels (006017-006056)
-- and the cross-plots, recorded at every step (steps.f64), as the recorder was driven.
run:report{
  strip = {{"h_ft", "altitude"}, {"V_fps", "velocity"}, {"aero.ACCEL", "acceleration"},
           {"body.alpha_deg", "alpha"}, {"autopilot.elevator.erralp.y", "alpha error"},
           {"body.phi_deg", "bank"}, {"autopilot.errphi.y", "bank error"},
           {"range_nmi", "range to go"}, {"autopilot.dela_deg", "aileron"},
           {"autopilot.dele_deg", "elevator"}, {"autopilot.delr_deg", "rudder"},
           {"body.p_deg_s", "roll rate p"}, {"body.q_deg_s", "pitch rate q"},
           {"body.r_deg_s", "yaw rate r"}, {"body.beta_deg", "sideslip beta"},
           {"body.gamma_deg", "flight path gamma"}},
  xy = {{"V_fps", "h_ft", id = "h_v", title = "Altitude against velocity"},
        {"V_fps", "guidance.drag_fps2", "guidance.drag_ref_fps2", id = "drag_v",
         title = "Drag acceleration against velocity, with the guidance reference"},
        -- Vandenberg runway (the listing's target, RLATR/RLONR).
        {"body.lon_deg", "body.lat_gc_deg", id = "track", title = "Ground track to the runway",
         point = {-120.5338, 34.55577617, "runway"}},
        {"t", "autopilot.rolp", "autopilot.roln", "autopilot.pitp", "autopilot.pitn",
         "autopilot.yawp", "autopilot.yawn", id = "jets", title = "RCS jets firing"},
        {"t", "rcs.FUELUSE", id = "fuel", title = "RCS fuel used"}},
}

-- Event log: guidance phases (lights LDISO 61-65), RCS jets on/off, the interface lights.
-- on_change and the threshold form of when are checked natively at every step; the
-- script runs only when something happens (697 times in the nominal, not 47,000).
local phase_names = {[0] = "constant attitude", "constant heat rate", "equilibrium glide",
                     "constant drag", "transition"}
run:on_change("phase", function(r, p)
  r:log(string.format("guidance phase %d (%s)", p, phase_names[p] or "?"),
        {phase = p, h_ft = r:get("h_ft"), V_fps = r:get("V_fps")})
end)
for _, j in ipairs({"rolp", "roln", "pitp", "pitn", "yawp", "yawn"}) do
  run:on_change("autopilot." .. j, function(r, n, old)
    if n ~= (old or 0) then   -- old is nil at the first check: no jets firing then is no event
      r:log(string.format("RCS %s %d jets", j, n), {jets = n, fuel_lb = r:get("rcs.FUELUSE")})
    end
  end)
end
run:when({signal = "h_ft", below = 70000},
         function(r) r:log("LDISO 111: h < 70,000 ft", {V_fps = r:get("V_fps")}) end)
run:when({signal = "V_fps", below = 1500},
         function(r) r:log("LDISO 112: V < 1,500 ft/s", {h_ft = r:get("h_ft")}) end)

-- Stop at the interface: the later of the two crossings (both distances <= 0); the
-- distance is the larger term (47 ft per ft/s weighs V like h near the interface, for
-- the crossing interpolation). Evaluated natively, without a script call per step.
run:stop_when("interface", {all = {{signal = "h_ft", below = 70000},
                                   {signal = "V_fps", below = 1500, scale = 47}}})
run:stop_when("impact", {signal = "h_ft", below = 0})   -- LDISO 113

local result = run:go(3000)
print(string.format("interface: t = %.2f s, h = %.0f ft, V = %.1f ft/s, range to go = %.2f nmi, RCS fuel = %.1f lb",
                    result.t, result.h_ft, result.V_fps, result.range_nmi, result["rcs.FUELUSE"]))
return result
