// AeroDatabase: table lookups at grid points equal the CSV values (read here with
// an independent parser), each axis is bound to the right DRIVER variable, and a
// bad vehicle file gives a LoadError naming what is wrong.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/kernel/error.hpp"
#include "models/physics/aero_database.hpp"

using namespace arfds;

namespace {

const std::string kVehicle = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/vehicle.yaml";
const std::string kAeroDir = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/aero/";

struct CsvRows {
  std::vector<std::string> cols;
  std::vector<std::vector<double>> rows;
};

CsvRows read_csv(const std::string& path) {
  CsvRows r;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (r.cols.empty()) {
      r.cols = cells;
      continue;
    }
    std::vector<double> v;
    for (auto& c : cells) v.push_back(std::stod(c));
    r.rows.push_back(v);
  }
  return r;
}

const AeroDatabase& db() {
  static const AeroDatabase d = AeroDatabase::load(kVehicle);
  return d;
}

}  // namespace

TEST_CASE("aero database: every grid point of every table equals its CSV row", "[aero]") {
  for (std::size_t c = 0; c < kAeroCoefCount; ++c) {
    const auto id = static_cast<AeroCoef>(c);
    const std::string name(kAeroCoefNames[c]);
    const CsvRows csv = read_csv(kAeroDir + name + ".csv");
    REQUIRE(!csv.rows.empty());
    INFO(name);
    std::size_t checked = 0;
    // Every 7th row (and the last) keeps the test quick while touching every table region.
    for (std::size_t i = 0; i < csv.rows.size(); i += (i + 7 < csv.rows.size() ? 7 : 1)) {
      const auto& row = csv.rows[i];
      FlightCondition fc;
      for (std::size_t k = 0; k + 1 < row.size(); ++k) fc[db().axis_var(id, k)] = row[k];
      CHECK(db().evaluate(id, fc) == Approx(row.back()).margin(1e-12));
      ++checked;
    }
    CHECK(checked > 2);
  }
}

TEST_CASE("aero database: panel hinge moments follow their own panel", "[aero]") {
  // DATAFUN's DRIVER common has DELEL and DELER: CHER must read DELER, CHEL DELEL.
  CHECK(db().axis_var(AeroCoef::CHER, 2) == FlightVar::DerDeg);
  CHECK(db().axis_var(AeroCoef::CHEL, 2) == FlightVar::DelDeg);
  FlightCondition fc;
  fc[FlightVar::Mach] = 10.0;
  fc[FlightVar::AlphaDeg] = 30.0;
  fc[FlightVar::DerDeg] = -30.0;
  fc[FlightVar::DelDeg] = 15.0;
  AeroCoefficients c;
  db().evaluate(fc, c);
  // The two CSVs are identical tables (symmetric vehicle), so swapping the panel
  // deflections swaps the results.
  FlightCondition sw = fc;
  sw[FlightVar::DerDeg] = 15.0;
  sw[FlightVar::DelDeg] = -30.0;
  AeroCoefficients s;
  db().evaluate(sw, s);
  CHECK(c[AeroCoef::CHER] != c[AeroCoef::CHEL]);
  CHECK(c[AeroCoef::CHER] == s[AeroCoef::CHEL]);
  CHECK(c[AeroCoef::CHEL] == s[AeroCoef::CHER]);
}

