-- The work-energy balance of an entry, from first principles (no baseline): in the Earth-fixed
-- (rotating) frame the specific energy
--   e = VR^2/2 + U(r, lat) - (omega r cos lat)^2/2,
--   U = -mu/r [1 - J2/2 (RE/r)^2 (3 sin^2 lat - 1)]     (the J2 field of models/physics/gravity)
-- changes only by the work of the non-gravitational forces: Coriolis does no work, the
-- centrifugal term has the potential above. The only force besides gravity is the
-- aerodynamic one (the RCS adds moments only), so with no wind
--   de/dt = (Fx UB + Fy VB + Fz WB) / m        (body axes, air-relative velocity UB, VB, WB).
-- With a wind W the air-relative velocity is VR - W: the power on the wind, F.W/m, is bounded
-- by |F|/m |W|; the run's wind widens the allowed residual by that bound.
-- Sampled once per step, the power integrated by the trapezoid rule.
local M = {}

-- The Earth presets of models/physics (earth presets arfds_oblate, LOGIC(2) false, listing
-- 000760-000765, and arfds_spherical, LOGIC(2) true, 000752-000756); the run's LOGIC2 picks.
M.OBLATE = {mu = 1.407645794e16, re = 20925662.73, j2 = 1.082639e-3, omega = 0.729211515e-4}
M.SPHERICAL = {mu = 1.407662686e16, re = 20902910.0, j2 = 0.0, omega = 0.729211515e-4}
M.G0 = 32.174   -- lb per slug (vehicle.yaml)
-- Allowed residual, relative to the energy change. The trapezoid rule on once-a-step samples
-- is not the integrator's own quadrature: it leaves 1.5e-8 on the nominal (RK2, 25 steps/s)
-- and 1.1e-5 with the aerodynamic coefficients held from a step's first pass (FS5,
-- aero_first_pass). 5e-5 of the 3.5e8 ft^2/s^2 drop is the energy of 540 ft of height.
M.REL = 5e-5

local S = {VR = "body.VR_ft_s", r = "body.radius_ft", lat = "body.lat_gc_rad",
           ub = "body.ub_ft_s", vb = "body.vb_ft_s", wb = "body.wb_ft_s",
           fx = "aero.Fx", fy = "aero.Fy", fz = "aero.Fz"}

function M.specific_energy(earth, vr, r, lat)
  local s = math.sin(lat)
  local u = -earth.mu / r * (1 - 0.5 * earth.j2 * (earth.re / r) ^ 2 * (3 * s * s - 1))
  local rho = earth.omega * r * math.cos(lat)
  return 0.5 * vr * vr + u - 0.5 * rho * rho
end

-- Installs a once-per-step observer; returns the tracker (tracker:result() after the run).
-- The run's WEIGHT gives the mass, LOGIC2 the Earth, its constant wind WXRG, WYRG, WZRG the
-- bound. (The spherical Earth's field in the oblate formula leaves 6.7e-4: the check sees the
-- gravity model.)
function M.track(run, h)
  local p = {}
  for _, q in ipairs(run:params()) do p[q.name] = q.value end
  local mass = p.WEIGHT / M.G0
  local earth = (p.LOGIC2 or 0) ~= 0 and M.SPHERICAL or M.OBLATE
  local wind_fps = math.sqrt(p.WXRG ^ 2 + p.WYRG ^ 2 + p.WZRG ^ 2)
  local t = {e0 = nil, e = nil, work = 0.0, bound = 0.0, p_last = nil, a_last = nil}
  run:every(h, function(r)
    local e = M.specific_energy(earth, r:get(S.VR), r:get(S.r), r:get(S.lat))
    local fx, fy, fz = r:get(S.fx), r:get(S.fy), r:get(S.fz)
    local p = (fx * r:get(S.ub) + fy * r:get(S.vb) + fz * r:get(S.wb)) / mass
    local a = math.sqrt(fx * fx + fy * fy + fz * fz) / mass
    if t.e0 == nil then t.e0 = e
    else
      t.work = t.work + 0.5 * h * (p + t.p_last)
      t.bound = t.bound + 0.5 * h * (a + t.a_last) * wind_fps
    end
    t.e, t.p_last, t.a_last = e, p, a
  end)
  -- An assertion for lib.check: {name, ok, detail}; |de - work| <= (REL + wind bound) |de|.
  function t:assertion(name)
    local de = self.e - self.e0
    local residual = math.abs(de - self.work) / math.abs(de)
    local allowed = M.REL + self.bound / math.abs(de)
    return {(name and (name .. "/") or "") .. "energy.work_balance", residual <= allowed,
            string.format("energy change %.6g ft^2/s^2, work of the aerodynamic force %.6g: residual %.3g of the change (allowed %.3g)",
                          de, self.work, residual, allowed)}
  end
  return t
end

return M
