// RCS moments with aerodynamic interference: table BI values at its points, linear
// interpolation between them, the Mach tables above 20 psf, appendix B's moment
// equations and the propellant rate.
#include <catch2/catch.hpp>

#include <string>

#include "models/physics/rcs_interference.hpp"

using namespace arfds;

namespace {
const RcsInterference& rcs() {
  static const RcsInterference r = RcsInterference::load(
      std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/vehicle.yaml");
  return r;
}
}  // namespace

TEST_CASE("rcs: table BI factors at its qbar points", "[rcs]") {
  // Table BI rows: qbar psf, K_L, K_MU, K_MD, K_N, C_LN, C_MN, C_ML, C_NL.
  const double bi[6][9] = {{0, 0.746, 1.0, 0.740, 1.02, -0.624, 0.0, 0.130, -0.141},
                           {2.5, 0.688, 1.0, 0.678, 1.02, -0.953, 0.038, 0.161, -0.115},
                           {5, 0.630, 1.0, 0.616, 1.02, -1.069, 0.076, 0.192, -0.111},
                           {10, 0.533, 1.0, 0.541, 1.02, -1.069, 0.114, 0.230, -0.111},
                           {15, 0.475, 1.0, 0.512, 1.02, -1.069, 0.133, 0.244, -0.111},
                           {20, 0.436, 1.0, 0.493, 1.02, -1.069, 0.152, 0.253, -0.111}};
  for (const auto& row : bi) {
    INFO("qbar " << row[0]);
    const RcsFactors f = rcs().factors(row[0], 25.0);
    CHECK(f.kl == Approx(row[1]).margin(5e-4));
    CHECK(f.kmu == Approx(row[2]).margin(5e-4));
    CHECK(f.kmd == Approx(row[3]).margin(5e-4));
    CHECK(f.kn == Approx(row[4]).margin(5e-4));
    CHECK(f.cln == Approx(row[5]).margin(5e-4));
    CHECK(f.cmn == Approx(row[6]).margin(5e-4));
    CHECK(f.cml == Approx(row[7]).margin(5e-4));
    CHECK(f.cnl == Approx(row[8]).margin(5e-4));
  }
}

TEST_CASE("rcs: interpolation between table BI points and clamping", "[rcs]") {
  // qbar 12.5 psf: halfway between the 10 and 15 psf rows.
  const RcsFactors f = rcs().factors(12.5, 25.0);
  CHECK(f.kl == Approx(0.5 * (0.533 + 0.475)).epsilon(1e-12));
  CHECK(f.kmd == Approx(0.5 * (0.541 + 0.512)).epsilon(1e-12));
  CHECK(f.cml == Approx(0.5 * (0.230 + 0.244)).epsilon(1e-12));
  CHECK(f.cmn == Approx(0.5 * (0.114 + 0.133)).epsilon(1e-12));
  // qbar 1.25: a quarter of the way 0 -> 5 psf for K_L, halfway 0 -> 2.5 for C_LN.
  const RcsFactors g = rcs().factors(1.25, 25.0);
  CHECK(g.kl == Approx(0.746 + 0.25 * (0.630 - 0.746)).epsilon(1e-12));
  CHECK(g.cln == Approx(0.5 * (-0.624 - 0.953)).epsilon(1e-12));
  // Below 0 psf clamps to the 0 row.
  CHECK(rcs().factors(-3.0, 25.0).kl == Approx(0.746));
}

TEST_CASE("rcs: above 20 psf C_LN and C_MN follow Mach", "[rcs]") {
  // Table BI lower part: Mach 2, 5, 10, 30.
  CHECK(rcs().factors(30.0, 2.0).cln == Approx(-0.701));
  CHECK(rcs().factors(30.0, 5.0).cln == Approx(-0.934));
  CHECK(rcs().factors(30.0, 10.0).cln == Approx(-1.166));
  CHECK(rcs().factors(30.0, 30.0).cln == Approx(-1.069));
  CHECK(rcs().factors(30.0, 20.0).cmn == Approx(0.076 + 0.5 * (0.152 - 0.076)));
  CHECK(rcs().factors(30.0, 7.5).cln == Approx(0.5 * (-0.934 - 1.166)));
  // Mach clamped at 2..30.
  CHECK(rcs().factors(30.0, 1.0).cln == Approx(-0.701));
  CHECK(rcs().factors(30.0, 40.0).cmn == Approx(0.152));
  // The other factors keep their 20-psf values (qbar clamped at 20).
  CHECK(rcs().factors(300.0, 5.0).kl == Approx(0.436));
  // At exactly 20 psf the qbar table is used (IF(QB-20.)511,511,512).
  CHECK(rcs().factors(20.0, 5.0).cln == Approx(-1.069));
}

TEST_CASE("rcs: moments follow appendix B's interference equations", "[rcs]") {
  RcsJetCounts n;
  n.rolp = 2; n.roln = 0; n.pitp = 1; n.pitn = 3; n.yawp = 0; n.yawn = 2;
  const RcsFactors f = rcs().factors(5.0, 25.0);
  const RcsMoments m = rcs().moments(n, f);
  // L = L_RJ[(RJP-RJN)K_L + (YJP-YJN)C_LN], table BI 5-psf row, L_RJ = 8250.
  CHECK(m.emx_ftlbf == Approx(8250.0 * (2 * 0.630 + (-2) * -1.069)).epsilon(1e-12));
  // M = M_PJ[PJP K_MU - PJN K_MD + (YJP+YJN) C_MN + (RJP+RJN) C_ML], M_PJ = 28267.5.
  CHECK(m.emy_ftlbf == Approx(28267.5 * (1 * 1.0 - 3 * 0.616 + 2 * 0.076 + 2 * 0.192)).epsilon(1e-12));
  // N = N_YJ[(YJP-YJN) K_N + (RJP-RJN) C_NL], N_YJ = 28675.5.
  CHECK(m.emz_ftlbf == Approx(28675.5 * (-2 * 1.02 + 2 * -0.111)).epsilon(1e-12));
  // One positive roll jet in vacuum gives a positive rolling moment (not 0, as the
  // scan's "(ROLN-ROLN)" would).
  RcsJetCounts one;
  one.rolp = 1;
  CHECK(rcs().moments(one, rcs().factors(0.0, 25.0)).emx_ftlbf == Approx(8250.0 * 0.746));
}

TEST_CASE("rcs: propellant per jet-second is 750 lbf / 242 s", "[rcs]") {
  CHECK(rcs().fuel_per_jet_second_lbps() == Approx(750.0 / 242.0).epsilon(1e-14));
}
