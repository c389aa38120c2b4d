// The linear commands on the edges of their input (docs/hardening.md): a model with no
// states, sweep intervals far below a step or below the resolution of the times, a sample
// interval past the scan's Nyquist frequency, an analysis failing part-way along a sweep,
// repeated signals, and an output file that cannot be renamed into place.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "linear/operating_point.hpp"
#include "../common/command.hpp"

namespace fs = std::filesystem;

namespace {
using Out = arfds::test::CommandOutput;
Out run(const std::string& args) { return arfds::test::run_command(std::string(ARFDS_BINARY) + " " + args); }
fs::path fresh(const char* name) {
  const auto d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}
int data_rows(const fs::path& csv) {
  std::ifstream f(csv);
  std::string line;
  int n = -1;  // the header
  while (std::getline(f, line)) ++n;
  return n;
}

// y' = 2 (1 - y): a loop broken at c (the gain's output), with the q-bar and Mach signals the
// margins command reads.
const char* kLoop =
    "diagram: loop\n"
    "blocks:\n"
    "  - {name: one, type: constant, params: {value: 1.0}}\n"
    "  - {name: e, type: sum, inputs: [one, y], params: {gains: [1.0, -1.0]}}\n"
    "  - {name: c, type: gain, inputs: [e], params: {k: 2.0}}\n"
    "  - {name: y, type: integrator, inputs: {u: c}}\n"
    "  - {name: qbar_psf, type: constant, params: {value: 100.0}}\n"
    "  - {name: mach, type: constant, params: {value: 2.0}}\n";
}  // namespace

TEST_CASE("sweep_times counts its points and refuses intervals below the times' resolution", "[linear][limits]") {
  using arfds::linear::sweep_times;
  const auto t = sweep_times(0, 2000, 20, 100000);
  REQUIRE(t.size() == 101);
  CHECK(t.back() == 2000.0);
  CHECK(t[37] == 740.0);
  CHECK(sweep_times(1, 1, 1e-300, 100000).size() == 1);  // from = to: one point, however small the interval
  CHECK_THROWS_WITH(sweep_times(0, 1, 1e-300, 100000), Catch::Contains("more than 100000 points"));
  CHECK_THROWS_WITH(sweep_times(0, 1e300, 1e-300, 100000), Catch::Contains("more than 100000 points"));
  // The spacing of doubles at 1e20 is 16384: 1e20 + 1000 is 1e20.
  CHECK_THROWS_WITH(sweep_times(1e20, 1e20 + 65536, 1000, 100000), Catch::Contains("below the resolution"));
  CHECK_THROWS_WITH(sweep_times(0, 1, 0, 100000), Catch::Contains("every > 0"));
  CHECK_THROWS_WITH(sweep_times(0, 1, -0.0, 100000), Catch::Contains("every > 0"));
  CHECK_THROWS_WITH(sweep_times(2, 1, 1, 100000), Catch::Contains("to >= from"));
  CHECK_THROWS_WITH(sweep_times(0, INFINITY, 1, 100000), Catch::Contains("finite"));
}

TEST_CASE("arfds margins: a model with no states, a tiny interval, a long sample interval", "[linear][limits][cli]") {
  const auto dir = fresh("arfds_linear_limits");
  // No states at all: the eigenvalue solver used to read A(0,0) of a 0x0 matrix (SIGSEGV).
  const auto nostate = write(dir / "nostate.yaml",
                             "diagram: nostate\ninputs: [u]\nblocks:\n  - {name: g, type: gain, inputs: [u], params: {k: 2.0}}\n");
  Out o = run("margins " + nostate + " -b g --at 0 --qbar-signal g --mach-signal g --out " + (dir / "ns").string());
  INFO(o.text);
  CHECK(o.rc == 0);
  CHECK_THAT(o.text, Catch::Contains("inactive"));  // u is free: nothing feeds g back
  CHECK(data_rows(dir / "ns" / "margins.csv") == 1);

  const auto loop = write(dir / "loop.yaml", kLoop);
  // from = to with every = 1e-300 was an endless sweep (t = from + every * n never passed to).
  o = run("margins " + loop + " -b c --from 1 --to 1 --every 1e-300");
  CHECK(o.rc == 0);
  CHECK_THAT(o.text, Catch::Contains("1 points, 1 loop analyses"));
  o = run("margins " + loop + " -b c --from 1e20 --to 1.000000000000002e20 --every 1000");
  CHECK(o.rc == 2);
  CHECK_THAT(o.text, Catch::Contains("below the resolution of the times"));

  // -k 100000 at 25 steps/s samples every 4000 s: pi/4000 = 7.854e-4 rad/s, below the
  // scan's 1e-3 rad/s. The scan ran downwards and reported a margin (exit 0).
  o = run("margins " + loop + " -b c --at 0 -k 100000");
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("sample interval 4000 s is too long: its Nyquist frequency 0.000785398 rad/s"));
  // -k 10000: the margins scan fits under pi/400 = 7.854e-3 rad/s, the Bode chart's 0.01 does not.
  o = run("margins " + loop + " -b c --at 0 -k 10000 --bode --out " + (dir / "bode").string());
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("Bode chart: the sample interval 400 s is too long"));
}

