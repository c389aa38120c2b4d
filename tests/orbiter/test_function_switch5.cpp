// Function switch 5 (listing 001721 IF(LDISI(37))800,801 and 003770): on, the aerodynamic
// data base is evaluated on the first pass of a step only and its coefficients hold through
// the later passes; off (the nominal), it is evaluated on every pass at the pass's state.
// After step() the signal store holds the last (corrector) pass's values, which is what
// tells the two apart here.
#include <catch2/catch.hpp>

#include <string>

#include "entry_fixture.hpp"

using namespace arfds;

namespace {
struct PassValues {
  int held = 0, moved = 0;
  double first_cl = 0.0;
};

PassValues fly_steps(double fs5, Scheme scheme, int steps) {
  auto d = arfds::test::orbiter();
  Simulation sim(d);
  sim.set_param("FS5", fs5);
  sim.options().scheme = scheme;
  PassValues r;
  const char* coefs[] = {"db.CL", "db.CD", "db.CM", "db.CLDA", "db.CHEL"};
  for (int k = 0; k < steps; ++k) {
    sim.evaluate();
    double major[5];
    for (int c = 0; c < 5; ++c) major[c] = sim.signal(coefs[c]);
    if (k == 0) r.first_cl = major[0];
    sim.step();
    bool all_same = true;
    for (int c = 0; c < 5; ++c) all_same = all_same && sim.signal(coefs[c]) == major[c];
    (all_same ? r.held : r.moved) += 1;
  }
  return r;
}
}  // namespace

TEST_CASE("function switch 5 holds the aerodynamic data base after the first pass", "[orbiter][switch]") {
  for (Scheme scheme : {Scheme::RK2, Scheme::RK4}) {
    INFO("scheme " << static_cast<int>(scheme));
    const PassValues on = fly_steps(1.0, scheme, 50);
    const PassValues off = fly_steps(0.0, scheme, 50);
    CHECK(on.held == 50);   // every later pass saw the first pass's coefficients
    CHECK(off.moved == 50);  // every pass computes its own (alpha, Mach move within a step)
    CHECK(on.first_cl == off.first_cl);  // the first pass is the same lookup either way
  }
}
