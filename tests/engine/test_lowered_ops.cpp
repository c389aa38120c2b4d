// Every lowered operation (engine/kernel/lowered.hpp): a diagram with one block of each lowerable
// type, fed by signals that cross zero, equality and the limits during the run. Checked
// three ways: the planned run (its lowered blocks run as interpreted tapes) equals the run
// as drawn (one output() call per block) bit for bit at every step; every such block is on
// a tape; and the values at chosen times equal the blocks' formulas written out here.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "engine/kernel/compiled_tapes.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;

namespace {
// w = t - 2.5 crosses zero at t = 2.5, s = sin(w) crosses w there, c = cos(w).
const char* kOps = R"(
diagram: lowered_ops
parameters:
  W: {value: 0.75, unit: "-", doc: dead zone half-width}
blocks:
  - {name: clock, type: test_clock}
  - {name: cm, type: constant, params: {value: -2.5}}
  - {name: c1, type: constant, params: {value: 1.0}}
  - {name: w, type: sum, inputs: [clock, cm]}
  - {name: t1, type: sum, inputs: [clock, c1]}
  - {name: s, type: trig, inputs: {u: w}, params: {fn: sin}}
  - {name: c, type: trig, inputs: {u: w}, params: {fn: cos}}
  - {name: sd, type: trig, inputs: {u: clock}, params: {fn: sin, angle_unit: deg}}
  - {name: ta, type: trig, inputs: {u: s}, params: {fn: tan}}
  - {name: as, type: trig, inputs: {u: s}, params: {fn: asin, angle_unit: deg}}
  - {name: ac, type: trig, inputs: {u: s}, params: {fn: acos}}
  - {name: at, type: trig, inputs: {u: w}, params: {fn: atan}}
  - {name: at2, type: trig, inputs: {a: s, b: w}, params: {fn: atan2, angle_unit: deg}}
  - {name: sq, type: math_function, inputs: {u: clock}, params: {fn: sqrt}}
  - {name: ex, type: math_function, inputs: {u: s}, params: {fn: exp}}
  - {name: lg, type: math_function, inputs: {u: t1}, params: {fn: log}}
  - {name: lg10, type: math_function, inputs: {u: t1}, params: {fn: log10}}
  - {name: lt, type: compare, inputs: {a: w, b: s}, params: {op: lt}}
  - {name: le, type: compare, inputs: {a: w, b: s}, params: {op: le}}
  - {name: gt, type: compare, inputs: {a: w, b: s}, params: {op: gt}}
  - {name: ge, type: compare, inputs: {a: w, b: s}, params: {op: ge}}
  - {name: eq, type: compare, inputs: {a: w, b: s}, params: {op: eq}}
  - {name: ne, type: compare, inputs: {a: w, b: s}, params: {op: ne}}
  - {name: pos, type: compare, inputs: {a: c, b: s}, params: {op: gt}}
  - {name: and2, type: logic, inputs: [lt, pos], params: {op: and}}
  - {name: and3, type: logic, inputs: [lt, pos, ne], params: {op: and}}
  - {name: or2, type: logic, inputs: [gt, pos], params: {op: or}}
  - {name: or3, type: logic, inputs: [gt, eq, pos], params: {op: or}}
  - {name: xor2, type: logic, inputs: [lt, pos], params: {op: xor}}
  - {name: xor3, type: logic, inputs: [lt, pos, ne], params: {op: xor}}
  - {name: not, type: logic, inputs: [pos], params: {op: not}}
  - {name: max2, type: max, inputs: [w, s]}
  - {name: max3, type: max, inputs: [w, s, c]}
  - {name: min2, type: min, inputs: [w, s]}
  - {name: min3, type: min, inputs: [w, s, c]}
  - {name: abs, type: abs, inputs: {u: w}}
  - {name: vlim, type: variable_limiter, inputs: {u: w, limit: s}}
  - {name: dead, type: deadband, inputs: {u: w}, params: {width: W}}
  - {name: p3, type: product, inputs: [w, s, c], params: {k: 2.0}}
  - {name: p2, type: product, inputs: [w, s], params: {k: -0.5}}
  - {name: p1, type: product, inputs: [c], params: {k: 3.0}}
  - {name: g, type: gain, inputs: {u: w}, params: {k: 1.5}}
  - {name: lim, type: limiter, inputs: {u: w}, params: {min: -1.0, max: 0.5}}
  - {name: div, type: divide, inputs: {a: s, b: w}, params: {eps: 0.01}}
  - {name: sw, type: switch, inputs: {cond: pos, a: w, b: s}}
  - {name: a1, type: sum, inputs: [c], params: {gains: [0.25], bias: 1.0}}
  - {name: a3, type: sum, inputs: [w, s, c], params: {signs: "+-+", gains: [1.0, 2.0, 0.5], bias: -0.125}}
  - {name: total, type: sum, inputs: [sd, ta, as, ac, at, at2, sq, ex, lg, lg10, le, ge, and2, and3, or2,
                                      or3, xor2, xor3, not, max2, max3, min2, min3, abs, vlim, dead, p3,
                                      p2, p1, g, lim, div, sw, a1, a3]}
  - {name: x, type: integrator, inputs: {u: total}}
)";

// Every signal and state after every major pass of `steps` RK2 steps.
std::vector<std::vector<double>> history(bool plan, int steps) {
  Simulation sim(Diagram::load_string(kOps));
  sim.options().steps_per_second = 10;
  sim.options().plan_passes = plan;
  std::vector<std::vector<double>> h;
  sim.start();
  for (int k = 0; k < steps; ++k) {
    sim.evaluate();
    h.push_back(sim.context().sig);
    h.back().insert(h.back().end(), sim.context().x.begin(), sim.context().x.end());
    sim.step();
  }
  return h;
}

