// Flies the orbiter model from a Simulation (no Lua) and keeps what the nominal-entry
// tests check: the phase history, alpha and bank tracking, sideslip, bank reversals and
// the interface state.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

namespace arfds::test {

inline std::shared_ptr<const Diagram> orbiter() {
  static std::shared_ptr<const Diagram> d =
      Diagram::load(std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml");
  return d;
}

struct EntrySample {
  double t, h, v, alpha, alpha_cmd, bank, bank_cmd, beta, delaz, yb, delanud, range;
  int phase;
  // Earth-fixed specific energy VR^2/2 + U - (omega r cos lat)^2/2 (ft^2/s^2; U the J2
  // potential of the oblate Earth, LOGIC(2) false, 000760-000765) and the specific power
  // of the aerodynamic force on the air-relative velocity, (Fx UB + Fy VB + Fz WB)/m (ft^2/s^3).
  double energy = 0, power = 0;
};

// The oblate Earth's constants (models/physics earth preset arfds_oblate, 000760-000765).
inline double specific_energy_ft2_s2(double vr, double r, double lat) {
  const double mu = 1.407645794e16, re = 20925662.73, j2 = 1.082639e-3, omega = 0.729211515e-4;
  const double s = std::sin(lat), rho = omega * r * std::cos(lat);
  return 0.5 * vr * vr - mu / r * (1 - 0.5 * j2 * (re / r) * (re / r) * (3 * s * s - 1)) - 0.5 * rho * rho;
}

struct EntryResult {
  std::vector<EntrySample> samples;  // every step
  std::vector<std::pair<int, double>> phase_changes;  // (phase, time)
  bool reached_interface = false, impact = false;
  EntrySample interface{};
};

// Fly until h < 70,000 ft and V < 1,500 ft/s (the interface), impact, or t_max.
inline EntryResult fly_entry(const std::map<std::string, double>& params = {}, double t_max = 3000) {
  auto d = orbiter();
  Simulation sim(d);
  for (const auto& [k, v] : params) sim.set_param(k, v);
  sim.options().steps_per_second = sim.param(*d->find_param("IDELT"));
  const auto id = [&](const char* n) { return *d->find_signal(n); };
  const auto h = id("h_ft"), v = id("V_fps"), ph = id("phase"), a = id("body.alpha_deg"),
             ac = id("guidance.alpha_cmd_deg"), b = id("body.phi_deg"), bc = id("guidance.bank_cmd_deg"),
             be = id("body.beta_deg"), dz = id("guidance.azimuth_error_rad"), yb = id("guidance.deadband_rad"),
             ud = id("autopilot.up_down_counter.delanud.y"), rg = id("range_nmi");
  const auto vr = id("body.VR_ft_s"), rad = id("body.radius_ft"), lat = id("body.lat_gc_rad"),
             ub = id("body.ub_ft_s"), vb = id("body.vb_ft_s"), wb = id("body.wb_ft_s"), fx = id("aero.Fx"),
             fy = id("aero.Fy"), fz = id("aero.Fz");
  const double mass_slug = sim.param(*d->find_param("WEIGHT")) / 32.174;
  EntryResult r;
  sim.start();
  int last_phase = -1;
  while (sim.time() < t_max) {
    sim.evaluate();
    EntrySample s{sim.time(), sim.signal(h), sim.signal(v), sim.signal(a), sim.signal(ac),
                  sim.signal(b), sim.signal(bc), sim.signal(be), sim.signal(dz), sim.signal(yb),
                  sim.signal(ud), sim.signal(rg), static_cast<int>(sim.signal(ph))};
    s.energy = specific_energy_ft2_s2(sim.signal(vr), sim.signal(rad), sim.signal(lat));
    s.power = (sim.signal(fx) * sim.signal(ub) + sim.signal(fy) * sim.signal(vb) + sim.signal(fz) * sim.signal(wb)) /
              mass_slug;
    r.samples.push_back(s);
    if (s.phase != last_phase) r.phase_changes.emplace_back(s.phase, s.t);
    last_phase = s.phase;
    if (s.h < 70000 && s.v < 1500) {
      r.reached_interface = true;
      r.interface = s;
      break;
    }
    if (s.h <= 0) {
      r.impact = true;
      break;
    }
    sim.step();
  }
  return r;
}

// Destination along a great circle (spherical), for moving the entry point up/down range.
inline std::pair<double, double> move_along(double lat_deg, double lon_deg, double heading_deg, double dist_nmi) {
  const double d2r = M_PI / 180, R_nmi = 3437.746771;  // ATK, the guidance's Earth radius in nmi
  const double lat = lat_deg * d2r, lon = lon_deg * d2r, hd = heading_deg * d2r, del = dist_nmi / R_nmi;
  const double lat2 = std::asin(std::sin(lat) * std::cos(del) + std::cos(lat) * std::sin(del) * std::cos(hd));
  const double lon2 = lon + std::atan2(std::sin(hd) * std::sin(del) * std::cos(lat), std::cos(del) - std::sin(lat) * std::sin(lat2));
  return {lat2 / d2r, lon2 / d2r};
}

}  // namespace arfds::test
