// `arfds montecarlo` (a dispersion study) and `arfds montecarlo-merge` (the
// shards of one into its result files). docs/montecarlo.md.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "engine/host/montecarlo/distributed.hpp"
#include "engine/host/montecarlo/case_runner.hpp"
#include "engine/host/montecarlo/driver.hpp"
#include "report/src/study_report.hpp"

namespace fs = std::filesystem;
using namespace arfds;

namespace {

constexpr int kUsage = 2;
// More runs than this is a typo (2^32 + 1 once allocated 4 GB before failing).
constexpr std::uint64_t kMaxRuns = 10'000'000;

const char* kHelp =
    "usage: arfds montecarlo SCENARIO.lua --runs N --seed S [--jobs J] [--only K,...]\n"
    "                        [--shard i/N] [--keep-history K,...] [--out DIR] [--quiet]\n"
    "                        [--case-time-limit S] [--no-plot | --no-images]\n"
    "\n"
    "Run a dispersion study (docs/montecarlo.md): the scenario returns a study table\n"
    "with its dispersions, metrics, success stop reasons and a case function. Run K's\n"
    "inputs come from (S, K) alone, so --only K reproduces it bit for bit.\n"
    "\n"
    "  -n, --runs N           number of runs (indices 0 .. N-1; at most 10^7)\n"
    "  -S, --seed S           study seed (unsigned 64-bit)\n"
    "  -j, --jobs J           worker threads (default: hardware threads)\n"
    "      --only K,...       re-run just these runs (always recomputed)\n"
    "      --shard i/N        run indices k with k mod N = i-1 (i = 1..N), for batch\n"
    "                         schedulers; combine with `arfds montecarlo-merge`\n"
    "      --keep-history K,...  keep these runs' time histories (DIR/history/runK)\n"
    "      --case-time-limit S  wall clock per run, seconds (default 600; 0 = none);\n"
    "                         a run past it is a failed row, the study goes on\n"
    "  -o, --out DIR          study folder (default ./out/<scenario>-mc); an interrupted\n"
    "                         study resumes there without redoing finished runs\n"
    "  -q, --quiet            no progress line; the script's print() silenced\n"
    "  -P, --no-plot          no study report (report.html, plots/, the kept runs' reports)\n"
    "      --no-images        the study report without its gnuplot images (plots/)\n"
    "\n"
    "Under `mpirun -n K arfds montecarlo ...` the runs are spread over the ranks and\n"
    "rank 0 writes the same files. Output: runs.csv, runs.json, summary.json,\n"
    "histograms.csv, study.json, journal/, and the study report: report.html\n"
    "(statistics, failures, histograms, scatter plots, correlations) and\n"
    "plots/*.png, *.svg. Failed runs are rows, not errors: exit 0\n"
    "unless the study itself cannot run (1) or its input is wrong (3); 2 usage.\n"
    "A run still in C code (a backtracking string.find) 1-5 s past --case-time-limit\n"
    "is a failed row too, but its thread cannot be stopped: once the rest are done\n"
    "and the files written, the process exits 1.\n";

const char* kMergeHelp =
    "usage: arfds montecarlo-merge DIR... [--out OUT] [--no-plot | --no-images] [--quiet]\n"
    "\n"
    "Merge the rows of one study's shards (folders written by `arfds montecarlo\n"
    "--shard i/N`, or one folder they shared) into runs.csv, runs.json, summary.json\n"
    "and histograms.csv in OUT (default: the first DIR), and write the study report\n"
    "there (report.html, plots/; --no-plot: none, --no-images: no plots/).\n";

bool parse_u64(const char* s, std::uint64_t& v) {
  if (!s || !*s || *s == '-') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long x = std::strtoull(s, &end, 10);
  if (*end || errno) return false;
  v = x;
  return true;
}

bool parse_list(const std::string& s, std::vector<std::uint64_t>& v) {
  std::size_t a = 0;
  for (;;) {
    const std::size_t b = s.find(',', a);
    std::uint64_t k;
    if (!parse_u64(s.substr(a, b == std::string::npos ? std::string::npos : b - a).c_str(), k)) return false;
    v.push_back(k);
    if (b == std::string::npos) return true;
    a = b + 1;
  }
}

int usage(const std::string& msg, const char* help) {
  std::fprintf(stderr, "arfds: %s\n\n%s", msg.c_str(), help);
  return kUsage;
}

struct PlotOptions {
  bool plot = true, images = true, quiet = false;
};

int finish(const mc::StudyOutcome& r, const fs::path& dir, const PlotOptions& p, int rank) {
  if (r.exit_code != 0) {
    if (rank == 0) std::fprintf(stderr, "%s\n", r.error.c_str());
    return r.exit_code;
  }
  if (rank != 0) return 0;
  std::printf("montecarlo: %llu rows (%s), %llu failed; ran %llu now, %llu from the journal; %.2f s\n",
              static_cast<unsigned long long>(r.rows), r.complete ? "complete" : "incomplete",
              static_cast<unsigned long long>(r.failures), static_cast<unsigned long long>(r.ran),
              static_cast<unsigned long long>(r.resumed), r.wall_s);
  std::fflush(stdout);
  // The study report (docs/montecarlo.md), as `arfds run` writes each run's: a
  // report that cannot be written is said on stderr; the study's results stand.
  if (p.plot) {
    try {
      arfds::report::StudyReportOptions ro;
      ro.images = p.images;
      ro.quiet = p.quiet;
      arfds::report::write_study_report(dir, ro);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
    }
  }
  return 0;
}

int cmd_montecarlo(int argc, char** argv) {
  mc::StudyOptions o;
  PlotOptions plot;
  bool have_runs = false, have_seed = false;
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= argc) return false;
      into = argv[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "-n" || a == "--runs") {
      if (!value(v) || !parse_u64(v.c_str(), o.runs) || o.runs == 0 || o.runs > kMaxRuns)
        return usage("--runs takes a count from 1 to " + std::to_string(kMaxRuns), kHelp);
      have_runs = true;
    } else if (a == "-S" || a == "--seed") {
      if (!value(v) || !parse_u64(v.c_str(), o.seed)) return usage("--seed takes an unsigned integer", kHelp);
      have_seed = true;
    } else if (a == "-j" || a == "--jobs") {
      std::uint64_t j;
      if (!value(v) || !parse_u64(v.c_str(), j) || j == 0 || j > 4096) return usage("--jobs takes 1..4096", kHelp);
      o.jobs = static_cast<unsigned>(j);
    } else if (a == "--only") {
      if (!value(v) || !parse_list(v, o.only)) return usage("--only takes run indices K,L,...", kHelp);
    } else if (a == "--keep-history") {
      std::vector<std::uint64_t> ks;
      if (!value(v) || !parse_list(v, ks)) return usage("--keep-history takes run indices K,L,...", kHelp);
      o.keep_history.insert(ks.begin(), ks.end());
    } else if (a == "--case-time-limit") {
      char* end = nullptr;
      const double s = value(v) ? std::strtod(v.c_str(), &end) : -1.0;
      if (v.empty() || !end || *end || !(s >= 0.0) || !std::isfinite(s))
        return usage("--case-time-limit takes seconds >= 0 (0 = none)", kHelp);
      o.case_time_limit_s = s;
    } else if (a == "--shard") {
      std::uint64_t si, sn;
      const auto slash = value(v) ? v.find('/') : std::string::npos;
      if (slash == std::string::npos || !parse_u64(v.substr(0, slash).c_str(), si) ||
          !parse_u64(v.substr(slash + 1).c_str(), sn) || sn == 0 || si == 0 || si > sn || sn > 1000000)
        return usage("--shard takes i/N with 1 <= i <= N", kHelp);
      o.shard_i = static_cast<unsigned>(si);
      o.shard_n = static_cast<unsigned>(sn);
    } else if (a == "-o" || a == "--out") {
      if (!value(v)) return usage("--out takes a folder", kHelp);
      o.out_dir = v;
    } else if (a == "-q" || a == "--quiet") {
      o.quiet = true;
      plot.quiet = true;
    } else if (a == "-P" || a == "--no-plot") {
      plot.plot = false;
    } else if (a == "--no-images") {
      plot.images = false;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'", kHelp);
    } else {
      pos.push_back(a);
    }
  }
  if (pos.size() != 1) return usage("give one scenario file", kHelp);
  if (!have_runs || !have_seed) return usage("--runs and --seed are required", kHelp);
  for (std::size_t i = 0; i < o.only.size(); ++i) {
    const auto k = o.only[i];
    if (k >= o.runs) return usage("--only " + std::to_string(k) + ": runs are 0.." + std::to_string(o.runs - 1), kHelp);
    if (std::find(o.only.begin(), o.only.begin() + static_cast<std::ptrdiff_t>(i), k) != o.only.begin() + static_cast<std::ptrdiff_t>(i))
      return usage("--only lists run " + std::to_string(k) + " more than once", kHelp);
  }
  for (auto k : o.keep_history)
    if (k >= o.runs)
      return usage("--keep-history " + std::to_string(k) + ": runs are 0.." + std::to_string(o.runs - 1), kHelp);
  if (!o.only.empty() && o.shard_n) return usage("--only and --shard do not go together", kHelp);
  o.script = pos[0];
  if (o.out_dir.empty()) o.out_dir = fs::path("out") / (fs::path(o.script).stem().string() + "-mc");
  o.progress = !o.quiet && ::isatty(2);

  // Under mpirun, with the MPI backend built (apps/mpi/): spread over the ranks.
  std::unique_ptr<mc::Distributed> dist;
  if (mc::launched_by_mpi()) {
    if (!mc::distributed_factory()) {
      std::fprintf(stderr, "arfds: started by an MPI launcher, but this arfds was built without MPI\n");
      return 1;
    }
    dist = mc::distributed_factory()(&argc, &argv);
    if (!dist) return 1;  // the backend did not load; the factory said why
    if (dist->size() > 1 && o.shard_n) {
      std::fprintf(stderr, "arfds: --shard and MPI ranks do not go together\n");
      return kUsage;
    }
    if (dist->rank() != 0) o.progress = false;
  }
  const auto r = mc::run_study(o, dist.get());
  const int rc = finish(r, fs::absolute(o.out_dir).lexically_normal(), plot, dist ? dist->rank() : 0);
  if (!r.stuck.empty()) {
    // Their threads cannot be stopped: the rows and files are written, so end here.
    std::string names;
    for (std::size_t i = 0; i < r.stuck.size() && i < 10; ++i) names += (i ? ", " : "") + mc::run_name(r.stuck[i]);
    if (r.stuck.size() > 10) names += ", ...";
    std::fprintf(stderr,
                 "arfds: montecarlo: %zu case(s) still running in C code past --case-time-limit (%s): "
                 "written as failed rows (a resume does not run them again); the process ends without "
                 "waiting for them (exit 1)\n",
                 r.stuck.size(), names.c_str());
    std::fflush(stdout);
    std::fflush(stderr);
    // MPI_Finalize first (the stuck thread makes no MPI call): it waits for every rank, so
    // rank 0 has written the files before this rank leaves, and the launcher sees a rank
    // that ended properly rather than one that died, which it answers by killing the rest.
    dist.reset();
    ::_exit(rc != 0 ? rc : 1);
  }
  return rc;
}

int cmd_merge(int argc, char** argv) {
  std::vector<fs::path> dirs;
  fs::path out;
  PlotOptions plot;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::fputs(kMergeHelp, stdout);
      return 0;
    } else if (a == "-o" || a == "--out") {
      if (i + 1 >= argc) return usage("--out takes a folder", kMergeHelp);
      out = argv[++i];
    } else if (a == "-P" || a == "--no-plot") {
      plot.plot = false;
    } else if (a == "--no-images") {
      plot.images = false;
    } else if (a == "-q" || a == "--quiet") {
      plot.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'", kMergeHelp);
    } else {
      dirs.emplace_back(a);
    }
  }
  if (dirs.empty()) return usage("give at least one study folder", kMergeHelp);
  if (out.empty()) out = dirs[0];
  return finish(mc::merge_studies(dirs, out), out, plot, 0);
}

const app::CommandRegistrar reg_mc{"montecarlo", "run a dispersion study (threads, MPI ranks or shards)",
                                   &cmd_montecarlo};
const app::CommandRegistrar reg_merge{"montecarlo-merge", "merge the shards of a dispersion study",
                                      &cmd_merge};

}  // namespace
