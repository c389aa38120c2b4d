// The input cache (engine/kernel/input_cache.hpp): a cached YAML tree is the tree yaml-cpp parses,
// mark for mark; an entry is used only for the exact bytes it was made from; a damaged,
// foreign or stale entry is ignored and rewritten; and the orbiter flies bit for bit the
// same with the cache off, cold, warm and damaged.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "blocks/table_nd.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/input_cache.hpp"
#include "engine/kernel/loaded_models.hpp"
#include "engine/kernel/simulation.hpp"
#include "../common/files.hpp"
#include "engine/kernel/yaml_cache.hpp"

using namespace arfds;
namespace fs = std::filesystem;

namespace {

// Points the cache at a fresh directory (or turns it off) for one test, then restores.
struct CacheEnv {
  fs::path dir;
  std::string old_dir, old_on;
  bool had_dir, had_on;
  explicit CacheEnv(bool on = true) {
    const char* d = std::getenv("ARFDS_CACHE_DIR");
    const char* o = std::getenv("ARFDS_CACHE");
    had_dir = d != nullptr;
    had_on = o != nullptr;
    if (d) old_dir = d;
    if (o) old_on = o;
    dir = fs::temp_directory_path() /
          ("arfds_cache_test_" + std::to_string(::getpid()) + "_" + std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::remove_all(dir);
    ::setenv("ARFDS_CACHE_DIR", dir.c_str(), 1);
    ::setenv("ARFDS_CACHE", on ? "1" : "0", 1);
  }
  ~CacheEnv() {
    std::error_code ec;
    fs::remove_all(dir, ec);
    had_dir ? ::setenv("ARFDS_CACHE_DIR", old_dir.c_str(), 1) : ::unsetenv("ARFDS_CACHE_DIR");
    had_on ? ::setenv("ARFDS_CACHE", old_on.c_str(), 1) : ::unsetenv("ARFDS_CACHE");
  }
  std::vector<fs::path> entries() const {
    std::vector<fs::path> v;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) v.push_back(it->path());
    return v;
  }
};

using test::read_file;
using test::write_file;

// Everything YAML::Load puts in a node: type, tag, style, scalar, mark, children in order.
void require_same_tree(const YAML::Node& a, const YamlNode& b, const std::string& where) {
  INFO(where << " at line " << a.Mark().line + 1 << " column " << a.Mark().column + 1);
  REQUIRE(a.Type() == b.Type());
  REQUIRE(a.Tag() == b.Tag());
  REQUIRE(a.Style() == b.Style());
  REQUIRE(a.Mark().pos == b.Mark().pos);
  REQUIRE(a.Mark().line == b.Mark().line);
  REQUIRE(a.Mark().column == b.Mark().column);
  if (a.IsScalar()) REQUIRE(a.Scalar() == b.Scalar());
  if (a.IsSequence() || a.IsMap()) {
    REQUIRE(a.size() == b.size());
    auto i = a.begin();
    auto j = b.begin();
    for (; i != a.end(); ++i, ++j) {
      if (a.IsSequence()) {
        require_same_tree(*i, *j, where);
      } else {
        require_same_tree(i->first, j->first, where);
        require_same_tree(i->second, j->second, where);
      }
    }
  }
}

// The orbiter flown to the interface (as bench_nominal flies it): every signal at every
// 25th step, as bits.
std::vector<std::uint64_t> fly_orbiter() {
  loaded_models::clear();  // each flight loads through the input cache, not the diagram kept
  auto d = Diagram::load(std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml");
  Simulation sim(d);
  sim.options().steps_per_second = 25;
  sim.options().scheme = Scheme::RK2;
  sim.start();
  const auto h = *d->find_signal("h_ft"), v = *d->find_signal("V_fps");
  std::vector<std::uint64_t> bits;
  for (;;) {
    sim.evaluate();
    if (sim.context().step % 25 == 0)
      for (std::uint32_t id = 0; id < d->signals().size(); ++id) {
        const double x = sim.signal(id);
        std::uint64_t u;
        std::memcpy(&u, &x, sizeof u);
        bits.push_back(u);
      }
    if ((sim.signal(h) < 70000 && sim.signal(v) < 1500) || sim.signal(h) <= 0) break;
    sim.step();
  }
  return bits;
}

}  // namespace

TEST_CASE("a cached YAML tree is yaml-cpp's tree, mark for mark, for every model file", "[input_cache]") {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(ARFDS_SOURCE_DIR) / "models")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string text = read_file(e.path());
    const YAML::Node parsed = YAML::Load(text);
    require_same_tree(parsed, parse_yaml(text), e.path().string() + " (parsed)");
    const auto back = decode_yaml_doc(encode_yaml_doc(parse_yaml(text)));
    REQUIRE(back);
    require_same_tree(parsed, *back, e.path().string() + " (from the cache)");
    ++files;
  }
  CHECK(files >= 16);
}