double truth(bool b) { return b ? 1.0 : 0.0; }
}  // namespace

TEST_CASE("every lowered operation computes its block's output, on a tape and as drawn", "[plan][lowered]") {
  const auto planned = history(true, 60), drawn = history(false, 60);
  REQUIRE(planned.size() == drawn.size());
  for (std::size_t k = 0; k < planned.size(); ++k) {
    INFO("step " << k);
    REQUIRE(planned[k].size() == drawn[k].size());
    CHECK(std::memcmp(planned[k].data(), drawn[k].data(), planned[k].size() * sizeof(double)) == 0);
  }

  Simulation sim(Diagram::load_string(kOps));
  sim.options().steps_per_second = 10;
  sim.start();
  // 44 blocks lowered: all but the clock, the constants (fixed for the run), the 35-input
  // total and the integrator. All of them read the clock, so each pass runs them all, as one
  // tape, interpreted: the program has no compiled code for this diagram.
  const Simulation::PlanStats st = sim.plan_stats();
  CHECK(st.tapes == 2);
  CHECK(st.tape_ops == 2 * 44);
  CHECK(st.compiled_tapes == 0);
  // The emitter writes each operation with its operands as literals.
  const std::string src = compiled_tapes_source(sim.tape_ops(), "the test");
  CHECK(src.find("lowered::atan2(s[") != std::string::npos);
  CHECK(src.find("lowered::deadband(s[") != std::string::npos);
  CHECK(src.find("lowered::divide(s[") != std::string::npos);
  CHECK(src.find("lowered::limit(s[") != std::string::npos);
  CHECK(src.find("IN_A") == std::string::npos);
  CHECK(src.find("K_0") == std::string::npos);

  // The values, from the blocks' definitions (docs/blocks.md), at t = 0.5, 2.5 and 4.2.
  const double deg = 180.0 / std::numbers::pi;
  for (int k = 0; k <= 42; ++k) {
    sim.evaluate();
    if (k == 5 || k == 25 || k == 42) {
      const double t = sim.context().t, w = t - 2.5, s = std::sin(w), c = std::cos(w);
      INFO("t = " << t);
      CHECK(sim.signal("sd.y") == std::sin(t * (std::numbers::pi / 180.0)));
      CHECK(sim.signal("ta.y") == std::tan(s));
      CHECK(sim.signal("as.y") == std::asin(s) * deg);
      CHECK(sim.signal("ac.y") == std::acos(s));
      CHECK(sim.signal("at.y") == std::atan(w));
      CHECK(sim.signal("at2.y") == std::atan2(s, w) * deg);
      CHECK(sim.signal("sq.y") == std::sqrt(t));
      CHECK(sim.signal("ex.y") == std::exp(s));
      CHECK(sim.signal("lg.y") == std::log(t + 1.0));
      CHECK(sim.signal("lg10.y") == std::log10(t + 1.0));
      CHECK(sim.signal("lt.y") == truth(w < s));
      CHECK(sim.signal("le.y") == truth(w <= s));
      CHECK(sim.signal("gt.y") == truth(w > s));
      CHECK(sim.signal("ge.y") == truth(w >= s));
      CHECK(sim.signal("eq.y") == truth(w == s));
      CHECK(sim.signal("ne.y") == truth(w != s));
      const bool lt = w < s, pos = c > s, ne = w != s, gt = w > s, eq = w == s;
      CHECK(sim.signal("and2.y") == truth(lt && pos));
      CHECK(sim.signal("and3.y") == truth(lt && pos && ne));
      CHECK(sim.signal("or2.y") == truth(gt || pos));
      CHECK(sim.signal("or3.y") == truth(gt || eq || pos));
      CHECK(sim.signal("xor2.y") == truth(lt != pos));
      CHECK(sim.signal("xor3.y") == truth((lt != pos) != ne));
      CHECK(sim.signal("not.y") == truth(!pos));
      CHECK(sim.signal("max2.y") == std::max(w, s));
      CHECK(sim.signal("max3.y") == std::max({w, s, c}));
      CHECK(sim.signal("min2.y") == std::min(w, s));
      CHECK(sim.signal("min3.y") == std::min({w, s, c}));
      CHECK(sim.signal("abs.y") == std::fabs(w));
      const double b = std::max(s, 0.0);
      CHECK(sim.signal("vlim.y") == std::clamp(w, -b, b));
      CHECK(sim.signal("dead.y") == (std::fabs(w) <= 0.75 ? 0.0 : w - std::copysign(0.75, w)));
      CHECK(sim.signal("p3.y") == 2.0 * w * s * c);
      CHECK(sim.signal("p2.y") == -0.5 * w * s);
      CHECK(sim.signal("p1.y") == 3.0 * c);
      CHECK(sim.signal("g.y") == 1.5 * w);
      CHECK(sim.signal("lim.y") == std::clamp(w, -1.0, 0.5));
      const double den = std::fabs(w) < 0.01 ? (w < 0.0 ? -0.01 : 0.01) : w;  // sign(0) = +
      CHECK(sim.signal("div.y") == s / den);
      CHECK(sim.signal("sw.y") == (pos ? w : s));
      CHECK(sim.signal("a1.y") == 1.0 + 0.25 * c);
      CHECK(sim.signal("a3.y") == ((-0.125 + 1.0 * w) + -2.0 * s) + 0.5 * c);  // in input order
    }
    sim.step();
  }
}
