// Entry guidance (appendix A, listing 002100-003646) against independent checks:
// spherical trigonometry for the range and runway frame, the closed forms of the
// drag profiles and range integrals, and the printed schedules worked by hand.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/simulation.hpp"
#include "models/orbiter/entry_guidance.hpp"

using namespace arfds;
using namespace arfds::guidance;

namespace {

const std::string kConstantsFile =
    std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/guidance.yaml";

const Constants& consts() {
  static const Constants k = load_constants(kConstantsFile);
  return k;
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRunwayLatDeg = 34.55577617, kRunwayLonDeg = -120.5338;
constexpr double kRadiusFt = 20902910.0;  // a representative Earth radius (000755)

// Great-circle angle by the haversine formula (independent of the listing's vectors).
double haversine_rad(double lat1, double lon1, double lat2, double lon2) {
  const double a = std::pow(std::sin(0.5 * (lat2 - lat1)), 2) +
                   std::cos(lat1) * std::cos(lat2) * std::pow(std::sin(0.5 * (lon2 - lon1)), 2);
  return 2.0 * std::asin(std::sqrt(a));
}

// A plausible guidance input at a position; aero chosen so XLFAC is large
// (past GSTART) unless the caller changes qso.
Inputs inputs_at(double lat_deg, double lon_deg, double v_fps, double psie_rad = 0.0) {
  Inputs in{};
  in.v_fps = v_fps;
  in.vinert_fps = v_fps + 1000.0;
  in.ha_ft = 200000.0;
  in.hadot_fps = -100.0;
  in.reh_ft = kRadiusFt + in.ha_ft;
  in.sin_gclat = std::sin(lat_deg * kDeg);
  in.cos_gclat = std::cos(lat_deg * kDeg);
  in.rlon_rad = lon_deg * kDeg;
  in.psie_rad = psie_rad;
  in.gamma_rad = -0.01;
  in.ccl1 = 0.8;
  in.ccd1 = 0.8;  // L/D = 1
  in.cy_side = 0.0;
  in.qso_fps2 = 10.0;
  return in;
}

// Equilibrium-glide drag (appendix A): D = (1 - V^2/VSAT^2) g / (1.4 cos(bank)).
double eq_glide_drag(double v, double bank_deg) {
  const Constants& k = consts();
  return (1.0 - v * v / (k.vsat * k.vsat)) * k.gs / (1.4 * std::cos(bank_deg * kDeg));
}

// Range from v down to VQ: equilibrium glide to where its drag reaches ALFM, then
// constant drag ALFM, by Simpson quadrature of ds = -V dV / D (nmi).
double predicted_range_nmi(double v, double bank_deg) {
  const Constants& k = consts();
  double vcg2 = k.vsat * k.vsat * (1.0 - k.alfm * 1.4 * std::cos(bank_deg * kDeg) / k.gs);
  double vcg = vcg2 > 0.0 ? std::sqrt(vcg2) : k.vq;
  if (vcg < k.vq) vcg = k.vq;
  const int n = 2000;
  const double h = (v - vcg) / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = vcg + i * h;
    const double f = x / eq_glide_drag(x, bank_deg);
    sum += (i == 0 || i == n) ? f : (i % 2 ? 4.0 * f : 2.0 * f);
  }
  const double s_eq_ft = sum * h / 3.0;
  const double s_cd_ft = (vcg * vcg - k.vq * k.vq) / (2.0 * k.alfm);
  return (s_eq_ft + s_cd_ft) * k.cnmfs;
}

// A state already past the constant-attitude phase, in phase `islect`.
EntryGuidance in_phase(int islect) {
  EntryGuidance g(consts());
  g.reset(islect, 1);
  return g;
}

// In the transition phase with its altitude-rate blend already finished
// (IDFG3 set, RDC = 0), so RDTREF is the transition's own reference.
EntryGuidance in_transition(double drefp_fps2) {
  EntryGuidance g = in_phase(4);
  g.state().drefp = drefp_fps2;
  g.state().idfg3 = 1;
  g.state().rdc = 0.0;
  return g;
}

}  // namespace

TEST_CASE("guidance constants load with their units and bad files are reported", "[guidance]") {
  const Constants& k = consts();
  CHECK(k.gs == 32.2);
  CHECK(k.rpt == 227.8);                       // nmi
  CHECK(k.rpt / k.cnmfs == Approx(1.3841391e6).epsilon(1e-6));  // table AI, ft
  CHECK(k.rpt1 / k.cnmfs == Approx(75951.4).epsilon(1e-5));     // table AI, ft
  CHECK(k.rte == 20909773.5);                  // listing DATA, not table AI's 2.090977347e7
  CHECK(k.atk == Approx(180.0 * 60.0 / kPi).epsilon(1e-9));    // 1 nmi = 1 arc minute

  const auto dir = std::filesystem::temp_directory_path() / "arfds_guidance_badunit";
  std::filesystem::create_directories(dir);
  std::ifstream src(kConstantsFile);
  std::stringstream text;
  text << src.rdbuf();
  std::string yaml = text.str();
  const std::string good = "DBAR:   {value: 48000.0,       unit: ft}";
  const auto at = yaml.find(good);
  REQUIRE(at != std::string::npos);
  yaml.replace(at, good.size(), "DBAR:   {value: 48000.0,       unit: m}");
  const auto bad = (dir / "guidance.yaml").string();
  std::ofstream(bad) << yaml;
  try {
    load_constants(bad);
    FAIL("a wrong unit must be refused");
  } catch (const LoadError& e) {
    const std::string what = e.what();
    CHECK(what.find("guidance.yaml:") != std::string::npos);
    CHECK(what.find("DBAR") != std::string::npos);
    CHECK(what.find("expected 'ft'") != std::string::npos);
  }
  CHECK_THROWS_AS(load_constants((dir / "missing.yaml").string()), LoadError);
}

