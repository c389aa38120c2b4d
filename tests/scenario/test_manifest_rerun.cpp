// A run's manifest is enough to reproduce it: every parameter and run option read back
// from manifest.json and fed to a fresh run gives a bit-identical record.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/kernel/diagram.hpp"
#include "json_read.hpp"
#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;

TEST_CASE("manifest round trip: a rerun from the manifest alone is bit-identical", "[recorder][manifest]") {
  Workspace w;
  const std::string model = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml";
  const std::string rec = R"(r:record{signals = {"h_ft", "V_fps", "body.alpha_deg", "body.phi_deg", "body.beta_deg",
                               "autopilot.dela_deg", "rcs.FUELUSE"}, every = 1})";
  const auto first = w.run("first.lua", "local m = arfds.load('" + model + R"(')
local r = m:run{name = "orig", steps_per_second = 50, scheme = "RK4",
                params = {GCNB = 1.3, YOFF = 0.5, PHIDGIC = -20, CONTROL_SAMPLED = 1}}
)" + rec + R"(
return r:go(120)
)");
  REQUIRE(first.exit_code == 0);
  const auto dir = first.out_dir / "orig";
  const auto manifest = test_json::parse(slurp(dir / "manifest.json"));

  // Build the rerun from the manifest only: options and every parameter value.
  const auto& opt = manifest["options"];
  std::ostringstream lua;
  lua.precision(17);
  lua << "local m = arfds.load('" << model << "')\n"
      << "local r = m:run{name = \"again\", steps_per_second = " << opt["steps_per_second"].num
      << ", scheme = \"" << opt["scheme"].str << "\", t0 = " << opt["t0_s"].num << ", params = {\n";
  int n = 0;
  for (const auto& p : manifest["parameters"].arr) {
    lua << "  [\"" << p["name"].str << "\"] = " << p["value"].num << ",\n";
    ++n;
  }
  lua << "}}\n" << rec << "\nreturn r:go(" << opt["t_max_s"].num << ")\n";
  // every run parameter of the model is in the manifest
  CHECK(static_cast<std::size_t>(n) == Diagram::load(model)->params().size());
  Workspace w2;
  const auto again = w2.run("again.lua", lua.str());
  REQUIRE(again.exit_code == 0);
  const std::string a = slurp(dir / "record.csv"), b = slurp(again.out_dir / "again" / "record.csv");
  REQUIRE(a.size() > 1000);
  CHECK(a == b);
  CHECK(slurp(dir / "events.jsonl").size() > 0);
}

TEST_CASE("the manifest gives the pass plan, and the nominal's tapes all ran compiled", "[recorder][manifest]") {
  // The reference: the tapes and operations the build's generator wrote into the file built
  // into the program (cmake/codegen.cmake; its table of CompiledTape entries, one line
  // each: {.ops = kOpsN, .n_ops = ops, .fn = tapeN}).
  std::ifstream gen(ARFDS_ORBITER_TAPES_CPP);
  REQUIRE(gen.good());
  int tapes = 0, ops = 0;
  for (std::string line; std::getline(gen, line);) {
    int k = 0, n = 0;
    if (std::sscanf(line.c_str(), " {.ops = kOps%d, .n_ops = %d, .fn = tape", &k, &n) == 2) {
      ++tapes;
      ops += n;
    }
  }
  REQUIRE(tapes > 0);
  const std::string model = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml";
  Workspace w;
  const auto run = w.run("plan.lua", "local m = arfds.load('" + model + R"(')
local a = m:run{name = "defaults"}
a:go(4)
local b = m:run{name = "changed", params = {CONTROL_SAMPLED = 1}}
return b:go(4)
)");
  REQUIRE(run.exit_code == 0);
  const auto defaults = test_json::parse(slurp(run.out_dir / "defaults" / "manifest.json"))["plan"];
  CHECK(defaults["tapes"].num == tapes);
  CHECK(defaults["tape_ops"].num == ops);
  CHECK(defaults["compiled_tapes"].num == tapes);
  CHECK(defaults["major"].num > 0);
  // Control laws held at 25 Hz (CONTROL_SAMPLED = 1): their blocks leave the minor pass, so
  // some tapes hold other operations than the file's and run interpreted; the rest are
  // unchanged and stay compiled (6 of 8 on the orbiter's plan, 2026-12-23).
  const auto changed = test_json::parse(slurp(run.out_dir / "changed" / "manifest.json"))["plan"];
  CHECK(changed["minor"].num < defaults["minor"].num);
  CHECK(changed["compiled_tapes"].num > 0);
  CHECK(changed["compiled_tapes"].num < changed["tapes"].num);
}
