// Output onto real devices (docs/hardening.md "Output and data safety"): `--out` on a
// mount point (a private tmpfs, where the environment can mount one), an empty existing
// folder (the mount point's code path: the output is staged and moved inside the target),
// and a full disk while the run report's images are written (RLIMIT_FSIZE: every write
// past the size gets EFBIG, as on a full disk, unprivileged).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario_test_util.hpp"

using namespace arfds;
using namespace arfds::scenario_test;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

const char* kModel =
    "diagram: m\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\n"
    "  - {name: i, type: integrator, inputs: {u: c}, params: {k: 1, initial: 0}}\noutputs:\n  y: i.y\n";
const char* kScript =
    "local r = arfds.load('m.yaml'):run{}\nr:record{signals = {'y'}}\nreturn r:go(2).stop_reason\n";

ino_t inode(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return st.st_ino;
}

int sh(const std::string& cmd, std::string& out) {
  const std::string log = "/tmp/arfds_devices_out_" + std::to_string(::getpid());
  const int st = std::system(("bash -c '" + cmd + "' > " + log + " 2>&1").c_str());
  out = slurp(log);
  fs::remove(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string run_cmd(const Workspace& w, const fs::path& out, const std::string& extra = "") {
  return "cd \"" + (w.dir / "scen").string() + "\" && \"" ARFDS_BINARY "\" run s.lua --quiet " + extra + " --out \"" +
         out.string() + "\"";
}

// A file arfds or gnuplot finished: a PNG ends with its IEND chunk, an SVG with </svg>,
// HTML with </html>; other files are not judged here.
bool complete(const fs::path& p) {
  const std::string s = slurp(p);
  const std::string ext = p.extension().string();
  auto trimmed_ends = [&](const std::string& tail) {
    std::size_t n = s.size();
    while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r' || s[n - 1] == ' ')) --n;
    return n >= tail.size() && s.compare(n - tail.size(), tail.size(), tail) == 0;
  };
  if (ext == ".png") return s.size() >= 12 && s.compare(s.size() - 8, 4, "IEND") == 0;
  if (ext == ".svg") return trimmed_ends("</svg>");
  if (ext == ".html") return trimmed_ends("</html>");
  return true;
}

}  // namespace

TEST_CASE("--out on a mount point: the output is written inside it, and replaced in place", "[output][mount]") {
  Workspace w;
  w.write("m.yaml", kModel);
  w.write("s.lua", kScript);
  const fs::path mnt = w.dir / "mnt", copy = w.dir / "copy";
  fs::create_directories(mnt);
  fs::create_directories(copy);
  // A private mount namespace, so nothing outlives the test; the files are copied out
  // before it ends. Two runs: into the empty mount point, then over the first output.
  std::string log;
  const int probe = sh("unshare -m sh -c \"mount -t tmpfs none " + mnt.string() + "\"", log);
  if (probe != 0) {
    WARN("SKIP: cannot mount a tmpfs here (unshare -m and mount need CAP_SYS_ADMIN, "
         "e.g. root outside a restricted container): "
         << log << "; the code path is covered by \"an empty existing folder as --out is written inside it\"");
    return;
  }
  const std::string m = mnt.string(), c = copy.string();
  const std::string inner = "mount -t tmpfs none " + m + " && mountpoint -q " + m + " && " + run_cmd(w, mnt) +
                            " && echo first=ok && cp -r " + m + "/. " + c + "/first && " +
                            run_cmd(w, mnt) + " && echo second=ok && ls -A " + m + " > " + c +
                            "/listing && cp " + m + "/results.json " + c + "/results2.json";
  std::ofstream(w.dir / "inner.sh") << inner << "\n";
  const int rc = sh("unshare -m sh " + (w.dir / "inner.sh").string(), log);
  INFO(log);
  REQUIRE(rc == 0);
  CHECK_THAT(log, Contains("first=ok") && Contains("second=ok"));
  CHECK(slurp(copy / "first" / "results.json") == "\"t_max\"\n");
  CHECK(fs::file_size(copy / "first" / "run1" / "record.csv") > 0);
  CHECK(slurp(copy / "results2.json") == "\"t_max\"\n");
  // Exactly the output and its marker: no staging folder left in the mount point.
  CHECK(slurp(copy / "listing") == ".arfds-output\nresults.json\nrun1\n");
}

TEST_CASE("an empty existing folder as --out is written inside it", "[output][mount]") {
  // The mount point's code path without a mount: the folder itself is kept (same inode),
  // the output is staged inside it and moved within it, and nothing appears beside it.
  Workspace w;
  w.write("m.yaml", kModel);
  const fs::path out = w.dir / "target";
  fs::create_directories(out);
  const ino_t before = inode(out);
  const auto entries_of = [](const fs::path& d) {
    std::string s;
    for (const auto& e : fs::directory_iterator(d)) s += e.path().filename().string() + "\n";
    return s;
  };
  const std::string beside = entries_of(w.dir);
  ScenarioOptions o;
  o.out_dir = out;
  const auto r = w.run("s.lua", kScript, o);
  REQUIRE(r.exit_code == 0);
  CHECK(inode(out) == before);
  CHECK(entries_of(w.dir) == beside);
  CHECK(slurp(out / "results.json") == "\"t_max\"\n");
  CHECK(slurp(out / ".arfds-output") == "arfds output folder; entries written by arfds:\nresults.json\nrun1\n");
}

TEST_CASE("a full disk while the report's images are written fails the run and leaves no truncated file",
          "[output][disk]") {
  Workspace w;
  w.write("m.yaml", kModel);
  w.write("s.lua", kScript);
  // First without a limit: the sizes of what a complete output holds.
  std::string log;
  const fs::path full = w.dir / "full";
  REQUIRE(sh(run_cmd(w, full, "--images"), log) == 0);
  std::uintmax_t html = 0, largest_image = 0, largest_other = 0;
  for (const auto& e : fs::recursive_directory_iterator(full)) {
    if (!e.is_regular_file()) continue;
    const auto n = e.file_size();
    const auto ext = e.path().extension().string();
    if (ext == ".html") html = n;
    else if (ext == ".png" || ext == ".svg") largest_image = std::max(largest_image, n);
    else largest_other = std::max(largest_other, n);
  }
  INFO("report.html " << html << " B, largest image " << largest_image << " B, others up to " << largest_other << " B");
  if (largest_image == 0) {
    WARN("SKIP: gnuplot (Debian package gnuplot-nox) is not installed: no images to fail");
    return;
  }
  // A file size limit that every run file fits in but the largest image does not (nor
  // report.html, written after the images): writes past it fail with EFBIG (SIGXFSZ
  // ignored), as on a full disk. gnuplot, which writes the images, exits 0 then.
  const std::uintmax_t room = largest_other + 1024;
  REQUIRE(room < largest_image);
  const fs::path out = w.dir / "out";
  const int rc = sh("trap \"\" XFSZ; ulimit -f " + std::to_string((room + 1023) / 1024) + "; " +
                        run_cmd(w, out, "--images"),
                    log);
  INFO(log);
  CHECK(rc != 0);
  CHECK_THAT(log, Contains("error") && Contains("incomplete"));
  CHECK_FALSE(fs::exists(out / "run1" / "plots" / "strip.png"));
  // The run's output was committed before the report; whatever is in the folder now is
  // complete, and no staging or partial file is left.
  REQUIRE(fs::exists(out / "results.json"));
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    INFO(e.path().string());
    CHECK(n.find(".partial") == std::string::npos);
    CHECK(n.find("staging") == std::string::npos);
    if (e.is_regular_file()) CHECK(complete(e.path()));
  }
}
