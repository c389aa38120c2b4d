// `arfds diff`: pairs of diagrams with known changes (a renamed block, a changed gain, a
// rewired input, a reordered file that is equivalent), across git revisions, and bad input.
#include <catch2/catch.hpp>

#include <string>

#include "tests/editing/editing_util.hpp"

using namespace arfds::editing_test;
using Catch::Contains;

namespace {

const std::string kBase =
    "diagram: d\n"
    "inputs: [u, v]\n"
    "parameters:\n"
    "  KP: {value: 2, unit: '-'}\n"
    "blocks:\n"
    "  - {name: g, type: gain, inputs: [u], params: {k: KP}}\n"
    "  - {name: lim, type: limiter, inputs: {u: g}, params: {min: -1, max: 1}}\n"
    "  - {name: f, type: convolution_first_order, inputs: {u: lim.y}, params: {W: 2.0}}\n"
    "outputs:\n"
    "  y: f.y\n";

std::string diff_cmd(const std::string& args) { return std::string("'") + ARFDS_BINARY + "' diff " + args; }

}  // namespace

TEST_CASE("arfds diff: a reordered, reformatted file is equivalent", "[diff]") {
  TempDir t("diff_eq");
  const auto a = t.write("a.yaml", kBase);
  const auto b = t.write("b.yaml",
                         "# the same diagram, keys and blocks in another order\n"
                         "diagram: d\n"
                         "outputs: {y: f.y}\n"
                         "blocks:\n"
                         "  - name: f\n"
                         "    params: {W: 2}\n"
                         "    inputs: {u: lim.y}\n"
                         "    type: convolution_first_order\n"
                         "  - {type: limiter, name: lim, params: {max: 1.0, min: -1}, inputs: [g]}\n"
                         "  - {name: g, type: gain, inputs: {u: u}, params: {k: KP}}\n"
                         "parameters: {KP: {unit: '-', value: 2.0}}\n"
                         "inputs: [u, v]\n");
  const Run r = run(diff_cmd(a.string() + " " + b.string()));
  INFO(r.out);
  CHECK(r.rc == 0);
  CHECK(r.out.empty());
}

TEST_CASE("arfds diff: renamed block, changed gain, rewired input, changed rate", "[diff]") {
  TempDir t("diff_ch");
  const auto a = t.write("a.yaml", kBase);
  std::string changed = kBase;
  // lim -> clamp (its reader follows), max 1 -> 2, f's input rewired to g, g at rate step.
  const auto rep = [&](const std::string& from, const std::string& to) {
    const auto at = changed.find(from);
    REQUIRE(at != std::string::npos);
    changed.replace(at, from.size(), to);
  };
  rep("{name: lim, type: limiter, inputs: {u: g}, params: {min: -1, max: 1}}",
      "{name: clamp, type: limiter, inputs: {u: g}, params: {min: -1, max: 1}}");
  rep("inputs: {u: lim.y}, params: {W: 2.0}", "inputs: {u: clamp.y}, params: {W: 3.0}");
  rep("{name: g, type: gain, inputs: [u], params: {k: KP}}", "{name: g, type: gain, inputs: [v], params: {k: KP}, rate: step}");
  rep("KP: {value: 2, unit: '-'}", "KP: {value: 2.5, unit: '-'}");
  const auto b = t.write("b.yaml", changed);
  const Run r = run(diff_cmd(a.string() + " " + b.string()));
  INFO(r.out);
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Contains("block renamed: lim -> clamp (limiter)"));
  CHECK_THAT(r.out, Contains("block f: parameter W: 2 -> 3 [1/s]"));
  CHECK_THAT(r.out, Contains("block g: input u: u -> v"));
  CHECK_THAT(r.out, Contains("block g: rate continuous -> step"));
  CHECK_THAT(r.out, Contains("parameter KP: {unit: -, value: 2} -> {unit: -, value: 2.5}"));
  // The rename is not also reported as a removal, an addition or a rewiring of f.
  CHECK_THAT(r.out, !Contains("block removed") && !Contains("block added") && !Contains("block f: input"));
  // Blocks really removed and added.
  std::string other = kBase;
  other.replace(other.find("  - {name: lim"), std::string("  - {name: lim, type: limiter, inputs: {u: g}, params: {min: -1, max: 1}}\n").size(),
                "  - {name: dz, type: deadband, inputs: {u: g}, params: {width: 0.1}}\n");
  const auto c = t.write("c.yaml", other);
  const Run s = run(diff_cmd(a.string() + " " + c.string()));
  CHECK(s.rc == 1);
  CHECK_THAT(s.out, Contains("block removed: lim (limiter)") && Contains("block added: dz (deadband)"));
}