TEST_CASE("REC runway frame: orthonormal, runway along RAZ, third axis down at the target",
          "[guidance]") {
  const Constants& k = consts();
  const double lat = kRunwayLatDeg * kDeg, lon = kRunwayLonDeg * kDeg;
  const double up[3] = {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  const double north[3] = {-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon),
                           std::cos(lat)};
  const double east[3] = {-std::sin(lon), std::cos(lon), 0.0};
  for (int i = 0; i < 3; ++i) {
    // Row 3 is -up (down); row 1 is the runway heading RAZ from north; row 2 its right.
    CHECK(k.rec[2][i] == Approx(-up[i]).margin(1e-12));
    CHECK(k.rec[0][i] == Approx(std::cos(k.raz) * north[i] + std::sin(k.raz) * east[i]).margin(1e-12));
    CHECK(k.rec[1][i] == Approx(-std::sin(k.raz) * north[i] + std::cos(k.raz) * east[i]).margin(1e-12));
    for (int j = 0; j < 3; ++j) {
      double rrt = 0.0, inv = 0.0;
      for (int m = 0; m < 3; ++m) {
        rrt += k.rec[i][m] * k.rec[j][m];
        inv += k.rec1[i][m] * k.rec[m][j];
      }
      CHECK(rrt == Approx(i == j ? 1.0 : 0.0).margin(1e-12));
      CHECK(inv == Approx(i == j ? 1.0 : 0.0).margin(1e-12));
    }
  }
  // RAZ = -44 deg: the runway heads north-west.
  CHECK(k.raz / kDeg == Approx(-44.0).margin(1e-6));
}

TEST_CASE("range from the listing's initial point is the great circle plus the circle arc",
          "[guidance]") {
  const Constants& k = consts();
  // 000457-000461: GCLDGIC=47.84, RLONDIC=17.2, HAIC=400000, PSIEDIC=336.72 deg.
  EntryGuidance g(k);
  Inputs in = inputs_at(47.84, 17.2, 24000.0, (336.72 - 360.0) * kDeg);
  in.reh_ft = kRadiusFt + 400000.0;
  const Outputs& o = g.step(in);
  const double gc_nmi =
      haversine_rad(47.84 * kDeg, 17.2 * kDeg, kRunwayLatDeg * kDeg, kRunwayLonDeg * kDeg) *
      (180.0 * 60.0 / kPi);
  // TRANGE is measured to the alignment-circle tangency point (at most DBAR+RTURN
  // from the runway) plus the arc ARC around the circle.
  const double arc_nmi = o.arc_ft * k.cnmfs;
  const double tangency_offset_nmi = (k.dbar + k.rturn) * k.cnmfs;
  INFO("gc " << gc_nmi << " nmi, TRANGE " << o.trange_nmi << " nmi, ARC " << arc_nmi << " nmi");
  CHECK(arc_nmi >= 0.0);
  CHECK(arc_nmi <= 2.0 * kPi * k.rturn * k.cnmfs + 1e-9);
  CHECK(std::fabs(o.trange_nmi - arc_nmi - gc_nmi) <= tangency_offset_nmi);
  CHECK(std::fabs(o.trange_nmi - gc_nmi) <= arc_nmi + tangency_offset_nmi);
}

TEST_CASE("range to go falls by the distance flown toward the target", "[guidance]") {
  // From the listing's initial point, 100 nmi along the great circle the guidance itself
  // heads for (PSIET): TRANGE must fall by 100 nmi, less what the shorter leg changes of the
  // arc around the alignment circle (far away, the approach direction hardly moves).
  const Constants& k = consts();
  const double lat0 = 47.84, lon0 = 17.2, dist_nmi = 100.0;
  EntryGuidance g0(k);
  Inputs in0 = inputs_at(lat0, lon0, 24000.0);
  const Outputs o0 = g0.step(in0);
  // Destination on the sphere of the guidance's radius (ATK nmi per radian, spherical
  // trigonometry written out here).
  const double R_nmi = 180.0 * 60.0 / kPi, del = dist_nmi / R_nmi, hd = o0.psiet_rad;
  const double la = lat0 * kDeg, lo = lon0 * kDeg;
  const double lat1 = std::asin(std::sin(la) * std::cos(del) + std::cos(la) * std::sin(del) * std::cos(hd));
  const double lon1 = lo + std::atan2(std::sin(hd) * std::sin(del) * std::cos(la),
                                      std::cos(del) - std::sin(la) * std::sin(lat1));
  EntryGuidance g1(k);
  const Outputs o1 = g1.step(inputs_at(lat1 / kDeg, lon1 / kDeg, 24000.0));
  INFO("TRANGE " << o0.trange_nmi << " -> " << o1.trange_nmi << " nmi, ARC " << o0.arc_ft * k.cnmfs
                 << " -> " << o1.arc_ft * k.cnmfs << " nmi");
  CHECK(o0.trange_nmi - o1.trange_nmi == Approx(dist_nmi).margin(0.5));
}

