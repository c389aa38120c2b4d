// Generic blocks at the edges of their parameters (docs/hardening.md): tables whose grid
// size overflows, or whose values or breakpoints span more than a double; NaN in inline
// table data; a transfer function too long to factor; crossed rate limits, a negative dead
// zone, a negative counter limit and jet counts far past an int. Each was a crash, a hang,
// or a wrong output with exit 0.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;
using Catch::Contains;

namespace {
std::shared_ptr<const Diagram> load(const std::string& body, const std::string& inputs = "") {
  return Diagram::load_string("diagram: t\n" + (inputs.empty() ? "" : "inputs: [" + inputs + "]\n") + "blocks:\n" + body);
}
std::string load_message(const std::string& body) {
  try {
    load(body);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}
std::string start_message(const std::string& body) {
  try {
    Simulation s(load(body));
    s.start();
  } catch (const RunError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("tables: a grid past 2^64 points, spans past a double, NaN inline", "[blocks][limits]") {
  // 256^8 = 2^64 wrapped to 0: `values: []` loaded and the lookup read past the end (SIGSEGV).
  std::string axis = "[";
  for (int i = 0; i < 256; ++i) axis += (i ? "," : "") + std::to_string(i);
  axis += "]";
  std::string axes;
  for (int k = 0; k < 8; ++k) axes += (k ? "," : "") + axis;
  CHECK_THAT(load_message("  - {name: s, type: constant, params: {value: 1}}\n"
                          "  - {name: L, type: lookup, inputs: [s, s, s, s, s, s, s, s], params: {breakpoints: [" +
                          axes + "], values: []}}\n"),
             Contains("more than 2^64 points"));
  // y between -1e308 and 1e308 at x = 0.5 was inf (1e308 - -1e308 overflows); a span that fits works.
  CHECK_THAT(load_message("  - {name: s, type: constant, params: {value: 0.5}}\n"
                          "  - {name: L, type: lookup, inputs: [s], params: {breakpoints: [[0, 1]], values: [-1e308, 1e308]}}\n"),
             Contains("values span more than a double holds"));
  CHECK_THAT(load_message("  - {name: s, type: constant, params: {value: 0}}\n"
                          "  - {name: S, type: schedule, inputs: {u: s}, params: {points: [[-1e308, 0], [1e308, 1]]}}\n"),
             Contains("breakpoints span more than a double holds"));
  {
    Simulation sim(load("  - {name: s, type: constant, params: {value: 0.5}}\n"
                        "  - {name: L, type: lookup, inputs: [s], params: {breakpoints: [[0, 1]], values: [-8e307, 8e307]}}\n"));
    sim.evaluate();
    CHECK(sim.signal("L.y") == 0.0);
  }
  // NaN in inline data loaded, and faulted at run time without a place.
  CHECK_THAT(load_message("  - {name: s, type: constant, params: {value: 0}}\n"
                          "  - {name: S, type: schedule, inputs: {u: s}, params: {points: [[0, .nan], [1, 1]]}}\n"),
             Contains("block 'S'") && Contains("is not finite"));
}

TEST_CASE("transfer_function: a denominator too long to factor is refused before it is factored", "[blocks][limits]") {
  // 1,000 coefficients took minutes in the eigenvalue solver (under the sanitizers), 10^5
  // asked for 80 GB; at most 16 real roots and 8 complex pairs are used anyway.
  std::string den = "[1";
  for (int i = 0; i < 1000; ++i) den += ", 1";
  den += "]";
  CHECK_THAT(load_message("  - {name: s, type: constant, params: {value: 1}}\n"
                          "  - {name: tf, type: transfer_function, inputs: {u: s}, params: {num: [1], den: " + den + "}}\n"),
             Contains("den has degree 1000; at most 32"));
  CHECK_THAT(load_message("  - {name: s, type: constant, params: {value: 1}}\n"
                          "  - {name: tf, type: transfer_function, inputs: {u: s}, params: {num: [], den: [1, 1]}}\n"),
             Contains("num is empty"));
}

TEST_CASE("crossed rate limits, a negative dead zone and counter limit are refused at run start", "[blocks][limits]") {
  // The actuator ran the wrong way (-5 deg/s while the command was +9.5).
  CHECK_THAT(start_message("  - {name: s, type: constant, params: {value: 10}}\n"
                           "  - {name: m, type: modlag, inputs: {u: s}, params: {gain: 10, rate_min: 5, rate_max: -5}}\n"),
             Contains("block 'm': rate_min > rate_max"));
  // y = u + 3 for u > -3: a jump and a bias, not a dead zone.
  CHECK_THAT(start_message("  - {name: s, type: constant, params: {value: 1}}\n"
                           "  - {name: d, type: deadband, inputs: {u: s}, params: {width: -3}}\n"),
             Contains("block 'd': width must be >= 0"));
  // The output flipped between +5 and -5 every step.
  CHECK_THAT(start_message("  - {name: z, type: constant, params: {value: 0}}\n"
                           "  - {name: c, type: up_down_counter, inputs: {yaw_neg: z, yaw_pos: z, roll_neg: z, roll_pos: z},"
                           " params: {limit: -5}}\n"),
             Contains("block 'c': limit must be >= 0"));
  // Limits that are fine still run.
  CHECK(start_message("  - {name: s, type: constant, params: {value: 1}}\n"
                      "  - {name: d, type: deadband, inputs: {u: s}, params: {width: 0}}\n") == "no error");
}

TEST_CASE("up_down_counter: a jet count far past an int is clamped, not an undefined cast", "[blocks][limits][rcs]") {
  // static_cast<int>(1e300) gave -2147483648 (undefined): the count is clamped to 1e9 first,
  // and DELANUD then to its limit.
  auto d = load("  - {name: c, type: up_down_counter, inputs: {yaw_neg: yn, yaw_pos: z, roll_neg: z, roll_pos: z}}\n",
                "yn, z");
  Simulation s(d);
  s.set_input(*d->find_signal("yn"), 0.0);
  s.evaluate();
  s.step();
  s.set_input(*d->find_signal("yn"), 1e300);
  s.evaluate();
  CHECK(s.signal("c.count") == 1e9);  // yaw_sign -1: -(-1) (1e300 - 0) + 0.1, clamped
  CHECK(s.signal("c.y") == 5.0);      // 0.1 deg a count, held at the 5 deg limit
}
