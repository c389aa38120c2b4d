// Limits on absurd-but-finite input (docs/hardening.md, "Guarantees"): a sampling period of
// 2^32 steps or more and an integration rate above kMaxStepsPerSecond are RunErrors that
// name the block and the numbers (never a wrapped cast, SIGFPE, or a run that never
// advances); the loader's bounds on the expanded diagram, file types, repeated keys and
// misspelt signal names.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "blocks/table_nd.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/input_file.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;

namespace {
std::string sampled_diagram(const std::string& period) {
  return R"(
parameters:
  DT: {value: )" + period + R"(, unit: s, doc: sampling period}
blocks:
  - {name: clock, type: test_clock}
  - {name: s, type: test_probe, inputs: {u: clock}, rate: {sampled: DT}}
)";
}
}  // namespace

TEST_CASE("a sampling period of 2^32 steps or more is a RunError, not a SIGFPE", "[limits]") {
  // 1e20 s at 10 steps/s is 1e21 steps: the 32-bit cast of the stride once wrapped to 0
  // and the per-step modulo divided by zero (issue 28, finding 1).
  for (const char* period : {"1e20", "429496729.6", "1e300"}) {
    INFO("period " << period);
    auto d = Diagram::load_string(sampled_diagram(period));
    Simulation sim(d);
    sim.options().steps_per_second = 10;
    try {
      sim.start();
      FAIL("no error");
    } catch (const RunError& e) {
      CHECK_THAT(e.what(), Catch::Contains("block 's'") && Catch::Contains("more than the limit of 4294967295 steps"));
    }
  }
}

TEST_CASE("the longest sampling period allowed runs and samples at step 0 only", "[limits]") {
  // 429496729.5 s at 10 steps/s = 4294967295 steps, the largest stride.
  auto d = Diagram::load_string(sampled_diagram("429496729.5"));
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.run_until(1.0);
  CHECK(sim.signal("s.seen") == 0.0);  // the clock at t = 0, held since
}

TEST_CASE("an integration rate above 1e6 steps/s is refused with the number", "[limits]") {
  auto d = Diagram::load_string(sampled_diagram("0.2"));
  for (double rate : {1e300, 1.0000001e6}) {
    Simulation sim(d);
    sim.options().steps_per_second = rate;
    CHECK_THROWS_WITH(sim.start(), Catch::Contains("above the limit of 1e+06"));
  }
  Simulation ok(d);
  ok.options().steps_per_second = 1e6;
  CHECK_NOTHROW(ok.start());
}

// ---- loader limits (issue 28, findings 5, 6, 13) ------------------------------------

namespace {
struct TempDir {
  std::filesystem::path p;
  TempDir() {
    static int n = 0;
    p = std::filesystem::temp_directory_path() /
        ("arfds_limits_" + std::to_string(::getpid()) + "_" + std::to_string(++n));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
  }
  ~TempDir() { std::filesystem::remove_all(p); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(p / name) << text; }
};
}  // namespace

TEST_CASE("an include fan-out is stopped at the subsystem-instance limit", "[limits][loader]") {
  // f0 includes f1 twice, f1 includes f2 twice, ...: 2^31 instances at 31 levels once ran
  // out of memory in `check`. Refused at 4096 instances, quickly.
  TempDir t;
  const int levels = 31;
  for (int i = 0; i < levels; ++i)
    t.write("f" + std::to_string(i) + ".yaml",
            "diagram: f\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\nsubsystems:\n"
            "  - {name: a, file: f" + std::to_string(i + 1) + ".yaml}\n"
            "  - {name: b, file: f" + std::to_string(i + 1) + ".yaml}\n");
  t.write("f" + std::to_string(levels) + ".yaml",
          "diagram: leaf\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\n");
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(Diagram::load(t.p / "f0.yaml"), Catch::Contains("more than 4096 subsystem instances"));
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 30);
  // 10 levels (2047 instances) still load.
  t.write("f10.yaml", "diagram: leaf\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\n");
  auto d = Diagram::load(t.p / "f0.yaml");
  CHECK(d->blocks().size() == 2047);
}

TEST_CASE("a diagram over the block limit or the file-size limit is refused", "[limits][loader]") {
  std::string big = "diagram: big\nblocks:\n";
  for (std::size_t i = 0; i <= kMaxDiagramBlocks; ++i) big += "- {name: c" + std::to_string(i) + ", type: constant}\n";
  // That text is > 2 MiB: the size limit speaks first from a file ...
  TempDir t;
  t.write("big.yaml", big);
  CHECK_THROWS_WITH(Diagram::load(t.p / "big.yaml"), Catch::Contains("bytes; the limit is 2097152"));
  // ... and the block limit from a string.
  CHECK_THROWS_WITH(Diagram::load_string(big), Catch::Contains("more than 100000 blocks"));
}

