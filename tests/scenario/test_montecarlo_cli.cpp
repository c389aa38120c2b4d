// `arfds montecarlo` end to end on short orbiter cases: a run re-run alone
// equals its row bit for bit (and equals the same case flown directly with
// ScenarioRun), thread counts and MPI ranks give identical files, an
// interrupted study resumes without redoing finished runs, failures are rows.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <thread>

#include "engine/kernel/diagram.hpp"
#include "engine/host/montecarlo/distribution.hpp"
#include "engine/host/scenario_run.hpp"
#include "montecarlo_test_util.hpp"
#include "scenario_test_util.hpp"

namespace fs = std::filesystem;
using namespace arfds;
using namespace arfds::scenario_test;
using namespace arfds::montecarlo_test;
using Catch::Contains;

#ifndef ARFDS_MPIEXEC
#define ARFDS_MPIEXEC ""
#endif

namespace {

const std::string kModel = std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/orbiter.yaml";

// A study of `t_max` seconds of entry; `extra` adds dispersions.
std::string study(double t_max, const std::string& success = "t_max", const std::string& extra = "") {
  return "local mc = montecarlo\n"
         "local model = arfds.load('" + kModel + "')\n"
         "return {\n"
         "  dispersions = {GCNB = mc.normal(1.0, 0.1), ['atmos.density_scale'] = mc.truncated_normal(1, 0.05, 0.9, 1.1),\n"
         "                 WYRG = mc.uniform(-20, 20), PHIDGIC = mc.choice({-15, -10})" + extra + "},\n"
         "  metrics = {final = {'h_ft', 'V_fps'}, peak = {'qbar_psf'}, peak_abs = {'body.beta_deg'},\n"
         "             time_outside = {alpha_hi = {signal = 'body.alpha_deg', max = 34.26}}},\n"
         "  success = {'" + success + "'},\n"
         "  case = function(c)\n"
         "    local run = model:run{name = c.name, params = c.params}\n"
         "    if c.history then run:record{signals = {'h_ft', 'V_fps'}} end\n"
         "    run:report(c.report)\n"
         "    run:stop_when('impact', {signal = 'h_ft', below = 0})\n"
         "    return run:go(" + std::to_string(t_max) + ")\n"
         "  end,\n"
         "}\n";
}

// A CSV line's fields (RFC 4180 quoting: the failure reasons hold commas).
std::vector<std::string> csv_fields(const std::string& l) {
  std::vector<std::string> v(1);
  bool q = false;
  for (std::size_t i = 0; i < l.size(); ++i) {
    const char c = l[i];
    if (q && c == '"' && i + 1 < l.size() && l[i + 1] == '"') {
      v.back() += '"';
      ++i;
    } else if (c == '"') {
      q = !q;
    } else if (c == ',' && !q) {
      v.emplace_back();
    } else {
      v.back() += c;
    }
  }
  return v;
}

const std::vector<std::string> kResultFiles = {"runs.csv", "runs.json", "summary.json", "histograms.csv", "study.json"};

}  // namespace