TEST_CASE("heading to the target and the azimuth error", "[guidance]") {
  // Due east of the runway on its parallel, far away: the initial great-circle
  // heading back toward it is west of north-west; DELAZ = PSIE - PSIET.
  EntryGuidance g(consts());
  const double lat1 = 30.0 * kDeg, lon1 = -90.0 * kDeg;
  const double lat2 = kRunwayLatDeg * kDeg, lon2 = kRunwayLonDeg * kDeg;
  // Initial great-circle course (spherical trigonometry).
  const double course = std::atan2(std::sin(lon2 - lon1) * std::cos(lat2),
                                   std::cos(lat1) * std::sin(lat2) -
                                       std::sin(lat1) * std::cos(lat2) * std::cos(lon2 - lon1));
  const Outputs& o = g.step(inputs_at(30.0, -90.0, 20000.0, 0.3));
  // The aim point is the tangency point a few miles from the runway: within 0.5 deg here.
  CHECK(o.psiet_rad == Approx(course).margin(0.5 * kDeg));
  CHECK(o.delaz_rad == Approx(0.3 - o.psiet_rad).margin(1e-12));
}

TEST_CASE("constant attitude until XLFAC reaches GSTART*GS", "[guidance]") {
  const Constants& k = consts();
  EntryGuidance g(k);
  Inputs in = inputs_at(47.84, 17.2, 25000.0, -0.4);
  // XLFAC = QSO*sqrt(CL^2+CD^2) = QSO*0.8*sqrt(2); GSTART*GS = 0.05*32.2 = 1.61 ft/s^2.
  const double cl_cd_norm = 0.8 * std::sqrt(2.0);
  in.qso_fps2 = 0.99 * 1.61 / cl_cd_norm;
  for (int i = 0; i < 3; ++i) {
    const Outputs& o = g.step(in);
    CHECK(o.islect == 0);
    CHECK(g.state().istrt == 0);
    CHECK(o.lights.ldiso61);
    CHECK(o.lights.ldiso109);
    CHECK_FALSE(o.lights.ldiso62);
    CHECK(o.alphac_deg == 34.25);
    // LOD1 = LMN = ALMN*XLOD: bank acos(0.9659) = 15 deg inside the deadband, or
    // acos(0.7986) = 37 deg outside it.
    const double bank = std::fabs(o.phicm_deg);
    CHECK((bank == Approx(15.0).margin(1e-6) || bank == Approx(37.0).margin(1e-3)));
  }
  in.qso_fps2 = 1.01 * 1.61 / cl_cd_norm;
  const Outputs& o = g.step(in);
  CHECK(g.state().istrt == 1);
  CHECK(o.islect != 0);
  CHECK_FALSE(o.lights.ldiso61);
  CHECK_FALSE(o.lights.ldiso109);
}

TEST_CASE("heat rate: drag profile meets the equilibrium glide at VBB; jump to constant drag",
          "[guidance]") {
  const Constants& k = consts();
  int n_heat = 0, n_drag = 0;
  // Same speed, different distances: far away T2 is small (constant drag wins),
  // close in T2 is large.
  for (double lon : {-20.0, -40.0, -60.0, -80.0, -100.0, -110.0}) {
    EntryGuidance g = in_phase(1);
    // PSIE = 90 deg: cos(PSIE) ~ 0, no oblate-Earth term in RDTREF (003521).
    const Outputs& o = g.step(inputs_at(34.0, lon, 23000.0, kPi / 2.0));
    const State& s = g.state();
    const double t2 = k.cnmfs * (23000.0 * 23000.0 - k.vq * k.vq) / (2.0 * (o.trange_nmi - k.rpt));
    CHECK(o.t2_fps2 == Approx(t2).epsilon(1e-12));
    // C21 + C22 V + C23 V^2 equals the equilibrium-glide drag at VBB = 20500 with
    // slope -3.5 D/V there (002723-002741).
    const double vbb = 20500.0;
    const double d_vbb = eq_glide_drag(vbb, s.bad);
    CHECK(s.c21 + s.c22 * vbb + s.c23 * vbb * vbb == Approx(d_vbb).epsilon(1e-9));
    CHECK(s.c22 + 2.0 * s.c23 * vbb == Approx(-3.5 * d_vbb / vbb).epsilon(1e-9));
    const double d_heat = s.c21 + s.c22 * 23000.0 + s.c23 * 23000.0 * 23000.0;
    if (d_heat <= t2) {
      ++n_heat;
      CHECK(o.islect == 1);
      CHECK(o.drefp_fps2 == Approx(d_heat).epsilon(1e-12));
      CHECK(o.lights.ldiso62);
      CHECK(o.lights.ldiso46);
      // hdot_ref = HS*(dD/dV - 2D/V) + C4 + C5 V with C4 = C5 = 0 above 13600 ft/s
      // (exponential atmosphere, D = rho V^2 S CD / 2m, dV/dt = -D).
      const double dddv = s.c22 + 2.0 * s.c23 * 23000.0;
      CHECK(o.rdtref_fps ==
            Approx(o.hs_ft * (dddv - 2.0 * d_heat / 23000.0)).epsilon(1e-9));
    } else {
      ++n_drag;
      CHECK(o.islect == 3);
      CHECK(o.drefp_fps2 == Approx(t2).epsilon(1e-12));
      CHECK(o.lights.ldiso64);
      CHECK(o.lights.ldiso48);
    }
  }
  CHECK(n_heat > 0);
  CHECK(n_drag > 0);
}

