// autopilot.yaml: all figures wired together load, and at the listing's initial conditions
// (400 000 ft, q-bar << 2 psf) the aerodynamic commands are the reset values.
#include "test_autopilot_harness.hpp"

using namespace arfds::autopilot_test;

TEST_CASE("autopilot.yaml loads and holds the reset commands above 2 psf altitude",
          "[autopilot]") {
  Figure f("autopilot.yaml");
  // Listing initial conditions 000443-000466: alpha 34.25, phi -15, V 26046 ft/s.
  f.set({{"alpha_cmd_deg", 34.25}, {"phi_cmd_deg", -15.}, {"alpha_deg", 34.25},
         {"beta_deg", 0.}, {"phi_deg", -15.}, {"sin_phi", std::sin(-15. * kDtr)},
         {"cos_theta", std::cos(-0.84 * kDtr)}, {"p_deg_s", 0.},
         {"q_deg_s", 0.}, {"r_deg_s", 0.}, {"q_dot_rad_s2", 0.}, {"v_ft_s", 26046.},
         {"vr_ft_s", 26046.}, {"mach", 28.}, {"qbar_psf", 0.004}, {"ay_ft_s2", 0.},
         {"chr_per_deg", 0.}, {"chb_per_deg", 0.}, {"cher", 0.}, {"chel", 0.}});
  f.evaluate();
  CHECK(f.get("delsb_deg") == Approx(0.0).margin(1e-15));  // VR > 10000
  CHECK(f.get("delbf_deg") == Approx(-11.7));
  CHECK(f.get("elevator.dlec_deg") == Approx(1.0));         // DELEIC
  CHECK(f.get("elevon_commands.delac_deg") == Approx(0.0).margin(1e-15));
  CHECK(f.get("rudder.delrc_deg") == Approx(0.0).margin(1e-15));
  // r' = -RTD*GE*sin(phi)*cos(theta)/V (004002-004006): a steady turn rate.
  const double fgv = 180. / kPi * 32.217 * std::sin(-15. * kDtr) * std::cos(-0.84 * kDtr) / 26046.;
  const double rpri = 0. - fgv;
  // Roll RCS at q-bar < 10: ER2 = RPRI/TANALP - PDG = 0.0183/0.681 = 0.027 < .05: no jets.
  CHECK(f.get("roln") + f.get("rolp") == Approx(0.0).margin(1e-15));
  CHECK(rpri == Approx(0.0183).epsilon(0.01));
  for (int k = 0; k < 5; ++k) f.step();
  f.evaluate();
  // No aileron below 2 psf: both panels follow the same command (their first-step response to
  // the reset past command PASTL = 0, 000735, is the MODLAG block's business, tested there).
  CHECK(f.get("delel_deg") == Approx(f.get("deler_deg")).epsilon(1e-12));
  CHECK(f.get("dela_deg") == Approx(0.0).margin(1e-12));
  // Rudder rate limit RLIMITD = 0 from reset (000740) until the rudder branch runs: frozen.
  CHECK(f.get("delr_deg") == Approx(0.0).margin(1e-15));
}

TEST_CASE("autopilot.yaml, regime (a) at 150 psf: a roll-angle error deflects the ailerons "
          "the commanded way, within the panel limits", "[autopilot]") {
  Figure f("autopilot.yaml");
  f.set({{"alpha_cmd_deg", 12.}, {"phi_cmd_deg", 10.}, {"alpha_deg", 12.}, {"beta_deg", 0.},
         {"phi_deg", 0.}, {"sin_phi", 0.}, {"cos_theta", 1.}, {"p_deg_s", 0.}, {"q_deg_s", 0.}, {"r_deg_s", 0.},
         {"q_dot_rad_s2", 0.}, {"v_ft_s", 2800.}, {"vr_ft_s", 2800.}, {"mach", 2.8},
         {"qbar_psf", 150.}, {"ay_ft_s2", 0.}, {"chr_per_deg", 0.}, {"chb_per_deg", 0.},
         {"cher", 0.}, {"chel", 0.}});
  for (int k = 0; k < 100; ++k) f.step();
  f.evaluate();
  // B3(a): DELAC2 = EA2 + .1*EA2I with EA2 = .25*10 = 2.5 deg/s constant: after 4 s
  // EA2I = 10 deg, DELAC = 3.5 deg, inside f(delta_e) = 15 at DELE ~ 1.
  CHECK(f.get("aileron.ea2i_deg") == Approx(100 * 0.04 * 2.5).epsilon(1e-9));
  CHECK(f.get("elevon_commands.delac_deg") == Approx(2.5 + 0.1 * 10.0).epsilon(1e-9));
  // The panels lag the command (MODLAG gain 10 1/s): DELA approaches DELAC, positive.
  CHECK(f.get("dela_deg") > 3.0);
  CHECK(f.get("dela_deg") < 3.5);
  CHECK(f.get("delel_deg") <= 20.0);
  CHECK(f.get("deler_deg") >= -35.0);
  // No beta-dot, no a_y: the rudder command stays 0 (B6), the yaw jets off (B9(a), alpha 12).
  CHECK(f.get("delr_deg") == Approx(0.0).margin(1e-12));
  CHECK(f.get("yawn") + f.get("yawp") == 0.0);
}
