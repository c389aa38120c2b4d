// Hostile inputs to the diagram and table loaders (issue 8, docs/hardening.md):
// cycles, deep nesting, huge names and tables, garbage, truncation, empty
// files. Each must end in one LoadError with a location, within a time and
// memory bound, never a crash or a hang. Risky cases run in a forked child
// (test_hostile_isolate.hpp) so a crash fails only that case.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "blocks/table_nd.hpp"
#include "engine/kernel/diagram.hpp"
#include "test_hostile_isolate.hpp"

using arfds::Diagram;
using arfds::LoadError;
using arfds::TableND;
using arfds::hostile::Isolated;
using arfds::hostile::run_isolated;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

// The small stack for the deep-structure cases: AddressSanitizer's frames are
// several times larger, so the sanitizer build gets more (still far below the
// 8 MiB a recursive cycle search needed for 10^5 blocks).
#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t kSmallStack = 1024 * 1024;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr std::size_t kSmallStack = 1024 * 1024;
#else
constexpr std::size_t kSmallStack = 256 * 1024;
#endif
#else
constexpr std::size_t kSmallStack = 256 * 1024;
#endif

struct TempDir {
  fs::path dir;
  TempDir() {
    static int n = 0;
    dir = fs::temp_directory_path() / ("arfds_hostile_" + std::to_string(::getpid()) + "_" + std::to_string(++n));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
};

// A small valid diagram with real block types (the fuzzing seed).
const char* kValid = R"(diagram: seed
parameters:
  K: {value: 2.0, unit: "-", doc: gain}
inputs: [u]
blocks:
  - {name: g, type: gain, inputs: {u: u}, params: {k: K}}
  - {name: s, type: sum, inputs: [g, u], params: {signs: "+-"}}
  - {name: l, type: limiter, inputs: {u: s}, params: {min: -1, max: 1}, rate: step}
  - {name: i, type: integrator, inputs: {u: l}, params: {k: 1, initial: 0}}
outputs:
  y: i.y
)";

// A LoadError message carries "file:line:col: error:" (or "file: error:" for
// whole-file problems).
bool has_location(const std::string& what, const std::string& file) {
  return what.rfind(file + ":", 0) == 0 && what.find("error:") != std::string::npos;
}

std::string ring_of_gains(int n) {
  std::ostringstream y;
  y << "diagram: ring\nblocks:\n";
  for (int i = 0; i < n; ++i)
    y << "  - {name: g" << i << ", type: gain, inputs: {u: g" << (i + 1) % n << "}, params: {k: 1}}\n";
  return y.str();
}

}  // namespace

TEST_CASE("a diagram with parameters loads them (fuzz_diagram finding)", "[hostile][regression]") {
  // fuzz_diagram's first seed: AddressSanitizer stack-use-after-scope in
  // DiagramBuilder::declare_parameters, which held `const YAML::Node& spec =
  // it->second` (a member of the iterator's temporary proxy) across statements.
  // Fixed by copying the node handle; the sanitizer build (run.sh sanitize)
  // reports a regression here.
  const auto d = Diagram::load_string(kValid, "seed.yaml");
  const auto k = d->find_param("K");
  REQUIRE(k);
  CHECK(d->params().all()[*k].default_value == 2.0);
  CHECK(d->params().all()[*k].unit == "-");
}

TEST_CASE("an algebraic loop is refused naming the blocks of the cycle in order", "[hostile][cycle]") {
  try {
    Diagram::load_string(ring_of_gains(3), "ring.yaml");
    FAIL("loaded a diagram with an algebraic loop");
  } catch (const LoadError& e) {
    // g0 reads g1, g1 reads g2, g2 reads g0: data flows g2 -> g1 -> g0 -> g2.
    CHECK(has_location(e.what(), "ring.yaml"));
    CHECK_THAT(e.what(), Contains("algebraic loop: g0 -> g2 -> g1 -> g0") ||
                             Contains("algebraic loop: g1 -> g0 -> g2 -> g1") ||
                             Contains("algebraic loop: g2 -> g1 -> g0 -> g2"));
  }
}