TEST_CASE("montecarlo: a run re-run alone equals its row, bit for bit", "[montecarlo]") {
  Dir d;
  write(d.p / "s.lua", study(20));
  std::string o;
  REQUIRE(sh(mc_cmd(d.p / "s.lua", "--runs 6 --seed 99 --jobs 2 --quiet --out " + (d.p / "all").string()), &o) == 0);
  REQUIRE(sh(mc_cmd(d.p / "s.lua", "--runs 6 --seed 99 --only 4 --quiet --out " + (d.p / "one").string()), &o) == 0);
  const auto all = lines(slurp(d.p / "all/runs.csv")), one = lines(slurp(d.p / "one/runs.csv"));
  REQUIRE(all.size() == 7);
  REQUIRE(one.size() == 2);
  CHECK(all[0] == one[0]);
  CHECK(all[5] == one[1]);  // header, runs 0..3, then run 4
  CHECK(split(all[5], ',')[0] == "4");
  // The row's inputs are the draws of (seed 99, run 4), and its outcome is that
  // case flown directly with ScenarioRun: the dispersed values reached the run.
  auto cells = split(all[5], ',');
  REQUIRE(cells[1] == "ok");
  // Columns: run, status, reason, inputs sorted by name, t_s, steps, h_ft, V_fps, ...
  const auto head = split(all[0], ',');
  REQUIRE(head[3] == "GCNB");
  REQUIRE(head[4] == "PHIDGIC");
  REQUIRE(head[5] == "WYRG");
  REQUIRE(head[6] == "atmos.density_scale");
  auto dist = [](mc::Distribution::Kind k, double a, double b, double c = 0, double e = 0) {
    mc::Distribution x;
    x.kind = k;
    if (k == mc::Distribution::Kind::Uniform) {
      x.lo = a;
      x.hi = b;
    } else {
      x.mean = a;
      x.sd = b;
      x.lo = c;
      x.hi = e;
    }
    return x;
  };
  mc::Distribution ch;
  ch.kind = mc::Distribution::Kind::Choice;
  ch.values = {-15, -10};
  const std::vector<mc::Dispersion> ds = {
      {"GCNB", dist(mc::Distribution::Kind::Normal, 1.0, 0.1)},
      {"PHIDGIC", ch},
      {"WYRG", dist(mc::Distribution::Kind::Uniform, -20, 20)},
      {"atmos.density_scale", dist(mc::Distribution::Kind::TruncatedNormal, 1, 0.05, 0.9, 1.1)}};
  const auto in = mc::draw_inputs(ds, 99, 4);
  for (std::size_t i = 0; i < in.size(); ++i) CHECK(std::strtod(cells[3 + i].c_str(), nullptr) == in[i]);
  ScenarioRun run(Diagram::load(kModel), "direct");
  for (std::size_t i = 0; i < in.size(); ++i) run.set(ds[i].name, in[i]);
  run.report({"h_ft", "V_fps"});
  run.stop_when_signal("impact", "h_ft", ScenarioRun::Crossing::Below, 0.0);
  const RunResult r = run.go(20);
  CHECK(std::strtod(cells[7].c_str(), nullptr) == r.t_s);
  CHECK(std::strtod(cells[9].c_str(), nullptr) == r.values[0].second);   // h_ft
  CHECK(std::strtod(cells[10].c_str(), nullptr) == r.values[1].second);  // V_fps
}

TEST_CASE("montecarlo: 1 thread, 2 threads and 2 MPI ranks give identical files", "[montecarlo]") {
  Dir d;
  write(d.p / "s.lua", study(10));
  const std::string args = "--runs 7 --seed 5 --quiet --keep-history 3 --out ";
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "j1").string() + " --jobs 1")) == 0);
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "j2").string() + " --jobs 2")) == 0);
  for (const auto& f : kResultFiles) CHECK(slurp(d.p / "j1" / f) == slurp(d.p / "j2" / f));
  // Only run 3 kept its history; the others' files are gone.
  CHECK(fs::exists(d.p / "j2/history/run000003/record.csv"));
  CHECK(!fs::exists(d.p / "j2/history/run000002"));
  CHECK(!fs::exists(d.p / "j2/.work"));

  const std::string mpirun = ARFDS_MPIEXEC;
  if (mpirun.empty() || ::access(mpirun.c_str(), X_OK) != 0) {
    WARN("SKIPPED: the 2-rank MPI comparison (arfds built without MPI, or no mpirun)");
    return;
  }
  std::string o;
  // -x ASAN_OPTIONS=detect_leaks=0: under the sanitizer build, LeakSanitizer reports
  // OpenMPI's own allocations (in plugins it has unloaded) at exit; ours are checked
  // by every other test.
  const int rc = sh(mpirun + " --allow-run-as-root --oversubscribe -x ASAN_OPTIONS=detect_leaks=0 -n 2 " +
                    mc_cmd(d.p / "s.lua", args + (d.p / "mpi").string() + " --jobs 1"), &o);
  INFO(o);
  REQUIRE(rc == 0);
  for (const auto& f : kResultFiles) CHECK(slurp(d.p / "j1" / f) == slurp(d.p / "mpi" / f));
  // Each rank journaled its own share.
  CHECK(fs::exists(d.p / "mpi/journal/all-rank-0-of-2.tsv"));
  CHECK(fs::exists(d.p / "mpi/journal/all-rank-1-of-2.tsv"));
}