TEST_CASE("heat rate -> equilibrium glide below 20500 ft/s; drag reference closed form",
          "[guidance]") {
  const Constants& k = consts();
  EntryGuidance g = in_phase(1);
  const Outputs& o = g.step(inputs_at(30.0, -150.0, 20400.0));
  REQUIRE(o.islect == 2);
  CHECK(o.lights.ldiso63);
  CHECK(o.lights.ldiso47);
  CHECK_FALSE(o.lights.ldiso62);
  const double bad = g.state().bad;
  CHECK(bad >= 0.0);
  CHECK(bad <= 85.0);
  // DREFP = (VSOVS-1)*GS/(-1.4 cos BAD)
  const double vsovs = 20400.0 * 20400.0 / k.vsats;
  // (1e-9: the listing's DTR comes from PI = 3.1415926535.)
  CHECK(o.drefp_fps2 == Approx((vsovs - 1.0) * k.gs / (-1.4 * std::cos(bad * kDeg))).epsilon(1e-9));
  CHECK(o.drefp_fps2 < o.t2_fps2);
}

TEST_CASE("equilibrium-glide bank iteration makes the predicted range reach the target",
          "[guidance]") {
  const Constants& k = consts();
  EntryGuidance g = in_phase(2);
  // The iteration runs while the first guess's VCG is below V (003055); from a
  // 60 deg guess that needs V above about 17 400 ft/s.
  const double v = 19500.0;
  const Inputs in = inputs_at(32.0, -150.0, v);
  Outputs o{};
  for (int i = 0; i < 8; ++i) o = g.step(in);  // one secant step per pass
  REQUIRE(o.islect == 2);
  const double bad = g.state().bad;
  INFO("BAD " << bad << " deg, TRANGE " << o.trange_nmi << " nmi");
  REQUIRE(bad > 0.0);
  REQUIRE(bad < 85.0);
  // Range predicted by quadrature with the converged bank = distance to go - RPT.
  CHECK(predicted_range_nmi(v, bad) == Approx(o.trange_nmi - k.rpt).margin(0.5));
  CHECK(o.drefp_fps2 == Approx(eq_glide_drag(v, bad)).epsilon(1e-9));
}

TEST_CASE("equilibrium glide and constant drag switch to transition below 9000 ft/s",
          "[guidance]") {
  for (int phase : {2, 3}) {
    EntryGuidance g = in_phase(phase);
    g.state().drefp = 20.0;
    Inputs in = inputs_at(34.0, -124.0, 9001.0);
    in.ha_ft = 120000.0;
    CHECK(g.step(in).islect != 4);  // no transition at or above 9000 ft/s
    in.v_fps = 8999.0;
    const Outputs& o = g.step(in);
    CHECK(o.islect == 4);
    CHECK(o.lights.ldiso65);
    CHECK_FALSE(o.lights.ldiso63);
    CHECK_FALSE(o.lights.ldiso64);
  }
}

TEST_CASE("equilibrium glide jumps to constant drag when DREFP reaches T2", "[guidance]") {
  // Close to the target the constant drag T2 needed is large; the glide's drag
  // reference is then compared with it (003223).
  int n_glide = 0, n_drag = 0;
  for (double lon : {-150.0, -140.0, -131.0, -128.0}) {
    EntryGuidance g = in_phase(2);
    const Outputs& o = g.step(inputs_at(34.0, lon, 12000.0));
    if (o.islect == 3) {
      ++n_drag;
      CHECK(o.drefp_fps2 == Approx(o.t2_fps2).epsilon(1e-12));
    } else {
      ++n_glide;
      CHECK(o.islect == 2);
      CHECK(o.drefp_fps2 < o.t2_fps2);
    }
  }
  CHECK(n_glide > 0);
  CHECK(n_drag > 0);
}