TEST_CASE("a long algebraic loop is refused without exhausting the stack", "[hostile][cycle]") {
  // 10,000 gains in a ring, loaded on a 256 KiB thread stack: a recursive cycle
  // search needs one frame per block (it crashes here; a 10,000-block chain
  // without a loop loads fine on the same stack, see the next case). At 8 MiB
  // (the main thread's default) the recursive search crashes at a few 10^5 blocks.
  const std::string text = ring_of_gains(10000);
  const Isolated r = run_isolated([&] { Diagram::load_string(text, "ring.yaml"); }, 120, kSmallStack);
  INFO(r.describe());
  REQUIRE(r.how == Isolated::How::LoadError);
  CHECK_THAT(r.message, Contains("algebraic loop: "));
}

TEST_CASE("a long chain without a loop loads on a small stack", "[hostile][cycle]") {
  // g0 <- g1 <- ... <- g9999 <- constant: 10,000 blocks in evaluation order.
  std::ostringstream y;
  y << "diagram: chain\nblocks:\n";
  const int n = 10000;
  for (int i = 0; i < n; ++i)
    y << "  - {name: g" << i << ", type: gain, inputs: {u: g" << i + 1 << "}, params: {k: 1}}\n";
  y << "  - {name: g" << n << ", type: constant, params: {value: 1}}\n";
  const std::string text = y.str();
  const Isolated r = run_isolated(
      [&] {
        auto d = Diagram::load_string(text, "chain.yaml");
        if (d->blocks().size() != n + 1u) throw std::runtime_error("wrong block count");
      },
      120, kSmallStack);
  INFO(r.describe());
  CHECK(r.how == Isolated::How::Ok);
}

TEST_CASE("include cycles and over-deep includes are refused", "[hostile][include]") {
  TempDir t;
  SECTION("a file that includes itself") {
    const auto a = t.write("a.yaml", "diagram: a\nsubsystems:\n  - {name: me, file: a.yaml}\n");
    REQUIRE_THROWS_WITH(Diagram::load(a), Contains("a.yaml") && Contains("includes itself"));
  }
  SECTION("a two-file cycle") {
    t.write("b.yaml", "diagram: b\nsubsystems:\n  - {name: c, file: c.yaml}\n");
    t.write("c.yaml", "diagram: c\nsubsystems:\n  - {name: b, file: b.yaml}\n");
    REQUIRE_THROWS_WITH(Diagram::load(t.dir / "b.yaml"), Contains("includes itself"));
  }
  SECTION("a chain of 40 distinct files, deeper than the limit of 32") {
    for (int i = 0; i < 40; ++i)
      t.write("n" + std::to_string(i) + ".yaml",
              "diagram: n" + std::to_string(i) + "\nsubsystems:\n  - {name: s, file: n" +
                  std::to_string(i + 1) + ".yaml}\n");
    t.write("n40.yaml", "diagram: leaf\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\n");
    REQUIRE_THROWS_WITH(Diagram::load(t.dir / "n0.yaml"), Contains("32"));
  }
}

TEST_CASE("YAML nested 100,000 levels deep is refused without a crash", "[hostile][nesting]") {
  const int n = 100000;
  const std::string flow_seq = "diagram: deep\nblocks: " + std::string(n, '[') + std::string(n, ']') + "\n";
  std::string flow_map = "diagram: deep\nblocks: ";
  for (int i = 0; i < n; ++i) flow_map += "{a: ";
  flow_map += "1" + std::string(n, '}') + "\n";
  std::string block_seq = "diagram: deep\nblocks:\n  ";
  for (int i = 0; i < n; ++i) block_seq += "- ";
  block_seq += "x\n";
  for (const std::string* text : std::vector<const std::string*>{&flow_seq, &flow_map, &block_seq}) {
    const Isolated r = run_isolated([&] { Diagram::load_string(*text, "deep.yaml"); }, 60);
    INFO(r.describe());
    REQUIRE(r.how == Isolated::How::LoadError);
    CHECK(has_location(r.message, "deep.yaml"));
    // yaml-cpp's own depth (500 in Debian's 0.7 build), not its message "bad file".
    CHECK_THAT(r.message, Contains("YAML nesting deeper than ") && Contains(" levels") && !Contains("bad file"));
    CHECK(r.seconds < 30);
  }
}

