// `arfds diagram --format svg` drawn like a control block diagram (issue 27.3), read
// back with pugixml: figure B2 (models/orbiter/autopilot/b2_elevator.yaml) has every
// block, every connection, its inputs as ports and its outputs as ports, and the
// labels carry the values the YAML gives (the +-2 deg limit, the 2 psf threshold, the
// sums' signs, the GKAL schedule points, the switches' conditions); the orbiter has
// its subsystems as nested clusters.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <string>

#include "tests/report/report_test_util.hpp"

namespace fs = std::filesystem;

namespace {

int sh(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Every SVG group with an id, and the text it draws (its <text> elements, joined by '|').
std::map<std::string, std::string> groups(const fs::path& svg) {
  pugi::xml_document doc;
  REQUIRE(doc.load_file(svg.c_str()));
  std::map<std::string, std::string> g;
  for (const auto& x : doc.select_nodes("//*[local-name()='g'][@id]")) {
    std::string text;
    for (const auto& t : x.node().select_nodes(".//*[local-name()='text']")) text += std::string(t.node().text().get()) + "|";
    g[x.node().attribute("id").value()] = text;
  }
  return g;
}

// The names of the YAML's `- {name: X` / `- name: X` block entries and its inputs list.
void yaml_blocks(const fs::path& yaml, std::set<std::string>& blocks, std::set<std::string>& inputs) {
  std::ifstream in(yaml);
  bool in_blocks = false;
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("inputs: [", 0) == 0) {
      std::string list = l.substr(9, l.find(']') - 9);
      for (std::size_t a = 0; a < list.size();) {
        const auto b = list.find(',', a);
        std::string n = list.substr(a, b == std::string::npos ? std::string::npos : b - a);
        while (!n.empty() && n.front() == ' ') n.erase(n.begin());
        inputs.insert(n);
        if (b == std::string::npos) break;
        a = b + 1;
      }
    }
    if (l.rfind("blocks:", 0) == 0) in_blocks = true;
    if (l.rfind("outputs:", 0) == 0) in_blocks = false;
    if (!in_blocks) continue;
    for (const std::string p : {"  - {name: ", "  - name: "})
      if (l.rfind(p, 0) == 0) {
        const std::string rest = l.substr(p.size());
        blocks.insert(rest.substr(0, rest.find_first_of(", ")));
      }
  }
}

}  // namespace

TEST_CASE("diagram svg: figure B2 with its ports, every block and connection, and values") {
  const fs::path dir = arfds::report_test::fresh_dir("arfds_test_diagram_svg", "b2");
  const fs::path yaml = fs::path(ARFDS_SOURCE_DIR) / "models/orbiter/autopilot/b2_elevator.yaml";
  REQUIRE(sh(std::string(ARFDS_BINARY) + " diagram " + yaml.string() + " --format svg -o " + (dir / "b2.svg").string()) == 0);
  REQUIRE(sh(std::string(ARFDS_BINARY) + " diagram " + yaml.string() + " -o " + (dir / "b2.dot").string()) == 0);
  const auto g = groups(dir / "b2.svg");
  std::set<std::string> blocks, inputs;
  yaml_blocks(yaml, blocks, inputs);
  REQUIRE(blocks.size() == 24);
  REQUIRE(inputs.size() == 7);
  for (const auto& b : blocks) {
    INFO(b);
    CHECK(g.count("block:" + b));
  }
  for (const auto& i : inputs) {
    INFO(i);
    CHECK(g.count("input:" + i));
  }
  for (const char* o : {"dlec_deg", "erralp_deg", "erralpd_deg", "erali_deg_x_s", "gkal", "sbterm_deg", "delet_deg"}) {
    INFO(o);
    CHECK(g.count(std::string("output:") + o));
  }
  // Every connection of the DOT is an edge of the SVG.
  const std::string dot = arfds::report_test::slurp(dir / "b2.dot");
  std::size_t arrows = 0, edges = 0;
  for (auto p = dot.find(" -> "); p != std::string::npos; p = dot.find(" -> ", p + 1)) ++arrows;
  for (const auto& [id, text] : g) edges += id.rfind("edge:", 0) == 0;
  CHECK(arrows > 30);
  CHECK(edges == arrows);
  CHECK(g.count("edge:alpha_error.y:erralp"));  // ERRALP = LIMIT(ALPHAC - ALPDG, +-2)
  CHECK(g.count("edge:alpha_cmd_deg:alpha_error"));
  CHECK(g.count("edge:dlec_deg"));
  // Labels carry the values.
  CHECK(g.at("block:erralp").find("[-2, 2]") != std::string::npos);
  CHECK(g.at("block:two_psf").find("2|") == 0);
  CHECK(g.at("block:alpha_error").find("\u03a3") != std::string::npos);
  CHECK(g.at("block:alpha_error").find("+ \u2212") != std::string::npos);
  CHECK(g.at("block:dlec_law").find("\u2212 \u2212 + \u2212 +") != std::string::npos);
  CHECK(g.at("block:dlec_law").find("gains [1, 0.1, 6, 1, 1]") != std::string::npos);
  CHECK(g.at("block:k_alpha").find("[[10000, 6], [12000, 2]]") != std::string::npos);
  CHECK(g.at("block:dlec").find("if qbar_lt_2") != std::string::npos);
  // The integrator's own parameters, and no other block's (CONTROL_DT is the sampled blocks').
  CHECK(g.at("block:erali").find("k = 1") != std::string::npos);
  CHECK(g.at("block:erali").find("CONTROL_DT") == std::string::npos);
}

TEST_CASE("diagram svg: the orbiter's included diagrams are nested clusters") {
  const fs::path dir = arfds::report_test::fresh_dir("arfds_test_diagram_svg", "orbiter");
  REQUIRE(sh(std::string(ARFDS_BINARY) + " diagram " + ARFDS_SOURCE_DIR + "/models/orbiter/orbiter.yaml --format svg -o " +
             (dir / "o.svg").string()) == 0);
  const auto g = groups(dir / "o.svg");
  CHECK(g.count("subsystem:autopilot"));
  CHECK(g.count("subsystem:autopilot.elevator"));
  CHECK(g.count("block:autopilot.elevator.erralp"));
}
