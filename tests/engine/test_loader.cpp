// The YAML loader: namespaced subsystems, parameter references, and one clear
// message with file:line:column and the block path for every kind of mistake.
#include <catch2/catch.hpp>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/registry.hpp"
#include "engine/kernel/simulation.hpp"

using namespace arfds;
using Catch::Contains;

namespace {

std::string load_error(const std::string& yaml) {
  try {
    Diagram::load_string(yaml, "test.yaml");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

struct TempDir {
  std::filesystem::path p;
  TempDir() {
    p = std::filesystem::temp_directory_path() / ("arfds_loader_" + std::to_string(::getpid()) + "_" +
                                                  std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::create_directories(p);
  }
  ~TempDir() { std::filesystem::remove_all(p); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(p / name) << text;
    return p / name;
  }
};

// A block whose value comes from BlockSetup::shared under the key `key`; counts how
// often the value is made, per key. `fail: yes` makes the making fail.
std::map<std::string, int>& makes() {
  static std::map<std::string, int> m;
  return m;
}
class SharedValue final : public Block {
 public:
  explicit SharedValue(BlockSetup& s) : y_(s.output("y")) {
    const std::string key = s.text("key");
    const bool fail = s.text("fail") == "yes";
    value_ = *s.shared<double>(key, [&] {
      ++makes()[key];
      if (fail) s.fail("cannot make '" + key + "'");
      return 2.5;
    });
  }
  void output(Context& c) const override { out(c, y_, value_); }

 private:
  std::uint32_t y_;
  double value_ = 0.0;
};
ARFDS_REGISTER_BLOCK(SharedValue, "test_shared_value", "y = a value made once per load per key",
                     (std::vector<ParamDoc>{pd::text("key", "sharing key"), pd::text("fail", "yes: make() throws", "no")}), {},
                     {"y"})

}  // namespace

TEST_CASE("every loader mistake names file:line:column and the block", "[loader]") {
  SECTION("YAML syntax") {
    CHECK_THAT(load_error("blocks: [ {name: a, type: test_clock"), Contains("test.yaml:1:") && Contains("YAML syntax"));
  }
  SECTION("unknown block type") {
    const auto m = load_error("blocks:\n  - {name: a, type: no_such_block}\n");
    CHECK_THAT(m, Contains("test.yaml:2:") && Contains("block 'a'") && Contains("unknown block type 'no_such_block'"));
  }
  SECTION("unknown parameter") {
    const auto m = load_error("blocks:\n  - {name: g, type: test_gain, inputs: {u: c}, params: {kk: 2}}\n  - {name: c, type: test_clock}\n");
    CHECK_THAT(m, Contains("test.yaml:2:") && Contains("block 'g'") && Contains("unknown parameter 'kk'") && Contains("did you mean 'k'") && Contains("parameters: k"));
  }
  SECTION("missing parameter") {
    // test_ode's `problem` has a default; a required param is exercised with a parameter list value.
    const auto m = load_error("blocks:\n  - {name: o, type: test_ode, params: {lambda: [1, 2]}}\n");
    CHECK_THAT(m, Contains("test.yaml:2:") && Contains("block 'o'") && Contains("lambda") && Contains("must be a number"));
  }
  SECTION("a parameter naming an undeclared run parameter") {
    const auto m = load_error("blocks:\n  - {name: o, type: test_ode, params: {lambda: GCNB}}\n");
    CHECK_THAT(m, Contains("block 'o'") && Contains("'GCNB' is neither a number nor a declared run parameter"));
  }
  SECTION("input connected to nothing") {
    const auto m = load_error("blocks:\n  - {name: g, type: test_gain}\n");
    CHECK_THAT(m, Contains("test.yaml:2:") && Contains("block 'g'") && Contains("input 'u' is connected to nothing"));
  }
  SECTION("input connected to an unknown signal, with suggestions") {
    const auto m = load_error("blocks:\n  - {name: clock, type: test_clock}\n  - {name: g, type: test_gain, inputs: {u: clock.z}}\n");
    CHECK_THAT(m, Contains("test.yaml:3:") && Contains("unknown signal 'clock.z'") && Contains("clock.y"));
  }
  SECTION("unknown input port") {
    const auto m = load_error("blocks:\n  - {name: c, type: test_clock}\n  - {name: g, type: test_gain, inputs: {u: c, v: c}}\n");
    CHECK_THAT(m, Contains("unknown input port 'v'"));
  }
  SECTION("duplicate name") {
    const auto m = load_error("blocks:\n  - {name: c, type: test_clock}\n  - {name: c, type: test_clock}\n");
    CHECK_THAT(m, Contains("test.yaml:3:") && Contains("duplicate name 'c'"));
  }
  SECTION("wrong signal type") {
    const auto m = load_error("blocks:\n  - {name: c, type: test_clock}\n  - {name: s, type: test_bool_sink, inputs: {u: c}}\n");
    CHECK_THAT(m, Contains("block 's'") && Contains("wants a boolean signal") && Contains("is real"));
  }
  SECTION("wrong unit on a connection") {
    const auto m = load_error("blocks:\n  - {name: d, type: test_deg_source}\n  - {name: r, type: test_rad_sink, inputs: {angle_rad: d}}\n");
    CHECK_THAT(m, Contains("test.yaml:3:") && Contains("block 'r'") && Contains("wants a signal in rad but 'd.y' is in deg"));
    // the same unit connects
    CHECK_NOTHROW(Diagram::load_string("blocks:\n  - {name: d, type: test_rad_sink, inputs: {angle_rad: r}}\n  - {name: r, type: test_rad_sink, inputs: {angle_rad: x}}\n  - {name: x, type: test_ode, params: {problem: 1}}\n"));
  }
  SECTION("units: labels a generic block's output, and is checked like a declared unit") {
    // A gain passes degrees through: labelled, its output is in deg, and a radian input
    // fed from it is refused at the line of the connection.
    auto d = Diagram::load_string("blocks:\n  - {name: c, type: test_clock}\n  - {name: g, type: gain, inputs: {u: c}, params: {k: 2}, units: {y: deg}}\n");
    CHECK(d->signals()[*d->find_signal("g.y")].unit == "deg");
    CHECK(d->signals()[*d->find_signal("c.y")].unit.empty());
    const auto m = load_error("blocks:\n  - {name: c, type: test_clock}\n  - {name: g, type: gain, inputs: {u: c}, params: {k: 2}, units: {y: deg}}\n  - {name: r, type: test_rad_sink, inputs: {angle_rad: g}}\n");
    CHECK_THAT(m, Contains("test.yaml:4:") && Contains("wants a signal in rad but 'g.y' is in deg"));
    // A port the block does not have, a unit that contradicts the block's own, no unit.
    CHECK_THAT(load_error("blocks:\n  - {name: c, type: test_clock}\n  - {name: g, type: gain, inputs: {u: c}, params: {k: 2}, units: {z: deg}}\n"),
               Contains("test.yaml:3:") && Contains("block 'g'") && Contains("no output 'z' (outputs: y)"));
    CHECK_THAT(load_error("blocks:\n  - {name: d, type: test_deg_source, units: {y: rad}}\n"),
               Contains("test.yaml:2:") && Contains("output 'y' is in deg, not rad"));
    CHECK_THAT(load_error("blocks:\n  - {name: c, type: test_clock, units: [deg]}\n"),
               Contains("test.yaml:2:") && Contains("'units' must be a map"));
    CHECK_THAT(load_error("blocks:\n  - {name: c, type: test_clock, units: {y: ''}}\n"),
               Contains("test.yaml:2:") && Contains("needs a unit name"));
  }
  SECTION("wrong unit on a parameter") {
    const auto m = load_error("blocks:\n  - {name: o, type: test_ode, params: {lambda: {value: 2, unit: Hz}}}\n");
    CHECK_THAT(m, Contains("test.yaml:2:") && Contains("block 'o'") && Contains("given in Hz but the block takes 1/s"));
    CHECK_NOTHROW(Diagram::load_string("blocks:\n  - {name: o, type: test_ode, params: {lambda: {value: 2, unit: 1/s}}}\n"));
  }
  SECTION("run parameter in another unit than the block takes") {
    // test_ode's lambda is in 1/s: a run parameter declared in s is a mistake, reported at
    // the reference; one in 1/s, or a dimensionless one ("-"), is accepted.
    const auto m = load_error("parameters:\n  TAU: {value: 2, unit: s}\nblocks:\n"
                              "  - {name: o, type: test_ode, params: {lambda: TAU}}\n");
    CHECK_THAT(m, Contains("test.yaml:4:") && Contains("block 'o'") &&
                      Contains("run parameter 'TAU' is in s but the block takes 1/s"));
    CHECK_NOTHROW(Diagram::load_string("parameters:\n  RATE: {value: 2, unit: 1/s}\nblocks:\n"
                                       "  - {name: o, type: test_ode, params: {lambda: RATE}}\n"));
    CHECK_NOTHROW(Diagram::load_string("parameters:\n  K: {value: 2, unit: '-'}\nblocks:\n"
                                       "  - {name: o, type: test_ode, params: {lambda: K}}\n"));
    // A unit-agnostic block parameter (a gain's k is "-") takes a parameter in any unit.
    CHECK_NOTHROW(Diagram::load_string("parameters:\n  RATE_deg_s: {value: 20, unit: deg/s}\nblocks:\n"
                                       "  - {name: c, type: constant, params: {value: 1}}\n"
                                       "  - {name: g, type: gain, inputs: {u: c}, params: {k: RATE_deg_s}}\n"));
  }
  SECTION("unknown key") {
    CHECK_THAT(load_error("blocs: []\n"), Contains("test.yaml:1:1") && Contains("unknown key 'blocs'"));
  }
  SECTION("parameter without a unit") {
    CHECK_THAT(load_error("parameters:\n  K: {value: 1}\n"), Contains("test.yaml:2:") && Contains("needs a 'unit'"));
  }
  SECTION("bad rate") {
    CHECK_THAT(load_error("blocks:\n  - {name: c, type: test_clock, rate: sometimes}\n"), Contains("unknown rate 'sometimes'"));
  }
}

TEST_CASE("algebraic loops are refused, naming the blocks in the cycle", "[loader]") {
  const auto m = load_error(R"(
blocks:
  - {name: a, type: test_gain, inputs: {u: c}}
  - {name: b, type: test_gain, inputs: {u: a}}
  - {name: c, type: test_gain, inputs: {u: b}}
)");
  CHECK_THAT(m, Contains("algebraic loop") && Contains("a -> b -> c -> a"));
  // A block without direct feedthrough (an integrator) breaks the loop.
  CHECK_NOTHROW(Diagram::load_string(R"(
blocks:
  - {name: a, type: test_gain, inputs: {u: i}, params: {k: -1}}
  - {name: i, type: test_ode, inputs: {u: a}, params: {problem: 2, x0: 1}}
)"));
}

TEST_CASE("blocks are sorted by data dependency whatever their order in the file", "[loader]") {
  auto d = Diagram::load_string(R"(
blocks:
  - {name: g2, type: test_gain, inputs: {u: g1}, params: {k: 3}}
  - {name: g1, type: test_gain, inputs: {u: clock}, params: {k: 2}}
  - {name: clock, type: test_clock}
)");
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.run_until(1.0);
  CHECK(sim.signal("g2") == Approx(6.0));
  CHECK(d->blocks().front()->path() == "clock");
}

TEST_CASE("subsystems: namespaced signals, bound inputs, exports, shared run parameters", "[loader]") {
  TempDir t;
  t.write("inner.yaml", R"(
diagram: inner
parameters:
  GAIN_K: {value: 2.0, unit: "-", doc: a shared gain}
inputs: [u]
blocks:
  - {name: k, type: test_gain, inputs: {u: u}, params: {k: GAIN_K}}
outputs:
  out: k.y
)");
  const auto top = t.write("top.yaml", R"(
diagram: top
blocks:
  - {name: clock, type: test_clock}
  - {name: after, type: test_gain, inputs: {u: ap.out}, params: {k: 10}}
subsystems:
  - {name: ap, file: inner.yaml, inputs: {u: clock}}
)");
  auto d = Diagram::load(top);
  REQUIRE(d->find_signal("ap.k.y"));
  REQUIRE(d->find_signal("ap.out"));
  CHECK(*d->find_signal("ap.out") == *d->find_signal("ap.k.y"));
  Simulation sim(d);
  sim.set_param("GAIN_K", 4.0);
  sim.options().steps_per_second = 10;
  sim.run_until(0.5);
  CHECK(sim.signal("after") == Approx(0.5 * 4 * 10));
  // The literal gain is a run parameter too, named by block path.
  CHECK(d->find_param("after.k"));

  SECTION("an error inside an included file names that file") {
    t.write("bad.yaml", "inputs: [u]\nblocks:\n  - {name: k, type: test_gain, inputs: {u: nothere}}\n");
    const auto top2 = t.write("top2.yaml", "subsystems:\n  - {name: s, file: bad.yaml, inputs: {u: c}}\nblocks:\n  - {name: c, type: test_clock}\n");
    try {
      Diagram::load(top2);
      FAIL("no error");
    } catch (const LoadError& e) {
      CHECK_THAT(e.what(), Contains("bad.yaml:3:") && Contains("block 's.k'") && Contains("unknown signal 'nothere'"));
    }
  }
  SECTION("an unbound subsystem input is an error") {
    const auto top3 = t.write("top3.yaml", "subsystems:\n  - {name: s, file: inner.yaml}\n");
    CHECK_THROWS_WITH(Diagram::load(top3), Contains("top3.yaml:2:") && Contains("input 'u' is connected to nothing"));
  }
  SECTION("a file that includes itself is an error, not a hang") {
    const auto loop = t.write("loop.yaml", "subsystems:\n  - {name: s, file: loop.yaml}\n");
    CHECK_THROWS_WITH(Diagram::load(loop), Contains("includes itself"));
  }
  SECTION("a missing file") {
    CHECK_THROWS_WITH(Diagram::load(t.p / "nope.yaml"), Contains("nope.yaml") && Contains("no such file"));
  }
}

TEST_CASE("run parameters can come from sections of a data file", "[loader]") {
  TempDir t;
  t.write("vehicle.yaml", "mass:\n  WEIGHT: {value: 182986.0, unit: lb}\nother:\n  X: {value: 1, unit: ft}\n");
  const auto top = t.write("top.yaml", R"(
parameters_from:
  - {file: vehicle.yaml, sections: [mass]}
blocks:
  - {name: c, type: test_clock}
  - {name: g, type: test_gain, inputs: {u: c}, params: {k: WEIGHT}}
)");
  auto d = Diagram::load(top);
  REQUIRE(d->find_param("WEIGHT"));
  CHECK(d->params().info(*d->find_param("WEIGHT")).default_value == 182986.0);
  CHECK(d->params().info(*d->find_param("WEIGHT")).unit == "lb");
  CHECK_FALSE(d->find_param("X"));
  const auto bad = t.write("bad.yaml", "parameters_from:\n  - {file: vehicle.yaml, sections: [nosuch]}\n");
  CHECK_THROWS_WITH(Diagram::load(bad), Contains("bad.yaml:2:") && Contains("no section 'nosuch'"));
}

TEST_CASE("a subsystem input may be bound to the export of a subsystem listed later", "[loader]") {
  TempDir t;
  t.write("k.yaml", "inputs: [u]\nblocks:\n  - {name: k, type: test_gain, inputs: {u: u}, params: {k: 2}}\noutputs:\n  out: k.y\n");
  const auto top = t.write("top.yaml", R"(
blocks:
  - {name: c, type: test_clock}
subsystems:
  - {name: first, file: k.yaml, inputs: {u: second.out}}
  - {name: second, file: k.yaml, inputs: {u: c}}
)");
  auto d = Diagram::load(top);
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.run_until(1.0);
  CHECK(sim.signal("first.out") == Approx(4.0));
}

TEST_CASE("'*' connects every unnamed port to the same-named output of a block", "[loader]") {
  auto d = Diagram::load_string(R"(
blocks:
  - {name: src, type: test_u_source}
  - {name: g, type: test_gain, inputs: {"*": src}, params: {k: 2}}
)");
  Simulation sim(d);
  sim.options().steps_per_second = 10;
  sim.run_until(1.0);
  CHECK(sim.signal("g") == Approx(6.0));  // g.u <- src.u = 3 t
  // test_clock has no output `u`, so the wildcard leaves u unconnected.
  CHECK_THROWS_WITH(Diagram::load_string(R"(
blocks:
  - {name: c, type: test_clock}
  - {name: g, type: test_gain, inputs: {"*": c}}
)"), Contains("input 'u' is connected to nothing"));
}

TEST_CASE("check lists every block-level problem, not just the first", "[loader]") {
  TempDir t;
  const auto f = t.write("many.yaml", R"(
blocks:
  - {name: c, type: test_clock}
  - {name: a, type: no_such_type}
  - {name: b, type: test_gain, inputs: {u: c}, params: {kk: 1}}
  - {name: d, type: test_gain, inputs: {u: a}}
  - {name: e, type: test_gain, inputs: {u: nowhere}}
  - {name: g, type: test_gain, inputs: {u: c}, units: {z: deg}}
)");
  try {
    Diagram::check(f);
    FAIL("no error");
  } catch (const LoadErrors& e) {
    // a (unknown type), b (unknown parameter), e (unknown signal), g (a units: label for
    // an output it does not have); d's input names the failed block a, which is a's
    // problem, not another one.
    REQUIRE(e.all().size() == 4);
    CHECK_THAT(e.all()[0].what(), Contains("many.yaml:4:") && Contains("unknown block type"));
    CHECK_THAT(e.all()[1].what(), Contains("many.yaml:5:") && Contains("unknown parameter 'kk'"));
    CHECK_THAT(e.all()[2].what(), Contains("many.yaml:7:") && Contains("unknown signal 'nowhere'"));
    CHECK_THAT(e.all()[3].what(), Contains("many.yaml:8:") && Contains("no output 'z'"));
  }
  // load() still stops at the first.
  CHECK_THROWS_WITH(Diagram::load(f), Contains("unknown block type") && !Contains("kk"));
}

TEST_CASE("data shared between blocks is made once per load, and a failure is each block's", "[loader]") {
  // The builder walks every file twice (discovery, build) and constructs every block each
  // time: three blocks on two keys would make the value six times without the share.
  TempDir t;
  makes().clear();
  const auto f = t.write("shared.yaml", R"(
blocks:
  - {name: a1, type: test_shared_value, params: {key: a}}
  - {name: a2, type: test_shared_value, params: {key: a}}
  - {name: b1, type: test_shared_value, params: {key: b}}
)");
  auto d = Diagram::load(f);
  CHECK(makes()["a"] == 1);
  CHECK(makes()["b"] == 1);
  Simulation sim(d);
  sim.evaluate();
  CHECK(sim.signal(*d->find_signal("a2.y")) == 2.5);
  // Per load: a second build makes them again (a data file may have changed between). A
  // second load of unchanged files reuses the diagram (engine/kernel/loaded_models.hpp), so
  // the second build here is one with nothing kept.
  CHECK(Diagram::load(f) == d);
  CHECK(makes()["a"] == 1);
  const char* was = std::getenv("ARFDS_CACHE");
  const std::string saved = was ? was : "";
  ::setenv("ARFDS_CACHE", "0", 1);
  const auto again = Diagram::load(f);
  was ? ::setenv("ARFDS_CACHE", saved.c_str(), 1) : ::unsetenv("ARFDS_CACHE");
  CHECK(again != d);
  CHECK(makes()["a"] == 2);

  // A failed make keeps nothing: the next block asks again, and each reports it.
  const auto g = t.write("failing.yaml", R"(
blocks:
  - {name: c1, type: test_shared_value, params: {key: c, fail: "yes"}}
  - {name: c2, type: test_shared_value, params: {key: c, fail: "yes"}}
)");
  try {
    Diagram::check(g);
    FAIL("no error");
  } catch (const LoadErrors& e) {
    REQUIRE(e.all().size() == 2);
    CHECK_THAT(e.all()[0].what(), Contains("failing.yaml:3:") && Contains("c1") && Contains("cannot make 'c'"));
    CHECK_THAT(e.all()[1].what(), Contains("failing.yaml:4:") && Contains("c2"));
  }
  CHECK(makes()["c"] >= 2);
}