TEST_CASE("constant drag: T2 and the altitude-rate blend from the glide value", "[guidance]") {
  const Constants& k = consts();
  EntryGuidance g = in_phase(3);
  State& s = g.state();
  s.vold = 12500.0;       // last glide pass
  s.rdtold = -300.0;
  Inputs in = inputs_at(34.0, -128.0, 12400.0);
  in.psie_rad = kPi / 2.0;  // cos(PSIE) = 0: no oblate-Earth term in RDTREF
  const Outputs& o = g.step(in);
  REQUIRE(o.islect == 3);
  const double t2 = o.t2_fps2;
  CHECK(o.drefp_fps2 == t2);
  // C4 = -1768, C5 = .13 for 13100 < V <= 13600; 6845 < V <= 13100: C4 = -65, C5 = 0.
  const double hs = o.hs_ft;
  const double raw = -2.0 * hs * t2 / 12400.0 - 65.0;
  // V1OLD = VOLD-500 = 12000; RDC = .002*(raw - RDTOLD); blended = raw - RDC*(V - V1OLD).
  const double blended = raw - 0.002 * (raw - (-300.0)) * (12400.0 - 12000.0);
  CHECK(o.rdtref_fps == Approx(blended).epsilon(1e-12));
  // At V = VOLD the blend would give back RDTOLD exactly: raw - .002*(raw-old)*500 = old.
  CHECK(raw - 0.002 * (raw + 300.0) * 500.0 == Approx(-300.0).epsilon(1e-12));
  (void)k;
}

TEST_CASE("transition: drag reference meets the target range with the energy-linear profile",
          "[guidance]") {
  const Constants& k = consts();
  EntryGuidance g = in_transition(25.0);
  Inputs in = inputs_at(34.2, -123.0, 6000.0);
  in.ha_ft = 110000.0;
  in.reh_ft = kRadiusFt + in.ha_ft;
  Outputs o{};
  for (int i = 0; i < 6; ++i) o = g.step(in);  // secant on DREFP, one step a pass
  REQUIRE(o.islect == 4);
  const double d = o.drefp_fps2;
  const double eef = k.gs * in.ha_ft + 0.5 * in.v_fps * in.v_fps;
  const double dlim = 2.0 * k.gs / std::sqrt(1.0 + o.xlod * o.xlod);
  INFO("DREFP " << d << ", DLIM " << dlim << ", TRANGE " << o.trange_nmi);
  REQUIRE(d < dlim);
  // Drag linear in energy from d (at eef) to DF (at EEF4): range = ln(d/DF)/C11.
  const double c11 = (d - k.df) / (eef - k.eef4);
  const double range_nmi = k.cnmfs * std::log(d / k.df) / c11;
  CHECK(range_nmi == Approx(o.trange_nmi - k.rpt1).margin(0.05));
}

TEST_CASE("lateral deadband YB(V) schedule and its 5 deg freeze", "[guidance]") {
  // YB = -7.5 deg + 0.00625 deg per ft/s, limited to 5..17.5 deg (002370-002403).
  struct Case { double v, yb_deg; };
  EntryGuidance g = in_phase(2);
  for (Case c : {Case{20000.0, 17.5}, Case{4000.0, 17.5}, Case{3000.0, 11.25},
                 Case{2500.0, 8.125}, Case{2100.0, 5.625}}) {
    g.state().islect = 4;
    g.state().drefp = 20.0;
    Inputs in = inputs_at(34.3, -121.0, c.v);
    in.ha_ft = 80000.0;
    CHECK(g.step(in).yb_rad / kDeg == Approx(c.yb_deg).margin(1e-6));
  }
  // Below 2000 ft/s YB reaches 5 deg (< 5.1 deg): from then on it stays there.
  Inputs in = inputs_at(34.3, -121.0, 1900.0);
  in.ha_ft = 70000.0;
  CHECK(g.step(in).yb_rad / kDeg == Approx(5.0).margin(1e-6));
  in.v_fps = 3000.0;
  CHECK(g.step(in).yb_rad / kDeg == Approx(5.0).margin(1e-6));
}

TEST_CASE("bank reversal when |DELAZ| >= YB and the roll is away from the target",
          "[guidance]") {
  const Constants& k = consts();
  // Drag far below the reference drives LOD1 to -XLOD: bank +-180 deg, so the
  // sign of ROLLC shows RK2ROL.
  auto run = [&](double delaz, double rk2rol, double* after_rk2rol) {
    EntryGuidance g = in_transition(30.0);
    Inputs in = inputs_at(34.0, -123.0, 12000.0);
    in.ha_ft = 100000.0;
    in.qso_fps2 = 2.0;
    const double psiet = g.step(in).psiet_rad;  // first pass sets ISTART and RK2ROL
    g.state().rk2rol = rk2rol;
    in.psie_rad = psiet + delaz;
    const Outputs o = g.step(in);
    *after_rk2rol = g.state().rk2rol;
    return o;
  };
  double r = 0.0;
  // YB at 12000 ft/s is 17.5 deg = 0.3054 rad.
  Outputs o = run(0.35, +1.0, &r);
  CHECK(r == -1.0);             // reversed: RK2ROL = -sign(DELAZ)
  CHECK(o.rollc_rad < 0.0);
  o = run(-0.35, -1.0, &r);
  CHECK(r == +1.0);
  CHECK(o.rollc_rad > 0.0);
  o = run(0.25, +1.0, &r);      // inside the deadband: no reversal
  CHECK(r == +1.0);
  o = run(-0.35, +1.0, &r);     // already turning toward the target
  CHECK(r == +1.0);
  // First pass: RK2ROL = -SIGN(1., DELAZ) (002360).
  EntryGuidance g(k);
  g.reset(2, 1);
  Inputs in = inputs_at(30.0, -150.0, 12000.0);
  in.psie_rad = 0.5;
  const double delaz = g.step(in).delaz_rad;
  CHECK(g.state().rk2rol == (delaz >= 0.0 ? -1.0 : 1.0));
}

