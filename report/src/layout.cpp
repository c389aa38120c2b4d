#include "report/src/layout.hpp"

#include <algorithm>

namespace arfds::report {

std::vector<std::string> Layout::signals() const {
  std::vector<std::string> s;
  auto add = [&s](const std::string& n) {
    if (n != "t" && std::find(s.begin(), s.end(), n) == s.end()) s.push_back(n);
  };
  for (const auto& c : strip) add(c.signal);
  for (const auto& p : panels) {
    add(p.x);
    for (const auto& y : p.ys) add(y);
  }
  return s;
}

const Layout& entry_layout() {
  static const Layout l = [] {
    Layout l;
    // DAC 1-16 in the listing's order (006017-006056).
    l.strip = {
        {"h_ft", "altitude"},
        {"V_fps", "velocity"},
        {"aero.ACCEL", "acceleration"},
        {"body.alpha_deg", "alpha"},
        {"autopilot.elevator.erralp.y", "alpha error"},
        {"body.phi_deg", "bank"},
        {"autopilot.errphi.y", "bank error"},
        {"range_nmi", "range to go"},
        {"autopilot.dela_deg", "aileron"},
        {"autopilot.dele_deg", "elevator"},
        {"autopilot.delr_deg", "rudder"},
        {"body.p_deg_s", "roll rate p"},
        {"body.q_deg_s", "pitch rate q"},
        {"body.r_deg_s", "yaw rate r"},
        {"body.beta_deg", "sideslip beta"},
        {"body.gamma_deg", "flight path gamma"},
    };
    l.panels = {
        {"h_v", "Altitude against velocity", "V_fps", "velocity", {"h_ft"}, "altitude"},
        {"drag_v", "Drag acceleration against velocity, with the guidance reference", "V_fps", "velocity",
         {"guidance.drag_fps2", "guidance.drag_ref_fps2"}, "drag acceleration"},
        {"track", "Ground track to the runway", "body.lon_deg", "longitude", {"body.lat_gc_deg"},
         "geocentric latitude"},
        {"jets", "RCS jets firing", "t", "time",
         {"autopilot.rolp", "autopilot.roln", "autopilot.pitp", "autopilot.pitn", "autopilot.yawp",
          "autopilot.yawn"},
         "jets"},
        {"fuel", "RCS fuel used", "t", "time", {"rcs.FUELUSE"}, "fuel"},
    };
    // Vandenberg runway (the listing's target, RLATR/RLONR).
    l.runway_lat_deg = 34.55577617;
    l.runway_lon_deg = -120.5338;
    return l;
  }();
  return l;
}

}  // namespace arfds::report