TEST_CASE("arfds diff --git compares a file across revisions; bad input is a clear error", "[diff]") {
  TempDir t("diff_git");
  const auto f = t.write("m.yaml", kBase);
  const std::string g = "git -C '" + t.dir.string() + "' ";
  REQUIRE(run(g + "init -q && " + g + "-c user.email=t@t -c user.name=t add m.yaml && " + g +
              "-c user.email=t@t -c user.name=t commit -q -m base")
              .rc == 0);
  CHECK(run(diff_cmd("--git HEAD " + f.string())).rc == 0);
  std::string edited = kBase;
  edited.replace(edited.find("max: 1}"), 7, "max: 5}");
  t.write("m.yaml", edited);
  const Run r = run(diff_cmd("--git HEAD " + f.string()));
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Contains("block lim: parameter max: 1 -> 5 [units of u]"));
  const Run bad = run(diff_cmd("--git no_such_rev " + f.string()));
  CHECK(bad.rc == 3);
  CHECK_THAT(bad.out, Contains("at revision 'no_such_rev'"));
  const Run missing = run(diff_cmd(f.string() + " " + (t.dir / "nothere.yaml").string()));
  CHECK(missing.rc == 3);
  CHECK_THAT(missing.out, Contains("nothere.yaml: cannot read"));
  const auto broken = t.write("broken.yaml", "diagram: [\n");
  const Run y = run(diff_cmd(f.string() + " " + broken.string()));
  CHECK(y.rc == 3);
  CHECK_THAT(y.out, Contains("broken.yaml:") && Contains("YAML error"));
  const auto data = t.write("data.yaml", "mass: {value: 1, unit: slug}\n");
  const Run nd = run(diff_cmd(data.string() + " " + data.string()));
  CHECK(nd.rc == 3);
  CHECK_THAT(nd.out, Contains("data.yaml: not a diagram"));
  // As git's external diff driver: git's 7 arguments, exit 0 so git goes on.
  const Run ext = run(diff_cmd("--external m.yaml " + f.string() + " 0000 100644 " + broken.string() + " 0000 100644"));
  CHECK(ext.rc == 0);
}

TEST_CASE("arfds diff: a billion-laughs file, a cycle, a FIFO and an oversized file are refused at once",
          "[diff][hostile]") {
  TempDir t("diff_hostile");
  const auto f = t.write("m.yaml", kBase);
  // Nine levels of nine aliases: 9^10 nodes written out, 100 lines written in. The comparison
  // walked them all (over 60 s and 1.5 GB before it was bounded).
  std::string laughs = "diagram: lol\nparameters:\n  a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    laughs += "  a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) laughs += (k ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  laughs += "blocks: []\n";
  const auto lol = t.write("lol.yaml", laughs);
  const Run r = run("timeout 30 " + diff_cmd(lol.string() + " " + f.string()));
  CHECK(r.rc == 3);
  CHECK_THAT(r.out, Contains("lol.yaml: the YAML expands to more than 5000000 nodes (aliases?)"));
  // The same aliases a few times over are a diagram like any other.
  const auto few = t.write("few.yaml", kBase + "run_options: {a: &d [1, 2], b: *d}\n");
  CHECK(run("timeout 30 " + diff_cmd(few.string() + " " + few.string())).rc == 0);
  const auto cyc = t.write("cyc.yaml", "diagram: c\nblocks: &a [*a]\n");
  const Run c = run("timeout 30 " + diff_cmd(cyc.string() + " " + f.string()));
  CHECK(c.rc == 3);
  CHECK_THAT(c.out, Contains("cyc.yaml:2: YAML error: an alias inside the node its anchor names (a cycle)"));
  const std::string fifo = (t.dir / "fifo.yaml").string();
  REQUIRE(run("mkfifo '" + fifo + "'").rc == 0);
  const Run ff = run("timeout 30 " + diff_cmd(fifo + " " + f.string()));
  CHECK(ff.rc == 3);
  CHECK_THAT(ff.out, Contains("fifo.yaml: cannot read (no such file, or not a regular file?)"));
  const auto big = t.write("big.yaml", kBase + "# " + std::string(3u << 20, 'x') + "\n");
  const Run b = run("timeout 30 " + diff_cmd(big.string() + " " + f.string()));
  CHECK(b.rc == 3);
  CHECK_THAT(b.out, Contains("big.yaml: the file is ") && Contains("bytes; the limit is 2097152"));
}