#ifdef ARFDS_MPI_MODULE
// arfds does not link MPI; under a launcher it loads ARFDS_MPI_MODULE from its own folder
// (apps/mpi/load_mpi_backend.cpp). Here a copy of arfds sits in a folder without it.
TEST_CASE("montecarlo: under an MPI launcher, a missing or broken MPI module is one message and exit 1",
          "[montecarlo]") {
  std::string o;
  REQUIRE(sh("ldd " + std::string(ARFDS_BINARY), &o) == 0);
  CHECK(o.find("libmpi") == std::string::npos);
  Dir d;
  write(d.p / "s.lua", study(10));
  fs::copy_file(ARFDS_BINARY, d.p / "arfds");
  const std::string module = (d.p / ARFDS_MPI_MODULE).string();
  auto copy_cmd = [&](const std::string& out) {
    return (d.p / "arfds").string() + " montecarlo " + (d.p / "s.lua").string() +
           " --runs 2 --seed 1 --quiet -P --out " + (d.p / out).string();
  };
  // Without the launcher's variables the copy runs the study: it never looks for the module.
  CHECK(sh(copy_cmd("plain"), &o) == 0);
  CHECK(fs::exists(d.p / "plain/runs.csv"));
  // The launcher's environment, without a launcher: arfds stops before MPI is touched.
  auto refused = [&](const std::string& why) {
    INFO(why << ": " << o);
    CHECK(o.find("MPI backend " + module + " does not load: ") != std::string::npos);
    CHECK(o.find(module) == o.rfind(module));  // the path once, not again in dlerror()'s words
    CHECK(std::count(o.begin(), o.end(), '\n') == 1);
    CHECK(!fs::exists(d.p / "mpi"));
  };
  CHECK(sh("OMPI_COMM_WORLD_SIZE=1 " + copy_cmd("mpi"), &o) == 1);
  refused("missing");
  write(module, "not a shared library\n");
  CHECK(sh("OMPI_COMM_WORLD_SIZE=1 " + copy_cmd("mpi"), &o) == 1);
  refused("not a library");
}
#endif

// A case stuck in C code on rank 1 (runs are dealt round robin: 0 and 2 to rank 0, 1 to
// rank 1). Rank 1 writes it as a failed row, which rank 0 gathers; rank 1 ends MPI
// (MPI_Finalize waits for every rank) and exits 1; rank 0 writes every file whole.
TEST_CASE("montecarlo: a case stuck in C code on one MPI rank leaves the study's files whole",
          "[montecarlo][limits]") {
  const std::string mpirun = ARFDS_MPIEXEC;
  if (mpirun.empty() || ::access(mpirun.c_str(), X_OK) != 0) {
    WARN("SKIPPED: arfds built without MPI, or no mpirun");
    return;
  }
  Dir d;
  write_limit_study(d.p, stuck_case(1));
  std::string o;
  const int rc = sh("timeout -s KILL 120 " + mpirun + " --allow-run-as-root --oversubscribe -x ASAN_OPTIONS=detect_leaks=0 -n 2 " +
                        mc_cmd(d.p / "study.lua", "--runs 3 --seed 1 --jobs 1 --case-time-limit 1 --quiet --out " +
                                                      (d.p / "mc").string()),
                    &o);
  INFO(o);
  CHECK(rc == 1);
  CHECK_THAT(o, Contains("run000001") && Contains("process ends"));
  CHECK_THAT(slurp(d.p / "mc" / "runs.csv"), Contains("1,fail,\"error: time limit of 1 s reached: stuck in C code"));
  check_limit_study_written(d.p / "mc");
  CHECK(fs::exists(d.p / "mc" / "report.html"));
  if (o.find("not found (Debian package gnuplot-nox)") == std::string::npos)
    for (const char* f : {"hist_y.png", "hist_y.svg", "hist_t_s.svg"}) CHECK(fs::exists(d.p / "mc" / "plots" / f));
}

