// Every block type of the library on the per-step path: no heap allocation
// (global operator new counted while steps run), under RK4 and AM4.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "../common/alloc_counter.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

using arfds::test::g_allocs;
using arfds::test::g_counting;

using namespace arfds;

TEST_CASE("block library allocates nothing per step", "[alloc]") {
  if (!arfds::test::kAllocCounting) {
    WARN("SKIPPED: allocation counting is off under AddressSanitizer (the normal build checks it)");
    return;
  }
  const std::string cl = std::string(ARFDS_SHARED_DIR) + "/reference/orbiter-aero/CLE.csv";
  auto d = Diagram::load_string(R"Y(
blocks:
  - {name: one, type: constant, params: {value: 1.0}}
  - {name: t, type: integrator, inputs: {u: one}}
  - {name: s, type: trig, inputs: {u: t}, params: {fn: sin}}
  - {name: g, type: gain, inputs: {u: s}, params: {k: 2}}
  - {name: sm, type: sum, inputs: [g, one], params: {signs: "+-"}}
  - {name: pr, type: product, inputs: [g, s]}
  - {name: dv, type: divide, inputs: {a: g, b: s}}
  - {name: ab, type: abs, inputs: {u: g}}
  - {name: sg, type: sign, inputs: {u: g}}
  - {name: mn, type: min, inputs: [g, s]}
  - {name: mx, type: max, inputs: [g, s]}
  - {name: cp, type: compare, inputs: {a: g, b: s}, params: {op: gt}}
  - {name: lg, type: logic, inputs: [cp], params: {op: not}}
  - {name: sw, type: switch, inputs: {cond: cp, a: g, b: s}}
  - {name: shd, type: sample_hold, inputs: {u: g, trigger: cp}}
  - {name: ud, type: unit_delay, inputs: {u: g}}
  - {name: de, type: derivative_estimate, inputs: {u: g}}
  - {name: ex, type: expression, inputs: {a: g, b: s}, params: {expr: "a*b + sin(a)"}}
  - {name: li, type: limiter, inputs: {u: g}, params: {min: -1, max: 1}}
  - {name: vl, type: variable_limiter, inputs: {u: g, limit: s}}
  - {name: hy, type: hysteresis, inputs: {u: g}, params: {type: 2, on: 1, off: 0.5}}
  - {name: qz, type: quantizer_hysteresis, inputs: {u: g}, params: {thresholds: [0.05, 0.2, 1.0], levels: [2, 4]}, rate: step}
  - {name: db, type: deadband, inputs: {u: g}, params: {width: 0.3}}
  - {name: rl, type: rate_limiter, inputs: {u: g}, params: {rate: 3}}
  - {name: m, type: constant, params: {value: 7.0}}
  - {name: lk, type: lookup, inputs: [m, g, s], params: {file: )Y" + cl + R"Y(}}
  - {name: sc, type: schedule, inputs: {u: g}, params: {points: [[0, 1], [1, 2]]}}
  - {name: c1, type: convolution_first_order, inputs: {u: g}, params: {W: 3, nterm: 3}}
  - {name: c2, type: convolution_second_order, inputs: {u: g}, params: {D: 1, E: 9, nterm: 2}}
  - {name: tf, type: transfer_function, inputs: {u: g}, params: {num: [1, 2], den: [1, 3, 5, 2]}}
  - {name: ml, type: modlag, inputs: {u: g}, params: {gain: 10, rate_min: -5, rate_max: 5, min: -1, max: 1}}
  - {name: udc, type: up_down_counter, inputs: {yaw_neg: ab, yaw_pos: one, roll_neg: ab, roll_pos: one}}
  - {name: ck, type: clock}
  - {name: stp, type: step, params: {time: 1}}
  - {name: rmp, type: ramp, params: {slope: 2}}
  - {name: sin1, type: sine, params: {amplitude: 1, frequency: 0.5}}
  - {name: pul, type: pulse, params: {period: 0.5, width: 0.1}}
  - {name: wn, type: noise, params: {sigma: 1, period: 0.04}}
  - {name: bln, type: noise, params: {kind: band_limited, psd: 1, period: 0.08}}
)Y");
  for (Scheme sc : {Scheme::RK4, Scheme::AM4}) {
    Simulation sim(d);
    sim.options().scheme = sc;
    sim.start();
    sim.step();
    g_allocs = 0;
    g_counting = true;
    for (int i = 0; i < 500; ++i) sim.step();
    sim.evaluate();
    g_counting = false;
    CHECK(g_allocs.load() == 0);
  }
}