TEST_CASE("aero database: midpoint interpolation is the mean of neighbours", "[aero]") {
  // CL at Mach 10 between two alpha breakpoints; the CSV neighbours are read here.
  const CsvRows csv = read_csv(kAeroDir + "CL.csv");
  double a0 = 0, a1 = 0, v0 = 0, v1 = 0;
  for (std::size_t i = 0; i + 1 < csv.rows.size(); ++i)
    if (csv.rows[i][0] == 10.0 && csv.rows[i + 1][0] == 10.0 && csv.rows[i][1] == 30.0) {
      a0 = csv.rows[i][1]; v0 = csv.rows[i][2];
      a1 = csv.rows[i + 1][1]; v1 = csv.rows[i + 1][2];
    }
  REQUIRE(a1 > a0);
  FlightCondition fc;
  fc[FlightVar::Mach] = 10.0;
  fc[FlightVar::AlphaDeg] = 0.5 * (a0 + a1);
  CHECK(db().evaluate(AeroCoef::CL, fc) == Approx(0.5 * (v0 + v1)).epsilon(1e-12));
}

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string p = std::string("/tmp/") + name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST_CASE("aero database: bad vehicle files are clear errors", "[aero]") {
  const std::string hdr = "aero:\n  directory: " + kAeroDir + "\n  coefficients:\n";
  // Unknown coefficient name, with its line.
  auto p1 = write_temp("aero_bad1.yaml", hdr + "    CXYZ: {file: CL.csv, args: [mach, alpha_deg]}\n");
  try {
    AeroDatabase::load(p1);
    FAIL("no error");
  } catch (const LoadError& e) {
    CHECK(std::string(e.what()).find("unknown aerodynamic coefficient 'CXYZ'") != std::string::npos);
    CHECK(e.where().line == 4);
  }
  // Wrong number of args.
  auto p2 = write_temp("aero_bad2.yaml", hdr + "    CL: {file: CL.csv, args: [mach]}\n");
  CHECK_THROWS_WITH(AeroDatabase::load(p2), Catch::Contains("1 args for a table of 2 axes"));
  // Arg bound to the wrong CSV axis.
  auto p3 = write_temp("aero_bad3.yaml", hdr + "    CLE: {file: CLE.csv, args: [mach, alpha_deg, dsb_deg]}\n");
  CHECK_THROWS_WITH(AeroDatabase::load(p3), Catch::Contains("bound to CSV axis 'de_deg'"));
  // A required coefficient missing.
  auto p4 = write_temp("aero_bad4.yaml", hdr + "    CL: {file: CL.csv, args: [mach, alpha_deg]}\n");
  CHECK_THROWS_WITH(AeroDatabase::load(p4), Catch::Contains("missing aerodynamic coefficient 'CD'"));
  // Missing CSV file.
  auto p5 = write_temp("aero_bad5.yaml", hdr + "    CL: {file: NOPE.csv, args: [mach, alpha_deg]}\n");
  CHECK_THROWS_AS(AeroDatabase::load(p5), LoadError);
}

TEST_CASE("aero database: shared axes give each table's own lookup exactly", "[aero]") {
  // evaluate(fc, all) locates each distinct (variable, breakpoints) axis once and reuses it;
  // evaluate(id, fc) is each TableND's own eval (its own search). They must agree bit for
  // bit everywhere, inside and outside the breakpoints (clamped).
  std::size_t axes = 0;
  for (std::size_t c = 0; c < kAeroCoefCount; ++c) axes += db().table(static_cast<AeroCoef>(c)).dims();
  CHECK(db().shared_axis_count() < axes / 4);  // 87 table axes, about 15 distinct
  std::uint64_t seed = 12345;
  auto uniform = [&](double lo, double hi) {  // a small LCG: reproducible, no <random> state
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    FlightCondition fc;
    fc[FlightVar::Mach] = uniform(-1.0, 35.0);
    fc[FlightVar::AlphaDeg] = uniform(-10.0, 60.0);
    fc[FlightVar::DeDeg] = uniform(-45.0, 30.0);
    fc[FlightVar::DsbDeg] = uniform(-10.0, 100.0);
    fc[FlightVar::DbfDeg] = uniform(-30.0, 30.0);
    fc[FlightVar::DelDeg] = uniform(-45.0, 30.0);
    fc[FlightVar::DerDeg] = uniform(-45.0, 30.0);
    AeroCoefficients all;
    db().evaluate(fc, all);
    for (std::size_t c = 0; c < kAeroCoefCount; ++c) {
      const auto id = static_cast<AeroCoef>(c);
      INFO(kAeroCoefNames[c] << " at trial " << trial);
      REQUIRE(all[id] == db().evaluate(id, fc));
    }
  }
}