TEST_CASE("only regular files are read; the message says what the path is", "[limits][loader]") {
  TempDir t;
  REQUIRE(::mkfifo((t.p / "fifo.csv").c_str(), 0600) == 0);
  std::filesystem::create_directories(t.p / "dir.yaml");
  t.write("lk.yaml", "diagram: lk\ninputs: [x]\nblocks:\n  - {name: l, type: lookup, inputs: [x], params: {file: fifo.csv}}\n");
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(Diagram::load(t.p / "lk.yaml"), Catch::Contains("a FIFO (named pipe), not a regular file"));
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 10);
  CHECK_THROWS_WITH(Diagram::load(t.p / "dir.yaml"), Catch::Contains("a directory, not a file"));
  CHECK_THROWS_WITH(Diagram::load("/dev/zero"), Catch::Contains("a character device, not a regular file"));
  CHECK_THROWS_WITH(Diagram::load(t.p / "none.yaml"), Catch::Contains("no such file"));
}

TEST_CASE("a repeated YAML key is refused at the repeat", "[limits][loader]") {
  CHECK_THROWS_WITH(Diagram::load_string("diagram: d\nblocks:\n  - {name: c, type: constant, params: {value: 1, value: 2}}\n",
                                         "dup.yaml"),
                    Catch::Contains("dup.yaml:3:") && Catch::Contains("key 'value' appears twice"));
  CHECK_THROWS_WITH(Diagram::load_string("diagram: d\nblocks: []\ndiagram: e\n", "dup2.yaml"),
                    Catch::Contains("dup2.yaml:3:1") && Catch::Contains("key 'diagram' appears twice"));
}

TEST_CASE("an unknown signal gets did-you-mean suggestions by spelling", "[limits][loader]") {
  CHECK_THROWS_WITH(Diagram::load_string("diagram: d\nblocks:\n  - {name: one, type: constant, params: {value: 1}}\n"
                                         "  - {name: g, type: gain, inputs: {u: onw}, params: {k: 2}}\n"),
                    Catch::Contains("unknown signal 'onw'") && Catch::Contains("did you mean: one"));
}

TEST_CASE("a table with a repeated column name is refused; a long bad field is not echoed whole", "[limits][loader]") {
  TempDir t;
  t.write("dup.csv", "mach,mach,value\n0,0,1\n0,1,2\n1,0,3\n1,1,4\n");
  CHECK_THROWS_WITH(TableND::load_csv((t.p / "dup.csv").string()),
                    Catch::Contains("dup.csv:1") && Catch::Contains("column name 'mach' appears twice"));
  t.write("long.csv", "mach,value\n0,1\n1," + std::string(100000, 'x') + "\n");
  try {
    TableND::load_csv((t.p / "long.csv").string());
    FAIL("no error");
  } catch (const LoadError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Catch::Contains("long.csv:3") && Catch::Contains("of 100000 characters"));
    CHECK(m.size() < 400);
  }
}

TEST_CASE("a t0 too large for the step is refused, not a run whose time never moves", "[limits]") {
  // At t0 = 1e300, t0 + n h == t0: a run to any later time spun for ever (in Python, go()
  // until Ctrl-C). Times must be resolved to h/1024: |t0| up to about h 2^42.
  auto d = Diagram::load_string("blocks:\n  - {name: clock, type: test_clock}\n");
  auto starts = [&](double t0) {
    Simulation sim(d);
    sim.options().steps_per_second = 25;  // h = 0.04 s, h/1024 = 3.9e-5 s
    sim.options().t0_s = t0;
    sim.start();
    for (int i = 0; i < 25; ++i) sim.step();
    return sim.time() - t0;  // 25 steps: 1 s
  };
  CHECK(starts(1e10) == 1.0);      // doubles 1.9e-6 s apart there
  CHECK(starts(-1.7e11) == 1.0);   // 2^-15 = 3.05e-5 s apart
  for (const double t0 : {3e11, -3e11, 1e20, 1e300}) {  // 6.1e-5 s apart and more
    INFO("t0 = " << t0);
    CHECK_THROWS_WITH(starts(t0), Catch::Contains("is too large for steps of 0.04 s"));
  }
}