TEST_CASE("run:report{margins} with from = to and a tiny interval is one point, not an endless sweep", "[linear][limits][lua]") {
  const auto dir = fresh("arfds_linear_limits_lua");
  write(dir / "loop.yaml", kLoop);
  const auto lua = write(dir / "tiny.lua",
                         "local r = arfds.load('loop.yaml'):run{name = 'loop'}\n"
                         "r:go(2)\n"
                         "r:report{margins = {breaks = {'c'}, from = 1, to = 1, every = 1e-300}}\n");
  Out o = run("run " + lua + " --no-plot --out " + (dir / "out").string());
  INFO(o.text);
  REQUIRE(o.rc == 0);
  CHECK(data_rows(dir / "out" / "loop" / "margins.csv") == 1);
  const auto bad = write(dir / "bad.lua",
                         "local r = arfds.load('loop.yaml'):run{name = 'loop'}\n"
                         "r:go(2)\n"
                         "r:report{margins = {breaks = {'c'}, from = 0, to = 1, every = 1e-300}}\n");
  o = run("run " + bad + " --no-plot --out " + (dir / "bad").string());
  CHECK(o.rc != 0);
  CHECK_THAT(o.text, Catch::Contains("run:report{margins}: a sweep from 0 s to 1 s every 1e-300 s has more than 100000 points"));
}

TEST_CASE("arfds margins: an analysis failing part-way keeps the points before it and exits 1", "[linear][limits][cli]") {
  const auto dir = fresh("arfds_linear_limits_fail");
  // x = 1 - t reaches 0 at t = 1 s, where d sqrt(x)/dx is infinite: the linearisation at 1 s
  // cannot be made, those at 0 and 0.5 s can.
  const auto f = write(dir / "sqrt.yaml",
                       "diagram: fail2\n"
                       "parameters: {SPS: {value: 4, unit: \"-\"}}\n"
                       "run_options: {steps_per_second: SPS}\n"
                       "blocks:\n"
                       "  - {name: m1, type: constant, params: {value: -1.0}}\n"
                       "  - {name: x, type: integrator, inputs: {u: m1}, params: {initial: 1.0}}\n"
                       "  - {name: r, type: math_function, inputs: [x], params: {fn: sqrt}}\n"
                       "  - {name: g, type: gain, inputs: [r], params: {k: -0.5}}\n"
                       "  - {name: z, type: integrator, inputs: {u: g}}\n"
                       "  - {name: qbar_psf, type: constant, params: {value: 100.0}}\n"
                       "  - {name: mach, type: constant, params: {value: 2.0}}\n");
  const Out o = run("margins " + f + " -b r --from 0 --to 2 --every 0.5 --out " + (dir / "out").string());
  INFO(o.text);
  CHECK(o.rc == 1);
  CHECK_THAT(o.text, Catch::Contains("t = 1 s, loop 'r': the Jacobian matrix has non-finite entries"));
  CHECK_THAT(o.text, Catch::Contains("2 points, 2 loop analyses"));
  CHECK(data_rows(dir / "out" / "margins.csv") == 2);
  CHECK(fs::exists(dir / "out" / "margins.json"));
}

TEST_CASE("arfds linearize: a repeated signal is refused; a failed rename leaves no temporary file", "[linear][limits][cli]") {
  const auto dir = fresh("arfds_linear_limits_files");
  const auto loop = write(dir / "loop.yaml", kLoop);
  Out o = run("linearize " + loop + " -i c -i c -y c");
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("input signal 'c' is listed twice"));
  o = run("linearize " + loop + " -i c -y c -y c");
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("output signal 'c' is listed twice"));
  fs::create_directories(dir / "out" / "modes.txt" / "sub");  // modes.txt cannot be renamed into place
  o = run("linearize " + loop + " -i c -y c --out " + (dir / "out").string());
  CHECK(o.rc == 3);
  CHECK_THAT(o.text, Catch::Contains("modes.txt: Is a directory"));
  CHECK_FALSE(fs::exists(dir / "out" / "modes.txt.tmp"));
}
