// Trim check through AeroDatabase: rows of the trim table in
// models/orbiter/data/aero/README.md (nominal alpha and speed-brake schedules of
// TM X-3496, body flap -11.7 deg, c.g. at the moment reference point). The
// schedules below are the README's (listing 003590-003641 alpha, 003727 on DELSB).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "models/physics/aero_database.hpp"

using namespace arfds;
using C = AeroCoef;

namespace {

double alpha_schedule_deg(double v) {
  if (v > 13600.0) return 34.25;
  if (v > 9000.0) return 16.836 + 0.00128 * v;
  if (v > 5000.0) return 4.3516 + 0.0040563 * v - 1.543e-7 * v * v;
  return 5.385 + 0.003077 * v;
}
double speed_brake_deg(double v) {
  if (v >= 10000.0) return 0.0;
  if (v > 8000.0) return 85.0 + 0.0425 * (8000.0 - v);
  if (v >= 4500.0) return 85.0;
  if (v >= 4000.0) return 55.0 + 0.06 * (v - 4000.0);
  return 55.0;
}
double mach_of(double v) {
  if (v >= 5000.0) return v / 1000.0;
  const double a = 968.0 + (1000.0 - 968.0) * (v - 1500.0) / (5000.0 - 1500.0);
  return v / a;
}

struct Row {
  double v, dele, cl, cd;
};

}  // namespace

TEST_CASE("aero trim: README trim table rows reproduced", "[aero][trim]") {
  static const AeroDatabase db =
      AeroDatabase::load(std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/data/vehicle.yaml");
  // V ft/s, DELE deg, CL, CD from the README table (printed to 0.01 deg, 1e-4).
  const Row rows[] = {{26000, -4.15, 0.7429, 0.5754}, {12500, -3.50, 0.7063, 0.5283},
                      {10000, -1.88, 0.6233, 0.4236}, {8000, 0.21, 0.5678, 0.3636},
                      {5000, -0.81, 0.4337, 0.2432},  {4000, -7.11, 0.3810, 0.2004},
                      {2000, -4.90, 0.3392, 0.1967}};
  for (const Row& r : rows) {
    FlightCondition fc;
    fc[FlightVar::Mach] = mach_of(r.v);
    fc[FlightVar::AlphaDeg] = alpha_schedule_deg(r.v);
    fc[FlightVar::DsbDeg] = speed_brake_deg(r.v);
    fc[FlightVar::DbfDeg] = -11.7;
    auto cm_total = [&](double de) {
      fc[FlightVar::DeDeg] = de;
      AeroCoefficients c;
      db.evaluate(fc, c);
      return c[C::CM] + c[C::CME] + c[C::CMSB] + c[C::CMBF];
    };
    // Bisection on the bracket around the README's value (CM is monotonic in DELE there).
    double lo = r.dele - 2.0, hi = r.dele + 2.0;
    double flo = cm_total(lo);
    REQUIRE(flo * cm_total(hi) < 0.0);
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      const double fm = cm_total(mid);
      if (flo * fm <= 0.0) hi = mid; else { lo = mid; flo = fm; }
    }
    const double de = 0.5 * (lo + hi);
    fc[FlightVar::DeDeg] = de;
    AeroCoefficients c;
    db.evaluate(fc, c);
    const double cl = c[C::CL] + c[C::CLE] + c[C::CLSB] + c[C::CLBF];
    const double cd = c[C::CD] + c[C::CDE] + c[C::CDSB] + c[C::CDBF];
    INFO("V = " << r.v << " ft/s: DELE " << de << " CL " << cl << " CD " << cd);
    CHECK(de == Approx(r.dele).margin(0.0051));
    CHECK(cl == Approx(r.cl).margin(0.00006));
    CHECK(cd == Approx(r.cd).margin(0.00006));
  }
}