TEST_CASE("an alias inside its own anchor is refused at its line, not followed until the stack runs out",
          "[hostile][nesting]") {
  // yaml-cpp makes each of these a tree with a cycle; `arfds check` on the first crashed.
  for (const char* text : {"diagram: cyc\nblocks: &a [*a]\n", "diagram: cyc\nparameters: &a {x: *a}\nblocks: []\n",
                           "diagram: cyc\nblocks:\n  - &b {name: g, type: gain, inputs: [*b]}\n"}) {
    INFO(text);
    const Isolated r = run_isolated([&] { Diagram::load_string(text, "cyc.yaml"); }, 60);
    INFO(r.describe());
    REQUIRE(r.how == Isolated::How::LoadError);
    CHECK(has_location(r.message, "cyc.yaml"));
    CHECK_THAT(r.message, Contains("alias inside the node its anchor names (a cycle)"));
  }
}

TEST_CASE("a 1 MB block name loads or is refused, in bounded time", "[hostile][names]") {
  const std::string name(1 << 20, 'a');
  const std::string text = "diagram: big\nblocks:\n  - {name: " + name +
                           ", type: constant, params: {value: 1}}\n  - {name: g, type: gain, inputs: {u: " +
                           name + "}, params: {k: 2}}\n";
  const Isolated r = run_isolated(
      [&] {
        auto d = Diagram::load_string(text, "big.yaml");
        // If the name is accepted it must be a working name: found and wired.
        if (!d->find_block(name) || !d->find_signal(name + ".y"))
          throw std::runtime_error("the 1 MB name loaded but cannot be found");
      },
      60);
  INFO(r.describe());
  CHECK((r.how == Isolated::How::Ok || r.how == Isolated::How::LoadError));
  CHECK(r.seconds < 30);
}

TEST_CASE("empty, blank and non-map diagram files give one located error", "[hostile][garbage]") {
  for (const char* text : {"", "   \n\n", "# only a comment\n", "42\n", "[1, 2]\n", "~\n", "diagram\n"}) {
    INFO("input: '" << text << "'");
    try {
      Diagram::load_string(text, "empty.yaml");
      FAIL("loaded");
    } catch (const LoadError& e) {
      CHECK(has_location(e.what(), "empty.yaml"));
    }
  }
  TempDir t;
  const auto f = t.write("empty.yaml", "");
  REQUIRE_THROWS_WITH(Diagram::load(f), StartsWith(f.string()));
}

TEST_CASE("binary garbage never escapes as anything but a LoadError", "[hostile][garbage]") {
  std::mt19937 rng(12345);
  const Isolated r = run_isolated(
      [&] {
        for (int k = 0; k < 300; ++k) {
          std::string s(64 + rng() % 4000, '\0');
          for (auto& c : s) c = static_cast<char>(rng());
          if (k % 3 == 1) s = "diagram: x\nblocks:\n  - {name: " + s + "}\n";  // garbage inside valid YAML
          try {
            Diagram::load_string(s, "garbage.yaml");
          } catch (const LoadError&) {
          }
        }
      },
      120);
  INFO(r.describe());
  CHECK(r.how == Isolated::How::Ok);
}