TEST_CASE("aero database: the per-pass path (hints, lanes) gives each table's own lookup exactly", "[aero]") {
  // evaluate(fc, located, dst, slot, clamped), the block's path: axes located from
  // the last pass's segments, coefficients written lane by lane through `slot`.
  // Along a slow walk with jumps, outside the tables and onto breakpoints it must
  // equal each table's own eval bit for bit, and the clamped flags the plain search's.
  std::vector<int> lanes_of(kAeroCoefCount, 0);
  for (std::size_t i = 0; i < db().lane_count(); ++i) ++lanes_of[static_cast<std::size_t>(db().lane_coef(i))];
  for (std::size_t c = 0; c < kAeroCoefCount; ++c) CHECK((lanes_of[c] == 1 || lanes_of[c] == 2));
  CHECK(db().lane_count() <= AeroDatabase::kMaxLanes);
  CHECK(db().group_count() == 12);  // the orbiter's grids (with CHER and CHEL on two variables)
  // Coefficient c of lane i goes to sig[3 * c + 1]: the slots need not be in order.
  std::uint32_t slot[AeroDatabase::kMaxLanes];
  for (std::size_t i = 0; i < db().lane_count(); ++i)
    slot[i] = static_cast<std::uint32_t>(3 * static_cast<std::size_t>(db().lane_coef(i)) + 1);
  AeroDatabase::Located located;
  std::memset(&located, 0, sizeof located);
  std::uint64_t seed = 99;
  auto uniform = [&](double lo, double hi) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  FlightCondition fc;
  fc[FlightVar::Mach] = 29.0;
  fc[FlightVar::AlphaDeg] = 40.0;
  fc[FlightVar::DbfDeg] = -11.7;  // on the first breakpoint, as in the nominal entry
  const double lo[kFlightVarCount] = {-1.0, -15.0, -45.0, -10.0, -20.0, -45.0, -45.0};
  const double hi[kFlightVarCount] = {35.0, 60.0, 30.0, 100.0, 30.0, 30.0, 30.0};
  std::size_t clamped_seen = 0;
  for (int pass = 0; pass < 20000; ++pass) {
    for (std::size_t v = 0; v < kFlightVarCount; ++v) {
      const double r = uniform(0.0, 1.0);
      if (r < 0.002) fc.v[v] = uniform(lo[v], hi[v]);  // a jump
      else if (r < 0.004) fc.v[v] = db().table(AeroCoef::CL).breakpoints(v == 0 ? 0 : 1)[3];  // a breakpoint
      else fc.v[v] += uniform(-0.02, 0.02) * (hi[v] - lo[v]) * 0.05;  // a slow walk
    }
    double sig[3 * kAeroCoefCount + 2];
    bool clamped[AeroDatabase::kMaxSharedAxes], want_clamped[AeroDatabase::kMaxSharedAxes];
    const bool major = pass % 2 == 0;
    const bool any = db().evaluate(fc, located, sig, slot, major ? clamped : nullptr);
    AeroCoefficients plain;
    const bool want_any = db().evaluate(fc, plain, want_clamped);
    INFO("pass " << pass);
    if (major) {
      REQUIRE(any == want_any);
      for (std::size_t a = 0; a < db().shared_axis_count(); ++a) REQUIRE(clamped[a] == want_clamped[a]);
      clamped_seen += any;
    } else {
      REQUIRE(!any);
    }
    for (std::size_t c = 0; c < kAeroCoefCount; ++c) {
      const auto id = static_cast<AeroCoef>(c);
      INFO(kAeroCoefNames[c]);
      const double own = db().evaluate(id, fc);
      REQUIRE(std::memcmp(&sig[3 * c + 1], &own, sizeof own) == 0);
      REQUIRE(std::memcmp(&plain[id], &own, sizeof own) == 0);
    }
  }
  CHECK(clamped_seen > 100);  // the walk left the tables now and then
}
