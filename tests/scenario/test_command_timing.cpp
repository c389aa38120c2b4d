// When a command's change shows (docs/hardening.md "Semantics decided"): commands at
// t_n run after the row of t_n is recorded, so a value set by run:at(t_n, ...) is in the
// row of t_{n+1}, not t_n.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;

TEST_CASE("a value set by run:at(t) shows in the next row", "[api][timing]") {
  Workspace w;
  w.write("u.yaml", "diagram: u\ninputs: [u]\nblocks:\n  - {name: g, type: gain, inputs: {u: u}, params: {k: 1}}\n"
                    "outputs:\n  y: g.y\n");
  const auto r = w.run("at.lua",
                       "local r = arfds.load('u.yaml'):run{steps_per_second = 10}\n"
                       "r:record{signals = {'y'}}\n"
                       "r:at(0.5, function(run) run:set('u', 1) end)\n"
                       "return r:go(1).t\n");
  REQUIRE(r.exit_code == 0);
  const auto rows = lines(slurp(w.out() / "run1" / "record.csv"));
  REQUIRE(rows.size() == 12);  // header, t = 0 .. 1 s
  CHECK(split(rows[6], ',')[0] == "0.5");
  CHECK(std::strtod(split(rows[6], ',')[1].c_str(), nullptr) == 0.0);  // before the command
  CHECK(std::strtod(split(rows[7], ',')[1].c_str(), nullptr) == 1.0);  // t = 0.6 s
}