TEST_CASE("montecarlo: shards merged equal the whole study", "[montecarlo]") {
  Dir d;
  write(d.p / "s.lua", study(10));
  const std::string args = "--runs 5 --seed 8 --quiet --out ";
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "whole").string())) == 0);
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "a").string() + " --shard 1/2")) == 0);
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "b").string() + " --shard 2/2")) == 0);
  CHECK(lines(slurp(d.p / "a/runs.csv")).size() == 4);  // runs 0, 2, 4
  REQUIRE(sh(std::string(ARFDS_BINARY) + " montecarlo-merge " + (d.p / "a").string() + " " + (d.p / "b").string() +
             " --out " + (d.p / "m").string()) == 0);
  for (const auto& f : kResultFiles) CHECK(slurp(d.p / "whole" / f) == slurp(d.p / "m" / f));
  // A different study is not merged.
  write(d.p / "t.lua", study(11));
  REQUIRE(sh(mc_cmd(d.p / "t.lua", args + (d.p / "c").string())) == 0);
  std::string o;
  CHECK(sh(std::string(ARFDS_BINARY) + " montecarlo-merge " + (d.p / "a").string() + " " + (d.p / "c").string() +
               " --out " + (d.p / "m2").string(), &o) == 3);
  CHECK(o.find("different study") != std::string::npos);
}

TEST_CASE("montecarlo: an interrupted study resumes without redoing finished runs", "[montecarlo]") {
  Dir d;
  write(d.p / "s.lua", study(150));
  const std::string args = " --runs 24 --seed 3 --jobs 2 --quiet --out ";
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + (d.p / "ref").string())) == 0);

  // Killed (SIGKILL) once a few rows are in the journal.
  const fs::path out = d.p / "killed";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(ARFDS_BINARY, ARFDS_BINARY, "montecarlo", (d.p / "s.lua").c_str(), "--runs", "24", "--seed", "3",
            "--jobs", "2", "--quiet", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const fs::path journal = out / "journal/all.tsv";
  const auto t0 = std::chrono::steady_clock::now();
  while (lines(slurp(journal)).size() < 4 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int st = 0;
  ::waitpid(pid, &st, 0);
  const std::size_t kept = lines(slurp(journal)).size();
  REQUIRE(kept >= 4);
  REQUIRE(kept < 24);  // killed before the end
  CHECK(!fs::exists(out / "runs.csv"));  // no half study passed off as results
  // A torn last line, as a write cut short would leave.
  { std::ofstream(journal, std::ios::app) << "R\t23\tok\tt_max\t1"; }

  std::string o;
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + out.string()), &o) == 0);
  CHECK(o.find("ran " + std::to_string(24 - kept) + " now, " + std::to_string(kept) + " from the journal") !=
        std::string::npos);
  for (const auto& f : kResultFiles) CHECK(slurp(d.p / "ref" / f) == slurp(out / f));
  // Resuming a finished study runs nothing.
  REQUIRE(sh(mc_cmd(d.p / "s.lua", args + out.string()), &o) == 0);
  CHECK(o.find("ran 0 now, 24 from the journal") != std::string::npos);
  // Another seed in the same folder is refused.
  CHECK(sh(mc_cmd(d.p / "s.lua", " --runs 24 --seed 4 --quiet --out " + out.string()), &o) == 3);
}