TEST_CASE("tags, styles, nulls, quoting, aliases and empty documents survive the cache", "[input_cache]") {
  const std::string text =
      "a: !custom 1\nb: [1, 'two', \"three\"]\nc: {x: ~, y: }\nd:\n  - null\n  - !!str 5\n"
      "e: |\n  block\n  text\nk: 1\nk: 2\n";  // a duplicate key is kept as yaml-cpp keeps it
  const YAML::Node parsed = YAML::Load(text);
  require_same_tree(parsed, *decode_yaml_doc(encode_yaml_doc(parse_yaml(text))), "inline");

  const auto empty = decode_yaml_doc(encode_yaml_doc(parse_yaml("")));
  REQUIRE(empty);
  CHECK(empty->IsDefined() == YAML::Load("").IsDefined());
  CHECK(empty->Type() == YAML::Load("").Type());

  // An alias is the node it names, as in yaml-cpp, from the parser and from the cache.
  CacheEnv env;
  const std::string aliases = "a: &x [1, 2]\nb: *x\n";
  for (const char* pass : {"cold", "warm"}) {
    INFO(pass);
    const YamlNode n = load_yaml_cached(aliases);
    CHECK(n["b"].is(n["a"]));
    CHECK(n["b"][1].as<double>() == 2.0);
    require_same_tree(YAML::Load(aliases), n, pass);
  }
  CHECK(env.entries().size() == 1);
}

TEST_CASE("an entry answers only its own bytes; damaged, foreign and truncated ones are ignored", "[input_cache]") {
  CacheEnv env;
  const std::string src = "k: 1\n", other = "k: 2\n";
  CHECK_FALSE(input_cache::find("t/1", src));
  input_cache::store("t/1", src, "payload");
  REQUIRE(input_cache::find("t/1", src) == std::optional<std::string>("payload"));
  CHECK_FALSE(input_cache::find("t/1", other));  // another file's bytes
  CHECK_FALSE(input_cache::find("t/2", src));    // another kind or version
  const fs::path entry = input_cache::entry_path("t/1", src);
  const std::string good = read_file(entry);

  // The same name with another source in it (a hash collision, or a stale rename): refused.
  {
    std::string bad = good;
    bad[bad.find("k: 1")] = 'j';
    write_file(entry, bad);
    CHECK_FALSE(input_cache::find("t/1", src));
  }
  // Any single byte changed anywhere, or the entry cut short at any length: refused.
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::string bad = good;
    bad[i] = static_cast<char>(bad[i] ^ 0x20);
    write_file(entry, bad);
    INFO("byte " << i);
    CHECK_FALSE(input_cache::find("t/1", src));
    write_file(entry, good.substr(0, i));
    CHECK_FALSE(input_cache::find("t/1", src));
  }
  write_file(entry, good + "x");  // trailing bytes
  CHECK_FALSE(input_cache::find("t/1", src));
  write_file(entry, good);
  CHECK(input_cache::find("t/1", src));
}

