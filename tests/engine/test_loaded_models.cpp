// Loaded models (engine/kernel/loaded_models.hpp): a model loaded again is the diagram built
// before only while every file it was built from reads the same; an edited table, an edited
// or broken subsystem file, a removed file and a path that now resolves elsewhere each make
// the next load build again, and what it builds flies bit for bit as a build with nothing
// kept (ARFDS_CACHE=0).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/input_cache.hpp"
#include "engine/kernel/loaded_models.hpp"
#include "engine/kernel/simulation.hpp"
#include "../common/files.hpp"

using namespace arfds;
namespace fs = std::filesystem;

namespace {

// A copy of models/orbiter in a fresh directory, removed at the end.
struct OrbiterCopy {
  fs::path dir;
  OrbiterCopy() {
    dir = fs::temp_directory_path() / ("arfds_loaded_models_" + std::to_string(::getpid()) + "_" +
                                       std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy(fs::path(ARFDS_SOURCE_DIR) / "models" / "orbiter", dir / "orbiter", fs::copy_options::recursive);
    loaded_models::clear();
  }
  ~OrbiterCopy() {
    loaded_models::clear();
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path model() const { return dir / "orbiter" / "orbiter.yaml"; }
};

using test::read_file;
using test::write_file;

// Sets ARFDS_CACHE for one scope.
struct CacheSwitch {
  std::string old;
  bool had;
  explicit CacheSwitch(const char* v) {
    const char* o = std::getenv("ARFDS_CACHE");
    had = o != nullptr;
    if (o) old = o;
    ::setenv("ARFDS_CACHE", v, 1);
  }
  ~CacheSwitch() { had ? ::setenv("ARFDS_CACHE", old.c_str(), 1) : ::unsetenv("ARFDS_CACHE"); }
};

// 40 s of the entry from the listing's initial state: every signal at every 25th step, as bits.
std::vector<std::uint64_t> fly(const std::shared_ptr<const Diagram>& d) {
  Simulation sim(d);
  sim.options().steps_per_second = 25;
  sim.options().scheme = Scheme::RK2;
  std::vector<std::uint64_t> bits;
  sim.set_observer([&](const Simulation& s) {
    if (s.context().step % 25 != 0) return;
    for (std::uint32_t id = 0; id < d->signals().size(); ++id) {
      const double x = s.signal(id);
      std::uint64_t u;
      std::memcpy(&u, &x, sizeof u);
      bits.push_back(u);
    }
  });
  sim.run_until(40.0);
  return bits;
}

// A build with nothing kept or reused, of the files as they are now.
std::shared_ptr<const Diagram> fresh(const fs::path& model) {
  CacheSwitch off("0");
  return Diagram::load(model);
}

// The CL table with 0.05 added to every value (its last column).
std::string raise_cl(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  bool header = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') {
      if (header) {
        header = false;
      } else {
        const auto comma = line.rfind(',');
        line = line.substr(0, comma + 1) + std::to_string(std::stod(line.substr(comma + 1)) + 0.05);
      }
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("a model loaded again is the one built, and flies bit for bit as a fresh build", "[loaded_models]") {
  OrbiterCopy m;
  CacheSwitch on("1");
  const auto a = Diagram::load(m.model());
  const auto b = Diagram::load(m.model());
  CHECK(a == b);
  CHECK(loaded_models::size() == 1);
  const auto f = fresh(m.model());
  CHECK(f != a);
  CHECK(loaded_models::size() == 1);  // ARFDS_CACHE=0 keeps nothing
  const auto fa = fly(a), ff = fly(f);
  REQUIRE(fa.size() > 1000);
  CHECK(fa == ff);
  // Another spelling of the same file is another key: built again, and the same.
  const auto c = Diagram::load(m.dir / "orbiter" / "data" / ".." / "orbiter.yaml");
  CHECK(c != a);
  CHECK(fly(c) == fa);
}

TEST_CASE("an edited table builds the model again, as a fresh build of the edited files", "[loaded_models]") {
  OrbiterCopy m;
  CacheSwitch on("1");
  const auto before = Diagram::load(m.model());
  const auto flown_before = fly(before);
  const fs::path cl = m.dir / "orbiter" / "data" / "aero" / "CL.csv";
  const std::string original = read_file(cl);
  write_file(cl, raise_cl(original));
  const auto after = Diagram::load(m.model());
  CHECK(after != before);
  const auto flown_after = fly(after);
  CHECK(flown_after != flown_before);  // more lift: a different entry
  CHECK(flown_after == fly(fresh(m.model())));
  CHECK(Diagram::load(m.model()) == after);  // and that one is kept now
  // The same bytes as at first: built again (the first entry was replaced), flown as at first.
  write_file(cl, original);
  const auto again = Diagram::load(m.model());
  CHECK(again != after);
  CHECK(fly(again) == flown_before);
  // A file one byte longer (a trailing comment) is a change too.
  write_file(cl, original + "#\n");
  CHECK(Diagram::load(m.model()) != again);
}

TEST_CASE("a broken or removed file is an error at its place, not the diagram built before", "[loaded_models]") {
  OrbiterCopy m;
  CacheSwitch on("1");
  const auto before = Diagram::load(m.model());
  const fs::path sub = m.dir / "orbiter" / "autopilot" / "b2_elevator.yaml";
  const std::string text = read_file(sub);
  write_file(sub, text + "blocks: [\n");  // unclosed flow sequence on the file's last line + 1
  try {
    Diagram::load(m.model());
    FAIL("the broken subsystem file loaded");
  } catch (const LoadError& e) {
    INFO(e.what());
    CHECK(std::string(e.what()).find("b2_elevator.yaml:") != std::string::npos);
  }
  // A failed load keeps nothing: with the file as it was, the diagram built first is good again.
  write_file(sub, text);
  CHECK(Diagram::load(m.model()) == before);
  fs::remove(m.dir / "orbiter" / "data" / "aero" / "CMQ.csv");
  CHECK_THROWS_AS(Diagram::load(m.model()), LoadError);
}

TEST_CASE("a model path that now resolves elsewhere is built again", "[loaded_models]") {
  OrbiterCopy m;
  CacheSwitch on("1");
  // Two identical trees; the model is loaded through a link to one, then to the other.
  fs::copy(m.dir / "orbiter", m.dir / "other", fs::copy_options::recursive);
  const fs::path link = m.dir / "current";
  fs::create_directory_symlink(m.dir / "orbiter", link);
  const auto a = Diagram::load(link / "orbiter.yaml");
  CHECK(Diagram::load(link / "orbiter.yaml") == a);
  fs::remove(link);
  fs::create_directory_symlink(m.dir / "other", link);
  const auto b = Diagram::load(link / "orbiter.yaml");
  CHECK(b != a);
  CHECK(fly(b) == fly(a));
}

TEST_CASE("at most kMaxModels are kept, and loads from many threads at once agree", "[loaded_models]") {
  OrbiterCopy m;
  CacheSwitch on("1");
  const auto first = Diagram::load(m.model());
  for (std::size_t i = 0; i < loaded_models::kMaxModels; ++i) {
    // orbiter/./orbiter.yaml, orbiter/././orbiter.yaml, ...: another key each
    fs::path p = m.dir / "orbiter";
    for (std::size_t k = 0; k <= i; ++k) p /= ".";
    Diagram::load(p / "orbiter.yaml");
  }
  CHECK(loaded_models::size() == loaded_models::kMaxModels);
  CHECK(Diagram::load(m.model()) != first);  // the least recently used was dropped
  const auto expected = fly(first);
  std::vector<std::shared_ptr<const Diagram>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] { got[t] = Diagram::load(m.model()); });
  for (auto& t : threads) t.join();
  for (const auto& d : got) {
    REQUIRE(d);
    CHECK(d == got[0]);
  }
  CHECK(fly(got[0]) == expected);
}

TEST_CASE("a file the build could not read must still be unreadable for the diagram to be reused", "[loaded_models]") {
  OrbiterCopy m;
  CacheSwitch on("1");
  const auto d = fresh(m.model());
  const fs::path missing = m.dir / "optional.yaml";
  input_cache::ReadLog log;
  {
    std::string text;
    CHECK_FALSE(input_cache::read_whole_file(missing, text, 1024));
    REQUIRE(input_cache::read_whole_file(m.model(), text, kMaxInputFileBytes));
  }
  REQUIRE(log.reads.size() == 2);
  CHECK_FALSE(log.reads[0].ok);
  loaded_models::keep(m.model(), d, log);
  CHECK(loaded_models::find(m.model()) == d);
  write_file(missing, "x: 1\n");  // now it can be read: what the build saw is no longer so
  CHECK(loaded_models::find(m.model()) == nullptr);
}

TEST_CASE("a load inside another's read log hands it every file it was built from, built or reused", "[loaded_models]") {
  OrbiterCopy m;
  CacheSwitch on("1");
  input_cache::ReadLog outer;
  const auto a = Diagram::load(m.model());  // built: its own log's reads go to the outer one
  const std::size_t built = outer.reads.size();
  CHECK(built >= 50);  // the orbiter's YAML files and CSV tables
  CHECK(Diagram::load(m.model()) == a);  // reused: the same files, added again
  CHECK(outer.reads.size() == 2 * built);
  bool saw_table = false;
  for (const auto& r : outer.reads) saw_table = saw_table || r.path.find("CL.csv") != std::string::npos;
  CHECK(saw_table);
}

TEST_CASE("a model whose files pass kMaxKeptBytes is not kept, and the one kept before goes", "[loaded_models]") {
  OrbiterCopy m;
  CacheSwitch on("1");
  const auto d = Diagram::load(m.model());
  REQUIRE(loaded_models::size() == 1);
  input_cache::ReadLog log;
  log.reads.push_back({(m.dir / "big.csv").string(), true, std::string(loaded_models::kMaxKeptBytes + 1, 'x')});
  loaded_models::keep(m.model(), fresh(m.model()), log);
  CHECK(loaded_models::size() == 0);
  CHECK(loaded_models::find(m.model()) == nullptr);
  CHECK(Diagram::load(m.model()) != d);  // built again, and kept again (its files are small)
  CHECK(loaded_models::size() == 1);
}