TEST_CASE("montecarlo: failures are recorded with their reason and do not stop the study", "[montecarlo]") {
  Dir d;
  // Cm scaled by 10^8: the pitch loop diverges within a second (10^6 tumbles for tens of
  // seconds and reaches NaN or not depending on rounding) (a NaN, caught as a RunError
  // naming the block); zero weight is refused at run start. Both are rows, not the end.
  write(d.p / "nan.lua", study(60, "t_max", ", GCM = mc.choice({1, 1e8}), WEIGHT = mc.choice({182986, 182986, 0})"));
  REQUIRE(sh(mc_cmd(d.p / "nan.lua", "--runs 10 --seed 1 --quiet --out " + (d.p / "nan").string())) == 0);
  const auto rows = lines(slurp(d.p / "nan/runs.csv"));
  REQUIRE(rows.size() == 11);
  const auto head = csv_fields(rows[0]);
  auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), n) - head.begin());
  };
  int failed = 0, diverged = 0, massless = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto c = csv_fields(rows[i]);
    REQUIRE(c.size() == head.size());
    const bool zero = c[col("WEIGHT")] == "0", big = c[col("GCM")] == "100000000";
    CHECK(c[1] == (zero || big ? "fail" : "ok"));
    if (zero) {
      ++massless;
      CHECK(c[2].find("mass must be positive") != std::string::npos);
    } else if (big) {
      ++diverged;
      CHECK(c[2].rfind("error:", 0) == 0);
      CHECK(c[2].find("nan, produced by block") != std::string::npos);
      // The peaks up to the divergence are kept.
      CHECK(std::isfinite(std::strtod(c[col("peak:qbar_psf")].c_str(), nullptr)));
      CHECK(c[col("h_ft")] == "nan");
    }
    failed += zero || big;
  }
  CHECK(diverged > 0);
  CHECK(massless > 0);
  CHECK(failed < 10);
  const std::string summary = slurp(d.p / "nan/summary.json");
  CHECK(summary.find("\"failures\": " + std::to_string(failed)) != std::string::npos);

  // A time limit shorter than the flight: the interface is never reached.
  write(d.p / "short.lua", study(5, "interface"));
  REQUIRE(sh(mc_cmd(d.p / "short.lua", "--runs 3 --seed 1 --quiet --out " + (d.p / "short").string())) == 0);
  const auto short_rows = lines(slurp(d.p / "short/runs.csv"));
  REQUIRE(short_rows.size() == 4);
  for (std::size_t i = 1; i < short_rows.size(); ++i) CHECK(csv_fields(short_rows[i])[2] == "stop: t_max");
  CHECK(slurp(d.p / "short/summary.json").find("\"stop: t_max\": 3") != std::string::npos);
}

TEST_CASE("montecarlo: bad studies give one clear error and exit 3", "[montecarlo]") {
  Dir d;
  std::string o;
  write(d.p / "unknown.lua", study(5, "t_max", ", GCXX = mc.normal(1, 0.1)"));
  CHECK(sh(mc_cmd(d.p / "unknown.lua", "--runs 2 --seed 1 --out " + (d.p / "u").string()), &o) == 3);
  CHECK(o.find("dispersion 'GCXX'") != std::string::npos);
  write(d.p / "badsd.lua", study(5, "t_max", ", GCL = mc.normal(1, -0.1)"));
  CHECK(sh(mc_cmd(d.p / "badsd.lua", "--runs 2 --seed 1 --out " + (d.p / "b").string()), &o) == 3);
  CHECK(o.find("sd >= 0") != std::string::npos);
  CHECK(!fs::exists(d.p / "b/runs.csv"));
  CHECK(sh(mc_cmd(d.p / "badsd.lua", "--runs 2"), &o) == 2);
}