TEST_CASE("every truncation of a valid diagram loads or gives a LoadError", "[hostile][truncated]") {
  const std::string full = kValid;
  REQUIRE_NOTHROW(Diagram::load_string(full, "seed.yaml"));
  const Isolated r = run_isolated(
      [&] {
        for (std::size_t n = 0; n < full.size(); ++n) {
          try {
            Diagram::load_string(full.substr(0, n), "seed.yaml");
          } catch (const LoadError& e) {
            if (!has_location(e.what(), "seed.yaml")) throw std::runtime_error(std::string("no location: ") + e.what());
          }
        }
      },
      120);
  INFO(r.describe());
  CHECK(r.how == Isolated::How::Ok);
}

TEST_CASE("hostile table files: empty, garbage, truncated", "[hostile][table]") {
  TempDir t;
  auto refused_with_location = [&](const std::string& text) {
    const auto f = t.write("t.csv", text);
    try {
      TableND::load_csv(f.string());
      return false;
    } catch (const LoadError& e) {
      return std::string(e.what()).rfind(f.string() + ":", 0) == 0;
    }
  };
  CHECK(refused_with_location(""));
  CHECK(refused_with_location("# name: CL\n# units: -\n"));
  CHECK(refused_with_location("mach,alpha_deg,value\n"));  // header only: no data rows
  CHECK(refused_with_location(std::string("mach,value\n1,\0" "2\n", 14)));  // NUL inside a number
  CHECK(refused_with_location("mach,value\n1,nan\n2,3\n"));
  CHECK(refused_with_location("mach,value\n1,1e999\n"));
  std::mt19937 rng(7);
  for (int k = 0; k < 100; ++k) {
    std::string s(1 + rng() % 2000, '\0');
    for (auto& c : s) c = static_cast<char>(rng());
    CHECK(refused_with_location(s));
  }
  // Truncations of a complete 2x2 grid: every proper prefix that ends inside
  // the data is refused (incomplete grid or a cut number), or loads a grid
  // whose every row is complete.
  const std::string full = "# name: CL\nmach,alpha_deg,value\n1.1,-10,-0.64225\n1.1,-5,-0.35685\n1.2,-10,-0.61158\n1.2,-5,-0.33449\n";
  for (std::size_t n = 0; n < full.size(); ++n) {
    const auto f = t.write("t.csv", full.substr(0, n));
    try {
      const TableND tab = TableND::load_csv(f.string());
      // Accepted prefixes are whole grids: 1 row, or the first 2 rows (1 x 2), or a
      // cut that left a shorter but valid last number (-0.3 of -0.35685).
      CHECK((tab.values().size() == 1 || tab.values().size() == 2 || tab.values().size() == 4));
    } catch (const LoadError& e) {
      CHECK(std::string(e.what()).rfind(f.string() + ":", 0) == 0);
    }
  }
}

TEST_CASE("a 10^6-row table loads in bounded time and memory", "[hostile][table][large]") {
  TempDir t;
  const int n = 1000000;
  {
    std::ofstream o(t.dir / "big.csv");
    o << "x,value\n";
    for (int i = 0; i < n; ++i) o << i << "," << 2 * i << "\n";
  }
  const auto size = fs::file_size(t.dir / "big.csv");
  const Isolated r = run_isolated(
      [&] {
        const TableND tab = TableND::load_csv((t.dir / "big.csv").string());
        const double x = 123456.5;
        if (tab.values().size() != static_cast<std::size_t>(n) || tab.eval(&x) != 246913.0)
          throw std::runtime_error("wrong table");
      },
      120);
  INFO(r.describe() << " file " << size << " bytes");
  REQUIRE(r.how == Isolated::How::Ok);
  // The table itself is 16 bytes a row (breakpoint + value); the loader may use
  // a few times that while parsing, not hundreds of bytes a row.
  CHECK(r.max_rss_kb * 1024.0 < 400.0 * n + 200e6);
  CHECK(r.seconds < 60);
}