TEST_CASE("angle-of-attack command schedule", "[guidance]") {
  struct Case { double v, alpha_deg; };
  // Hand calculation from 003603-003641:
  //   V > 13600:          34.25
  //   9000 < V <= 13600:  16.836 + .00128 V          (11000 -> 30.916)
  //   5000 < V <= 9000:   4.3516 + .0040563 V - 1.543e-7 V^2
  //                        (8500 -> 4.3516 + 34.47855 - 11.148175 = 27.681975)
  //                        (6000 -> 4.3516 + 24.3378 - 5.5548 = 23.1346)
  //   V <= 5000:          5.385 + .003077 V          (4000 -> 17.693)
  for (Case c : {Case{20000.0, 34.25}, Case{13601.0, 34.25}, Case{11000.0, 30.916},
                 Case{8500.0, 27.681975}, Case{6000.0, 23.1346}, Case{4000.0, 17.693}}) {
    EntryGuidance g = in_phase(4);
    g.state().drefp = 20.0;
    Inputs in = inputs_at(34.0, -123.0, c.v);
    in.ha_ft = 100000.0;
    CHECK(g.step(in).alphac_deg == Approx(c.alpha_deg).margin(1e-9));
  }
  // The schedule the guidance flies is continuous where its pieces join, at 13600, 9000 and
  // 5000 ft/s, to the print's rounding (0.01 deg): just above and at each break.
  for (double v_break : {13600.0, 9000.0, 5000.0}) {
    double alpha[2];
    for (int side = 0; side < 2; ++side) {
      EntryGuidance g = in_phase(4);
      g.state().drefp = 20.0;
      Inputs in = inputs_at(34.0, -123.0, side == 0 ? v_break + 1e-6 : v_break);
      in.ha_ft = 100000.0;
      alpha[side] = g.step(in).alphac_deg;
    }
    INFO("V " << v_break << " ft/s: alpha_c " << alpha[0] << " above, " << alpha[1] << " at the break");
    CHECK(alpha[0] == Approx(alpha[1]).margin(0.01));
  }
}

TEST_CASE("roll command limited to 1.22173 rad below 8000 ft/s", "[guidance]") {
  // Below 5000 ft/s the same position would need little drag; move closer in.
  auto bank = [](double v, double lon_deg = -123.0) {
    EntryGuidance g = in_transition(30.0);
    g.state().rk2rol = -1.0;
    g.state().istart = 1;
    Inputs in = inputs_at(34.0, lon_deg, v);
    in.ha_ft = 100000.0;
    in.qso_fps2 = 2.0;   // drag far below the reference: LOD1 -> -XLOD, bank near 180 deg
    in.psie_rad = g.step(in).psiet_rad;  // no heading error
    g.state().rk2rol = -1.0;
    return g.step(in).rollc_rad;
  };
  // With no heading error LOD1 = SIGN(LMN, LOD1) = -0.9659 XLOD: bank 165 deg.
  CHECK(bank(8500.0) == Approx(-165.0 * kDeg).margin(1e-6));
  CHECK(bank(7000.0) == Approx(-1.22173).margin(1e-12));
  CHECK(bank(4000.0, -121.0) == Approx(-1.22173).margin(1e-12));
}

TEST_CASE("controller gains C16, C17 and the sample test", "[guidance]") {
  const Constants& k = consts();
  // Continuity of the printed C16 pieces at 40, 20 and 7.5 ft/s^2 and of C17 at 7.5.
  CHECK(0.105 - 0.001 * 40.0 == Approx(0.065).margin(1e-12));
  CHECK(0.105 - 0.001 * 20.0 == Approx(0.1794 - 0.00472 * 20.0).margin(1e-12));
  CHECK(0.1794 - 0.00472 * 7.5 == Approx(0.35 - 0.0274667 * 7.5).margin(1e-6));
  CHECK(0.00678 - 0.000264 * 7.5 == Approx(0.014 - 0.00122667 * 7.5).margin(1e-6));
  // Drag 30 ft/s^2: C16 = .105-.03 = .075, C17 = max(.003, .00678-.00792) = .003.
  EntryGuidance g = in_phase(2);
  Inputs in = inputs_at(30.0, -150.0, 12000.0);
  in.ccl1 = 0.0;     // XLOD -> 0.5 floor; DRAG = XLFAC/sqrt(1.25)
  in.ccd1 = 1.0;
  in.qso_fps2 = 30.0 * std::sqrt(1.25);
  Outputs o = g.step(in);
  CHECK(o.drag_fps2 == Approx(30.0).epsilon(1e-12));
  CHECK(o.xlod == 0.5);
  CHECK(o.c16 == Approx(0.075).epsilon(1e-12));
  CHECK(o.c17 == 0.003);
  // 002072 with GUIDDT = .04: due at t = 0, .04, .08; not at .02.
  CHECK(sample_due(k, 0.0, 0.04, 1));
  CHECK(sample_due(k, 0.08, 0.04, 0));
  CHECK_FALSE(sample_due(k, 0.02, 0.04, 1));
  CHECK_FALSE(sample_due(k, 0.04, 0.04, 2));
}