TEST_CASE("a damaged YAML entry is reparsed and rewritten; errors keep their file and line", "[input_cache]") {
  CacheEnv env;
  const std::string text = "diagram: t\nblocks:\n  - {name: g, type: gain, inputs: {u: x}, params: {k: 2}}\n";
  const YAML::Node direct = YAML::Load(text);
  require_same_tree(direct, load_yaml_cached(text), "cold");
  require_same_tree(direct, load_yaml_cached(text), "warm");
  const auto all = env.entries();
  REQUIRE(all.size() == 1);
  // A payload that passes the checksum but is not a tree (a foreign writer's bytes): the
  // decoder refuses it and the file is parsed.
  std::string bytes = read_file(all[0]);
  write_file(all[0], bytes.substr(0, bytes.size() / 2));
  require_same_tree(direct, load_yaml_cached(text), "damaged");
  CHECK(read_file(all[0]) == bytes);  // rewritten whole

  // A diagram with a mistake on line 4, column 22: the same message cold, warm and with the
  // cache off.
  const fs::path dir = env.dir / "model";
  fs::create_directories(dir);
  const fs::path bad = dir / "bad.yaml";
  write_file(bad, "diagram: bad\nblocks:\n  - {name: g, type: gain, inputs: {u: y}, params: {k: 2}}\n"
                  "  - {name: h, type: no_such_block}\n");
  auto message = [&] {
    try {
      Diagram::load(bad);
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string cold = message(), warm = message();
  ::setenv("ARFDS_CACHE", "0", 1);
  const std::string off = message();
  CHECK_THAT(cold, Catch::Contains(bad.string() + ":4:"));
  CHECK(warm == cold);
  CHECK(off == cold);
}

TEST_CASE("cached CSV tables are the parsed tables, bit for bit; bad tables still fail at their line", "[input_cache]") {
  CacheEnv env;
  const fs::path csv = env.dir / "t.csv";
  fs::create_directories(env.dir);
  write_file(csv, "# name: t\n# units: -\nmach,alpha,value\n0.5,0,0.1\n0.5,10,0.30000000000000004\n2,0,1e-300\n2,10,-7.25\n");
  const TableND a = TableND::load_csv(csv.string());   // parsed, stored
  const TableND b = TableND::load_csv(csv.string());   // from the cache
  ::setenv("ARFDS_CACHE", "0", 1);
  const TableND c = TableND::load_csv(csv.string());   // parsed, cache off
  for (const TableND* t : {&b, &c}) {
    CHECK(t->name() == a.name());
    CHECK(t->units() == a.units());
    CHECK(t->axis_names() == a.axis_names());
    CHECK(t->source_file() == csv.string());
    REQUIRE(t->values().size() == a.values().size());
    CHECK(std::memcmp(t->values().data(), a.values().data(), a.values().size() * sizeof(double)) == 0);
    for (std::size_t k = 0; k < a.dims(); ++k) CHECK(t->breakpoints(k) == a.breakpoints(k));
  }
  ::setenv("ARFDS_CACHE", "1", 1);
  write_file(csv, "mach,alpha,value\n0.5,0,0.1\n0.5,x,0.3\n");
  try {
    TableND::load_csv(csv.string());
    FAIL("no error");
  } catch (const LoadError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains(csv.string() + ":3:"));
  }
}

TEST_CASE("the orbiter flies bit for bit the same with the cache off, cold, warm and damaged", "[input_cache]") {
  std::vector<std::uint64_t> off, cold, warm, damaged;
  {
    CacheEnv env(false);
    off = fly_orbiter();
    CHECK(env.entries().empty());
  }
  CacheEnv env;
  cold = fly_orbiter();
  const auto entries = env.entries();
  CHECK(entries.size() >= 40);  // the orbiter's YAML files and its CSV tables
  warm = fly_orbiter();
  // Damage every entry a different way: a flipped byte in the payload, a cut, a foreign header.
  std::vector<std::string> bad;
  int k = 0;
  for (const auto& e : entries) {
    std::string s = read_file(e);
    switch (k++ % 3) {
      case 0: s[s.size() - 12] = static_cast<char>(s[s.size() - 12] ^ 1); break;
      case 1: s.resize(s.size() - 1); break;
      case 2: s[0] = 'X'; break;
    }
    write_file(e, s);
    bad.push_back(s);
  }
  damaged = fly_orbiter();
  REQUIRE(off.size() > 1000);
  CHECK(cold == off);
  CHECK(warm == off);
  CHECK(damaged == off);
  for (std::size_t i = 0; i < entries.size(); ++i) {  // every damaged entry was rewritten
    INFO(entries[i].string());
    CHECK(read_file(entries[i]) != bad[i]);
  }
}

TEST_CASE("the cache stays under its size bound and ARFDS_CACHE=0 writes nothing", "[input_cache]") {
  CacheEnv env;
  ::setenv("ARFDS_CACHE_MAX_MB", "4", 1);
  const std::string big(900 * 1024, 'p');
  for (int i = 0; i < 8; ++i) input_cache::store("big/1", "source " + std::to_string(i), big);
  input_cache::store("big/1", "too big", std::string(1100 * 1024, 'q'));  // over a quarter: not kept
  CHECK_FALSE(input_cache::find("big/1", "too big"));
  std::uintmax_t total = 0;
  for (const auto& e : env.entries()) total += fs::file_size(e);
  ::unsetenv("ARFDS_CACHE_MAX_MB");
  CHECK(total <= (std::uintmax_t{4} << 20));
  CHECK(total >= (std::uintmax_t{2} << 20));      // only the oldest went
  CHECK(input_cache::find("big/1", "source 7"));  // the newest stays

  ::setenv("ARFDS_CACHE", "0", 1);
  CHECK(input_cache::directory().empty());
  fs::remove_all(env.dir);
  input_cache::store("t/1", "a", "b");
  load_yaml_cached("a: 1\n");
  CHECK_FALSE(fs::exists(env.dir));
}

TEST_CASE("a YAML file with a repeated key is refused warm as cold; only checked trees are stored", "[input_cache]") {
  CacheEnv env;
  const fs::path dir = env.dir / "model";
  fs::create_directories(dir);
  const fs::path f = dir / "dup.yaml";
  write_file(f, "diagram: dup\ninputs: [x]\nblocks:\n  - {name: g, type: gain, inputs: {u: x}, params: {k: 2, k: 3}}\n");
  auto message = [&] {
    try {
      Diagram::load(f);
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::size_t before = env.entries().size();
  const std::string cold = message();
  CHECK_THAT(cold, Catch::Contains(f.string() + ":4:") && Catch::Contains("appears twice"));
  CHECK(env.entries().size() == before);  // the refused tree is not stored
  CHECK(message() == cold);
  // The same file without the repeat is stored once and loads warm to the same diagram.
  write_file(f, "diagram: dup\ninputs: [x]\nblocks:\n  - {name: g, type: gain, inputs: {u: x}, params: {k: 3}}\n");
  const auto a = Diagram::load(f);
  CHECK(env.entries().size() == before + 1);
  const auto b = Diagram::load(f);
  CHECK(a->params().info(*a->find_param("g.k")).default_value == 3.0);
  CHECK(b->params().info(*b->find_param("g.k")).default_value == 3.0);
  // The unchecked reader (arfds diagram's) keeps its own entries: a repeated key there is
  // yaml-cpp's tree, the checked reader still refuses the file.
  write_file(f, "diagram: dup\ninputs: [x]\nblocks:\n  - {name: g, type: gain, inputs: {u: x}, params: {k: 2, k: 3}}\n");
  CHECK(load_yaml_file_cached(f.string())["blocks"][0]["params"].size() == 2);
  CHECK(message() == cold);
}

TEST_CASE("read_whole_file reads a regular file whole and refuses the rest without waiting", "[input_cache]") {
  CacheEnv env;
  const fs::path dir = env.dir / "files";
  fs::create_directories(dir);
  std::string bytes(300000, '\0');  // bigger than a stdio buffer; every byte value, NULs too
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>((i * 131) % 256);
  write_file(dir / "a.bin", bytes);
  std::string out = "left over";
  REQUIRE(input_cache::read_whole_file(dir / "a.bin", out, bytes.size()));
  CHECK(out == bytes);
  CHECK_FALSE(input_cache::read_whole_file(dir / "a.bin", out, bytes.size() - 1));  // over the bound
  write_file(dir / "empty", "");
  REQUIRE(input_cache::read_whole_file(dir / "empty", out, 10));
  CHECK(out.empty());
  CHECK_FALSE(input_cache::read_whole_file(dir / "none", out, 10));
  CHECK_FALSE(input_cache::read_whole_file(dir, out, 10));  // a directory
  // A FIFO with no writer: a blocking open would wait for one for ever.
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0600) == 0);
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_FALSE(input_cache::read_whole_file(dir / "fifo", out, 10));
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 5);
}

TEST_CASE("a file past its bound is refused with its size before any of it is read", "[input_cache]") {
  // Sparse files of 64 GiB: read first and bounded after, each would take the memory.
  CacheEnv env;
  const fs::path dir = env.dir / "huge";
  fs::create_directories(dir);
  const std::uintmax_t huge = std::uintmax_t{1} << 36;
  for (const char* f : {"t.csv", "g.yaml", "d.yaml"}) {
    write_file(dir / f, "x");
    fs::resize_file(dir / f, huge);
  }
  const std::string n = std::to_string(huge) + " bytes; the limit is ";
  CHECK_THROWS_WITH(TableND::load_csv((dir / "t.csv").string()), Catch::Contains("table file is " + n + "67108864"));
  CHECK_THROWS_WITH(load_yaml_file_cached((dir / "g.yaml").string()), Catch::Contains("YAML file is " + n + "67108864"));
  CHECK_THROWS_WITH(Diagram::load(dir / "d.yaml"), Catch::Contains("YAML file is " + n + "2097152"));
  std::string out;
  std::uint64_t size = 0;
  CHECK_FALSE(input_cache::read_whole_file(dir / "t.csv", out, 100, &size));
  CHECK(size == huge);
  CHECK(out.empty());
}
