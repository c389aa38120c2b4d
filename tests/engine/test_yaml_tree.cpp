// YamlNode (engine/kernel/yaml_tree.hpp) answers as a const YAML::Node of the same text does:
// lookups, subscripts, conversions, iteration and their errors, checked against yaml-cpp
// itself; and a cache payload that is not one it wrote is refused, never read.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "engine/kernel/yaml_tree.hpp"

using namespace arfds;

namespace {

// What as<double> gives, or the exception's message.
std::string as_double(const auto& n) {
  try {
    const double v = n.template as<double>();
    if (std::isnan(v)) return "nan";
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
  } catch (const YAML::Exception& e) {
    return std::string("throws: ") + e.what();
  }
}

template <class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const YAML::Exception& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace

TEST_CASE("YamlNode: lookups, duplicate and non-string keys, missing keys and indices as yaml-cpp", "[yaml_tree]") {
  const std::string text = "a: 1\nk: first\nk: second\n1: one\nseq: [x, y]\nm: {0: zero, 1: one}\nnull_value: ~\n";
  const YAML::Node y = YAML::Load(text);
  const YamlNode t = parse_yaml(text);
  CHECK(t["a"].Scalar() == y["a"].Scalar());
  CHECK(t["k"].Scalar() == "first");  // the first of a repeated key, as yaml-cpp finds it
  CHECK(y["k"].Scalar() == "first");
  CHECK(t["1"].Scalar() == y["1"].Scalar());
  CHECK(t["seq"][1].Scalar() == y["seq"][1].Scalar());
  CHECK(t["m"][1].Scalar() == y["m"][1].Scalar());
  CHECK(t["seq"].size() == y["seq"].size());
  CHECK(t["null_value"].IsNull() == y["null_value"].IsNull());
  CHECK(t["null_value"].IsDefined() == y["null_value"].IsDefined());
  // Missing: not defined in both (yaml-cpp's const lookup gives a zombie, this an undefined node).
  CHECK(t["missing"].IsDefined() == y["missing"].IsDefined());
  CHECK_FALSE(t["missing"]);
  CHECK(t["missing"].Type() == YAML::NodeType::Undefined);
  CHECK_FALSE(t["missing"]["deeper"]);
  CHECK(t["seq"][5].IsDefined() == y["seq"][5].IsDefined());
  CHECK(t["seq"][-1].IsDefined() == y["seq"][-1].IsDefined());
  // A subscript of a scalar: yaml-cpp's BadSubscript, same message and mark.
  CHECK(message_of([&] { (void)t["a"]["x"]; }) == message_of([&] { (void)y["a"]["x"]; }));
  CHECK(message_of([&] { (void)t["a"]["x"]; }).find("operator[] call on a scalar") != std::string::npos);
  // Iterating a scalar, a null and a missing node yields nothing in both.
  int n = 0;
  for (const char* k : {"a", "null_value", "missing"})
    for (auto it = t[k].begin(); it != t[k].end(); ++it) ++n;
  for (const char* k : {"a", "null_value"})
    for (auto it = y[k].begin(); it != y[k].end(); ++it) ++n;
  CHECK(n == 0);
  for (const auto& e : t["seq"]) n += e.Scalar() == y["seq"][n].Scalar() ? 1 : 100;
  CHECK(n == 2);
  // Default nodes agree too (an empty document is one).
  CHECK(YamlNode().IsDefined() == YAML::Node().IsDefined());
  CHECK(YamlNode().Type() == YAML::Node().Type());
  CHECK(parse_yaml("").Type() == YAML::Load("").Type());
}

TEST_CASE("YamlNode: as<double>, as<string> and as<vector<double>> convert and fail as yaml-cpp's", "[yaml_tree]") {
  const std::vector<std::string> scalars = {"1", "1.5e3", "-0", "+3", "0x10", "010", " 2", "2 ", "1e400", "1e-400",
                                            ".inf", "-.Inf", "+.INF", ".nan", ".NaN", "abc", "''", "1_000",
                                            "3.", ".5", "1e", "true", "~", "[1, 2]", "{a: 1}"};
  for (const auto& s : scalars) {
    const std::string doc = "v: " + s + "\n";
    INFO(doc);
    CHECK(as_double(parse_yaml(doc)["v"]) == as_double(YAML::Load(doc)["v"]));
  }
  const std::string text = "s: text\nm: {a: 1}\nl: [1, 2.5, -3e2]\nbad: [1, x]\n";
  const YAML::Node y = YAML::Load(text);
  const YamlNode t = parse_yaml(text);
  CHECK(t["s"].as<std::string>() == y["s"].as<std::string>());
  CHECK(message_of([&] { (void)t["m"].as<std::string>(); }) == message_of([&] { (void)y["m"].as<std::string>(); }));
  CHECK(t["l"].as<std::vector<double>>() == y["l"].as<std::vector<double>>());
  CHECK(message_of([&] { (void)t["bad"].as<std::vector<double>>(); }) ==
        message_of([&] { (void)y["bad"].as<std::vector<double>>(); }));
  CHECK(message_of([&] { (void)t["s"].as<std::vector<double>>(); }) ==
        message_of([&] { (void)y["s"].as<std::vector<double>>(); }));
  CHECK(message_of([&] { (void)t["s"].as<std::vector<double>>(); }).find("bad conversion") != std::string::npos);
}

TEST_CASE("YamlNode: a cache payload that is not whole, or whose indices leave its arrays, is refused", "[yaml_tree]") {
  const std::string good = encode_yaml_doc(parse_yaml("a: [1, {b: c}]\nd: !t e\n"));
  REQUIRE(decode_yaml_doc(good));
  // Every truncation and every extension.
  for (std::size_t n = 0; n < good.size(); ++n) {
    INFO("cut at " << n);
    CHECK_FALSE(decode_yaml_doc(good.substr(0, n)));
  }
  CHECK_FALSE(decode_yaml_doc(good + "x"));
  // Layout: u64 item count, the items (32 bytes each), u64 kid count, the kids (u32 each), ...
  std::uint64_t n_items = 0;
  std::memcpy(&n_items, good.data(), 8);
  const std::size_t items_at = 8, kids_at = items_at + 32 * n_items + 8;
  auto patched = [&](std::size_t at, const void* v, std::size_t n) {
    std::string p = good;
    std::memcpy(p.data() + at, v, n);
    return p;
  };
  const std::uint8_t bad_type = 9, bad_style = 7;
  CHECK_FALSE(decode_yaml_doc(patched(items_at + 0, &bad_type, 1)));
  CHECK_FALSE(decode_yaml_doc(patched(items_at + 1, &bad_style, 1)));
  const std::uint32_t huge = 0xFFFFFF00u;
  CHECK_FALSE(decode_yaml_doc(patched(items_at + 16, &huge, 4)));       // root's tag
  CHECK_FALSE(decode_yaml_doc(patched(items_at + 20, &huge, 4)));       // root's scalar
  CHECK_FALSE(decode_yaml_doc(patched(items_at + 24, &huge, 4)));       // root's first kid
  CHECK_FALSE(decode_yaml_doc(patched(items_at + 28, &huge, 4)));       // root's kid count
  CHECK_FALSE(decode_yaml_doc(patched(kids_at, &huge, 4)));             // a kid
  const std::uint32_t too_far = static_cast<std::uint32_t>(n_items);
  CHECK_FALSE(decode_yaml_doc(patched(kids_at, &too_far, 4)));          // one past the last item
  const std::uint32_t root = 0;
  CHECK_FALSE(decode_yaml_doc(patched(kids_at + 4, &root, 4)));         // a node inside itself
  const std::uint32_t last = static_cast<std::uint32_t>(n_items - 1);
  CHECK(decode_yaml_doc(patched(kids_at, &last, 4)));                   // in range: a payload, if another
}

TEST_CASE("YamlNode: an alias inside its own anchor is refused where yaml-cpp made a cycle", "[yaml_tree]") {
  // yaml-cpp builds these as graphs with a cycle (the sequence is its own first element);
  // every walk over such a tree recursed until the stack ran out (arfds check crashed).
  const YAML::Node y = YAML::Load("&a [*a, 1]");
  REQUIRE(y[0].is(y));
  for (const char* text : {"&a [*a, 1]", "m: &a {k: [1, *a]}\n", "&a {*a : 1}"}) {
    INFO(text);
    CHECK_THROWS_AS(parse_yaml(text), YAML::ParserException);
    CHECK(message_of([&] { parse_yaml(text); }).find("(a cycle)") != std::string::npos);
  }
  // An alias beside its anchor, not inside it, is a shared node as before.
  const YamlNode t = parse_yaml("a: &x [1, {b: 2}]\nc: [*x, *x]\n");
  CHECK(t["c"][0].is(t["a"]));
  CHECK(t["c"][1][1]["b"].as<double>() == 2.0);
}

TEST_CASE("YamlNode: expanded_node_count counts every alias written out, without writing it out", "[yaml_tree]") {
  // A count by walking yaml-cpp's own tree, every alias followed: the independent answer.
  std::function<std::uint64_t(const YAML::Node&)> walk = [&](const YAML::Node& n) -> std::uint64_t {
    std::uint64_t c = 1;
    if (n.IsSequence())
      for (const auto& e : n) c += walk(e);
    if (n.IsMap())
      for (const auto& kv : n) c += walk(kv.first) + walk(kv.second);
    return c;
  };
  for (const char* text : {"a: &x [1, 2]\nb: [*x, *x]\n", "k: v\n", "[1, [2, [3, {a: b}]]]", "&r {a: &s [x, y], b: *s, c: [*s, *s]}"}) {
    INFO(text);
    CHECK(expanded_node_count(parse_yaml(text), 1000) == walk(YAML::Load(text)));
  }
  CHECK(expanded_node_count(parse_yaml("a: &x [1, 2]\nb: [*x, *x]\n"), 1000) == 13);  // 1 + 2 keys + 3 + 7
  // Nine levels of nine aliases: counted by formula, and capped.
  std::string laughs = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) laughs += (k ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  // Level i has s_i = 1 + 9 s_{i-1} nodes, s_0 = 10; the map adds itself and its 10 keys.
  std::uint64_t s = 10, total = 1 + 10 + 10;
  for (int i = 1; i < 10; ++i) {
    s = 1 + 9 * s;
    total += s;
  }
  CHECK(expanded_node_count(parse_yaml(laughs), 1ull << 40) == total);
  CHECK(expanded_node_count(parse_yaml(laughs), 5'000'000) == 5'000'001);
  CHECK(expanded_node_count(YamlNode(), 10) == 1);
  CHECK(expanded_node_count(YamlNode::undefined(), 10) == 0);
}