TEST_CASE("entry_guidance block in a diagram: constants relative to the diagram, ISLECIC",
          "[guidance]") {
  const auto dir = std::filesystem::temp_directory_path() / "arfds_guidance_block";
  std::filesystem::create_directories(dir / "data");
  std::filesystem::copy_file(kConstantsFile, dir / "data" / "guidance.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto file = dir / "guidance_diagram.yaml";
  std::ofstream(file) << R"(
diagram: guidance_test
inputs: [v, vinert, ha, hadot, reh, sgclat, cgclat, rlon, psie, gamma, cl, cd, cy, qso]
parameters:
  ISLECIC: {value: 2, unit: "-", doc: initial guidance phase}
  NSTRT: {value: 1, unit: "-", doc: skip the constant-attitude test}
blocks:
  - name: guid
    type: entry_guidance
    inputs: {v_fps: v, vinert_fps: vinert, ha_ft: ha, hadot_fps: hadot, reh_ft: reh,
             sin_gclat: sgclat, cos_gclat: cgclat, rlon_rad: rlon, psie_rad: psie, gamma_rad: gamma,
             cl_total: cl, cd_total: cd, cy_side: cy, qs_over_mass_fps2: qso}
    params: {constants: data/guidance.yaml, ISLECIC: ISLECIC, NSTRT: NSTRT}
)";
  auto d = Diagram::load(file);
  Simulation sim(d);
  const Inputs in = inputs_at(34.0, -128.0, 12000.0);
  const std::pair<const char*, double> values[] = {
      {"v", in.v_fps},     {"vinert", in.vinert_fps}, {"ha", in.ha_ft},
      {"hadot", in.hadot_fps}, {"reh", in.reh_ft},    {"sgclat", in.sin_gclat}, {"cgclat", in.cos_gclat},
      {"rlon", in.rlon_rad}, {"psie", in.psie_rad},   {"gamma", in.gamma_rad},
      {"cl", in.ccl1},     {"cd", in.ccd1},           {"cy", in.cy_side},
      {"qso", in.qso_fps2}};
  sim.start();
  for (const auto& [name, value] : values) sim.set_input(*d->find_signal(name), value);
  sim.evaluate();
  // Same answer as the core called directly from the same reset.
  EntryGuidance g = in_phase(2);
  const Outputs& o = g.step(in);
  CHECK(sim.signal("guid.phase") == 2);
  CHECK(sim.signal("guid.alpha_cmd_deg") == o.alphac_deg);
  CHECK(sim.signal("guid.bank_cmd_deg") == o.phicm_deg);
  CHECK(sim.signal("guid.range_nmi") == o.trange_nmi);
  CHECK(sim.signal("guid.drag_ref_fps2") == o.drefp_fps2);
  CHECK(sim.signal("guid.ldiso63") == 1.0);
}

TEST_CASE("oblate-Earth term turns the altitude-rate reference into a radius rate",
          "[guidance]") {
  // HADOT is the geocentric radius rate; over an oblate Earth the surface radius
  // RSO(lat) changes along the track, so r-dot = h-dot + dRSO/dlat * lat-dot with
  // lat-dot = V cos(gamma) cos(PSIE) / REH. The listing's 1.5389E-17*V*REH^2*sin*cos
  // (003521) approximates -dRSO/dlat*lat-dot; check it against the ellipsoid of 000764.
  const double re = 20925662.73, rp = 20855024.2;
  auto rso = [&](double lat) {
    return re / std::sqrt(1.0 + (re * re / (rp * rp) - 1.0) * std::sin(lat) * std::sin(lat));
  };
  auto hdot_ref = [](double psie) {
    EntryGuidance g = in_phase(3);
    Inputs in = inputs_at(40.0, -140.0, 15000.0, psie);
    in.ha_ft = 0.0;           // at the surface the two forms coincide best
    in.reh_ft = 20925662.73 / std::sqrt(1.0 + (20925662.73 * 20925662.73 /
                                                (20855024.2 * 20855024.2) - 1.0) *
                                                   std::pow(std::sin(40.0 * kDeg), 2));
    return g.step(in).rdtref_fps;
  };
  const double lat = 40.0 * kDeg, dl = 1e-6;
  const double drso_dlat = (rso(lat + dl) - rso(lat - dl)) / (2.0 * dl);
  const double reh = rso(lat);
  const double term = drso_dlat * 15000.0 * std::cos(-0.01) / reh;  // north, PSIE = 0
  const double listing_term = hdot_ref(0.0) - hdot_ref(kPi / 2.0);
  INFO("listing " << listing_term << " ft/s, ellipsoid " << term << " ft/s");
  CHECK(term < -40.0);  // tens of ft/s: not negligible
  CHECK(listing_term == Approx(term).epsilon(0.02));
}

