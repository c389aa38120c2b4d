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
#include <cstdio>
#include <set>
#include <string>
#include <vector>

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

namespace {

struct Text {
  std::string s;
  double y;
};
struct TfNode {
  std::vector<Text> texts;    // in drawing order
  std::vector<double> rules;  // y of each horizontal line drawn inside the node
};

// A node's texts and the horizontal lines (Graphviz draws a ruled table cell as a
// <polyline> of two points at one y) of the SVG group `id`.
TfNode tf_node(const fs::path& svg, const std::string& id) {
  pugi::xml_document doc;
  REQUIRE(doc.load_file(svg.c_str()));
  const auto g = doc.select_node(("//*[local-name()='g'][@id='" + id + "']").c_str());
  REQUIRE(g);
  TfNode n;
  for (const auto& t : g.node().select_nodes(".//*[local-name()='text']"))
    n.texts.push_back({t.node().text().get(), t.node().attribute("y").as_double()});
  for (const auto& l : g.node().select_nodes(".//*[local-name()='polyline']")) {
    double x0, y0, x1, y1;
    if (std::sscanf(l.node().attribute("points").value(), "%lf,%lf %lf,%lf", &x0, &y0, &x1, &y1) == 4 && y0 == y1)
      n.rules.push_back(y0);
  }
  return n;
}

// Numerator text directly over a rule, the denominator directly under it.
void check_fraction(const TfNode& n, const std::string& num, const std::string& den) {
  std::size_t k = 0;
  while (k + 1 < n.texts.size() && n.texts[k].s != num) ++k;
  REQUIRE(k + 1 < n.texts.size());
  CHECK(n.texts[k].s == num);
  CHECK(n.texts[k + 1].s == den);
  REQUIRE(n.rules.size() == 1);
  CHECK(n.texts[k].y < n.rules[0]);  // SVG y grows downwards
  CHECK(n.texts[k + 1].y > n.rules[0]);
}

}  // namespace

TEST_CASE("diagram svg: transfer functions drawn as num over den in s") {
  const fs::path dir = arfds::report_test::fresh_dir("arfds_test_diagram_svg", "tf");
  {
    std::ofstream y(dir / "tf.yaml");
    y << "diagram: tf_demo\ninputs: [u]\nblocks:\n"
         "  - name: lead\n    type: transfer_function\n    inputs: {u: u}\n"
         "    params: {num: [0.5, 1], den: [1, 2, 1]}\n"
         "  - {name: lag3, type: transfer_function, inputs: {u: lead.y}, params: {num: [-2], den: [1, 0, 3, -1]}}\n"
         "  - name: wash\n    type: convolution_first_order\n    inputs: {u: lag3.y}\n"
         "    params: {form: \"Ks/(s+W)\", W: 0.05, K: 2.5}\n"
         "  - name: second\n    type: convolution_second_order\n    inputs: {u: wash.y}\n"
         "    params: {form: \"K(s+A)/(s2+Ds+E)\", K: 2, A: 0.5, D: 1.4, E: 1}\n"
         "outputs: {y: second.y}\n";
  }
  REQUIRE(sh(std::string(ARFDS_BINARY) + " diagram " + (dir / "tf.yaml").string() + " --format svg -o " + (dir / "tf.svg").string()) == 0);
  // 0.5 s + 1 over s^2 + 2 s + 1, as the YAML's num and den in descending powers.
  check_fraction(tf_node(dir / "tf.svg", "block:lead"), "0.5 s + 1", "s\u00b2 + 2 s + 1");
  // Zero terms left out, negative coefficients with a minus sign.
  check_fraction(tf_node(dir / "tf.svg", "block:lag3"), "\u22122", "s\u00b3 + 3 s \u2212 1");
  // The convolution blocks' forms with their parameter values: K s / (s + W), K (s + A) / (s^2 + D s + E).
  const TfNode w = tf_node(dir / "tf.svg", "block:wash");
  check_fraction(w, "2.5 s", "s + 0.05");
  check_fraction(tf_node(dir / "tf.svg", "block:second"), "2 s + 1", "s\u00b2 + 1.4 s + 1");
  // The parameters stay listed by name and value.
  bool listed = false;
  for (const auto& t : w.texts) listed |= t.s == "W = 0.05 1/s";
  CHECK(listed);

  // The orbiter's r' washout (filters.yaml: Ks/(s+W), W = 1) reads s / (s + 1).
  REQUIRE(sh(std::string(ARFDS_BINARY) + " diagram " + ARFDS_SOURCE_DIR + "/models/orbiter/autopilot/filters.yaml --format svg -o " +
             (dir / "filters.svg").string()) == 0);
  check_fraction(tf_node(dir / "filters.svg", "block:f3_rprime_yaw_rcs"), "s", "s + 1");
}