TEST_CASE("targeting: the tangency point by the angle-sum identity is the listing's COS/SIN(DVHEAD)",
          "[guidance]") {
  // guidance::step forms COS(DVHEAD), SIN(DVHEAD) (002236-002242) from the ATAN2 arguments,
  // and DVHEAD itself by one ATAN2 of those put back on its branch; here 002151-002333 are
  // written out as printed, with two ATAN2s and cos and sin of the angle, and TRANGE, ARC
  // and PSIET must agree to rounding. Points on both sides of the runway, inside and
  // outside the alignment circle, near and far, all around it.
  const Constants& k = consts();
  auto mult = [](const double m[3][3], const double x[3], double y[3]) {
    const double t[3] = {x[0], x[1], x[2]};
    for (int i = 0; i < 3; ++i) y[i] = m[i][0] * t[0] + m[i][1] * t[1] + m[i][2] * t[2];
  };
  auto sgn = [](double a, double b) { return b >= 0.0 ? std::fabs(a) : -std::fabs(a); };
  const double lat0 = kRunwayLatDeg, lon0 = kRunwayLonDeg;
  std::vector<std::array<double, 2>> points = {
      {47.84, 17.2},       {30.0, -90.0},        {lat0 + 0.3, lon0 - 0.2},
      {lat0 - 0.4, lon0 + 0.5}, {lat0 + 0.02, lon0 + 0.03},
      {lat0 - 0.03, lon0 - 0.01}, {lat0 + 0.001, lon0}, {-20.0, 150.0}};
  // A ring of bearings at several distances: the vehicle ahead of, behind and beside the
  // runway, on both sides, inside and outside the alignment circles, so that A - C of
  // DVHEAD (002222) takes every branch step() has to restore.
  for (double dist_deg : {0.03, 0.1, 0.4, 2.0, 15.0})
    for (int b = 0; b < 24; ++b) {
      const double brg = (b * 15.0 + 7.0) * kDeg;
      points.push_back({lat0 + dist_deg * std::cos(brg), lon0 + dist_deg * std::sin(brg)});
    }
  int outside_pi = 0;  // points where the listing's DVHEAD is beyond ATAN2's range
  for (const auto& p : points) {
    Inputs in = inputs_at(p[0], p[1], 20000.0, 0.3);
    EntryGuidance g(k);
    const Outputs& o = g.step(in);
    // The listing as printed.
    const double sl = std::sin(p[0] * kDeg), cl = std::cos(p[0] * kDeg);
    const double so = std::sin(in.rlon_rad), co = std::cos(in.rlon_rad);
    const double xyze[3] = {in.reh_ft * co * cl, in.reh_ft * so * cl, in.reh_ft * sl};
    double rg[3], rgp[3];
    mult(k.rec, xyze, rg);
    rg[2] += k.rte;
    rgp[0] = rg[0] + k.dbar;
    rgp[1] = rg[1] - sgn(k.rturn, rg[1]);
    rgp[2] = rg[2];
    const double dt = std::sqrt(std::fmax(0.0, rgp[0] * rgp[0] + rgp[1] * rgp[1] - k.rturn * k.rturn));
    const double dvhead = std::atan2(-rgp[1], -rgp[0]) - sgn(std::atan2(k.rturn, dt), rg[1]);
    outside_pi += std::fabs(dvhead) > k.pi;
    double u = std::fabs(dvhead);
    if (rgp[0] > 0.0 && std::fabs(rg[1]) < k.rturn) u = k.tpi - u;
    const double arc = k.rturn * u;
    rgp[0] = -dt * std::cos(dvhead);
    rgp[1] = -dt * std::sin(dvhead);
    rg[2] -= k.rte;
    const double n1 = std::sqrt(rg[0] * rg[0] + rg[1] * rg[1] + rg[2] * rg[2]);
    const double tare[3] = {rg[0] - rgp[0], rg[1] - rgp[1], rg[2] - rgp[2]};
    const double n2 = std::sqrt(tare[0] * tare[0] + tare[1] * tare[1] + tare[2] * tare[2]);
    double cth = 0.0;  // DOT of the UNVEC results, as 002256-002262
    for (int j = 0; j < 3; ++j) cth += (rg[j] / n1) * (tare[j] / n2);
    const double trange = k.atk * std::acos(cth) + arc * k.cnmfs;
    double ta[3] = {-rgp[0], -rgp[1], -rgp[2]};
    mult(k.rec1, ta, ta);
    const double cigar[3][3] = {{-sl * co, -sl * so, cl}, {-so, co, 0.0}, {-cl * co, -cl * so, -sl}};
    double tap[3];
    mult(cigar, ta, tap);
    for (int j = 0; j < 2; ++j)
      if (std::fabs(tap[j]) <= k.tap_min) tap[j] = sgn(k.tap_min, tap[j]);
    const double psiet = std::atan2(tap[1], tap[0]);
    INFO("lat " << p[0] << " lon " << p[1] << ": TRANGE " << trange << " nmi, DT " << dt << " ft");
    // step() forms DVHEAD by one ATAN2 of COS/SIN(DVHEAD) and restores the branch:
    // rounding only (~1e-16 rad on RTURN).
    CHECK(o.arc_ft == Approx(arc).margin(1e-8));
    // Rounding of the tangency point (~1e-9 ft at 2e7 ft) through ACOS: well under 1e-6 nmi
    // at these ranges (ACOS amplifies it only where the vehicle is at the tangency point).
    CHECK(o.trange_nmi == Approx(trange).margin(1e-6));
    CHECK(o.psiet_rad == Approx(psiet).margin(1e-9));
  }
  CHECK(outside_pi > 0);  // the branch restore was exercised
}
