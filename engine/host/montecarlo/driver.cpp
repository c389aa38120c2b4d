#include "engine/host/montecarlo/driver.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/error.hpp"
#include "engine/host/montecarlo/case_runner.hpp"
#include "engine/host/recorder.hpp"
#include "engine/host/scenario_host.hpp"
#include "engine/host/wall_clock.hpp"

namespace arfds::mc {

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// study.json: what makes two runs of the study the same study. The column
// names are on the second line so that merge can read them back.
struct Identity {
  std::string json;
  Columns cols;
  std::uint64_t runs = 0, seed = 0;
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "\t" : "") + v[i];
  return s;
}

Identity identity(const fs::path& script, const StudySpec& spec, std::uint64_t runs, std::uint64_t seed) {
  Identity id;
  id.cols.inputs = spec.input_columns();
  id.cols.metrics = spec.metric_columns();
  id.cols.input_units = spec.input_units;
  id.cols.metric_units = spec.metric_units;
  id.runs = runs;
  id.seed = seed;
  char h[32];
  std::snprintf(h, sizeof h, "%016llx", static_cast<unsigned long long>(fnv1a_file(script)));
  id.json = "{\"scenario\": " + json::quote(fs::canonical(script).string()) + ", \"scenario_fnv1a\": \"" + h +
            "\", \"seed\": " + std::to_string(seed) + ", \"runs\": " + std::to_string(runs) +
            ", \"engine_version\": " + json::quote(ARFDS_VERSION) + ", \"study\": " + spec.to_json() +
            "}\n";
  return id;
}

// study.columns: seed, runs, then the input and metric names, then their
// units (one per name, "" for none), tab separated.
std::string columns_text(const Identity& id) {
  return std::to_string(id.seed) + "\t" + std::to_string(id.runs) + "\n" + join(id.cols.inputs) + "\n" +
         join(id.cols.metrics) + "\n" + join(id.cols.input_units) + "\n" + join(id.cols.metric_units) + "\n";
}

bool read_columns(const fs::path& dir, Identity& id) {
  std::ifstream in(dir / "study.columns");
  std::string l1, l2, l3;
  if (!std::getline(in, l1) || !std::getline(in, l2) || !std::getline(in, l3)) return false;
  const auto f = split_tabs(l1);
  if (f.size() != 2) return false;
  id.seed = std::stoull(f[0]);
  id.runs = std::stoull(f[1]);
  id.cols.inputs = split_tabs(l2);
  id.cols.metrics = split_tabs(l3);
  std::string l4, l5;
  if (std::getline(in, l4) && std::getline(in, l5)) {
    id.cols.input_units = split_units(l4, id.cols.inputs.size());
    id.cols.metric_units = split_units(l5, id.cols.metrics.size());
  }
  id.json = slurp(dir / "study.json");
  return true;
}

void write_text(const fs::path& p, const std::string& s) {
  AtomicFile f(p);
  f.write(s);
  f.commit();
}

// A folder we may write a study into: new, empty, or an earlier study.
bool usable_dir(const fs::path& d) {
  std::error_code ec;
  if (!fs::exists(d, ec)) return true;
  if (!fs::is_directory(d, ec)) return false;
  return fs::is_empty(d, ec) || fs::exists(d / "study.json", ec);
}

std::vector<Row> sorted_rows(const std::map<std::uint64_t, Row>& m) {
  std::vector<Row> v;
  v.reserve(m.size());
  for (const auto& [k, r] : m) v.push_back(r);
  return v;
}

// A worker thread's current case, read by the watchdog (under Pool::m).
struct Slot {
  bool busy = false, abandoned = false;
  std::uint64_t k = 0;
  std::chrono::steady_clock::time_point since;
};

// What the worker threads share, on the heap: a worker stuck in C code that never returns
// to Lua cannot be stopped, only abandoned, and its thread holds this (and its Lua state)
// alive after run_study returns; the process then ends (StudyOutcome::stuck).
struct Pool {
  fs::path script, work, dir;
  std::uint64_t seed = 0;
  std::set<std::uint64_t> keep_history;
  double case_time_limit_s = 0.0;
  bool progress = false;
  std::function<bool()> cancelled;  // Ctrl-C from a front end (Python); checked between steps and cases
  std::chrono::steady_clock::time_point wall0;
  StudySpec spec;
  ModelMap models;
  std::unique_ptr<CaseRunner> probe;  // worker 0's runner (it loaded the models)
  std::vector<std::uint64_t> pending;
  std::atomic<std::size_t> next{0};
  Journal journal;
  std::mutex m;  // guards everything below
  std::condition_variable cv;
  std::vector<std::unique_ptr<Slot>> slots;
  std::size_t live = 0;  // workers neither finished nor abandoned
  std::map<std::uint64_t, Row> mine;
  std::size_t finished = 0, failures = 0;
  std::string worker_error;

  void record(Row row) {
    journal.append(row);  // durable: a resume takes the row and does not run the case again
    std::lock_guard<std::mutex> g(m);
    if (!row.ok) ++failures;
    mine.emplace(row.run, std::move(row));
    const std::size_t n = ++finished;
    if (progress && (n % 10 == 0 || n == pending.size())) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      // Remaining: the mean time per run so far times the runs left.
      const double left = s / static_cast<double>(n) * static_cast<double>(pending.size() - n);
      std::fprintf(stderr, "\rmontecarlo: %zu/%zu runs, %zu failed, %.1f s elapsed, %.1f s remaining  ", n,
                   pending.size(), failures, s, left);
    }
  }
};

// Seconds past a case's time limit before the watchdog gives it up: 5 s
// (kWatchdogGraceSeconds), less for limits under 5 s, never under 1 s.
double watchdog_grace_seconds(double limit_s) { return std::min(kWatchdogGraceSeconds, std::max(1.0, limit_s)); }

// Worker `w`: cases from P->pending until none are left. Worker 0 uses the probe's runner.
void work_cases(std::shared_ptr<Pool> P, unsigned w, Slot* slot) {
  try {
    std::unique_ptr<CaseRunner> own;
    CaseRunner* r = P->probe.get();
    if (w > 0) {
      own = std::make_unique<CaseRunner>(P->script, P->work / ("w" + std::to_string(w)), P->models, true);
      own->set_case_time_limit(P->case_time_limit_s);
      own->set_cancel(P->cancelled);
      r = own.get();
    }
    for (;;) {
      const std::size_t i = P->next++;
      if (i >= P->pending.size() || (P->cancelled && P->cancelled())) break;
      const std::uint64_t k = P->pending[i];
      {
        std::lock_guard<std::mutex> g(P->m);
        slot->busy = true;
        slot->k = k;
        slot->since = std::chrono::steady_clock::now();
      }
      const fs::path hist = P->keep_history.count(k) ? P->dir / "history" / run_name(k) : fs::path();
      Row row = r->run(P->spec, P->seed, k, hist);
      {
        std::lock_guard<std::mutex> g(P->m);
        if (slot->abandoned) return;  // the watchdog wrote this case's row
        slot->busy = false;
      }
      if (P->cancelled && P->cancelled()) break;  // a case cut short is no result
      P->record(std::move(row));
    }
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> g(P->m);
    if (slot->abandoned) return;
    if (P->worker_error.empty()) P->worker_error = e.what();
    P->next = P->pending.size();  // stop the others at their next case
  }
  {
    std::lock_guard<std::mutex> g(P->m);
    --P->live;
  }
  P->cv.notify_all();
}

}  // namespace

StudyOutcome run_study(const StudyOptions& o, Distributed* dist) {
  StudyOutcome out;
  const auto wall0 = std::chrono::steady_clock::now();
  const int rank = dist ? dist->rank() : 0, nranks = dist ? dist->size() : 1;
  const fs::path dir = fs::absolute(o.out_dir).lexically_normal();
  // Every rank must agree on success before anyone writes results.
  auto fail_all = [&](int code, const std::string& msg) {
    out.exit_code = code;
    out.error = msg;
    return out;
  };
  int local_err = 0;
  std::string local_msg;
  // Rank 0 alone judges the folder (the others would race with its writes).
  if (rank == 0 && !usable_dir(dir)) {
    local_err = 3;
    local_msg = dir.string() + ": error: folder exists and is not a Monte Carlo study (no study.json); refusing to use it";
  }
  // --only writes result files holding just its runs: never over a whole study's.
  std::error_code dec;
  if (!local_err && !o.only.empty() && fs::is_directory(dir / "journal", dec))
    for (const auto& e : fs::directory_iterator(dir / "journal", dec))
      if (e.path().filename().string().rfind("only", 0) != 0) {
        local_err = 3;
        local_msg = dir.string() + ": error: this folder holds a study's runs; give --only its own --out";
        break;
      }
  if (dist && dist->max(local_err)) return fail_all(local_err ? local_err : 1, local_msg);
  if (local_err) return fail_all(local_err, local_msg);

  std::string tag;
  if (!o.only.empty()) tag = "only";
  else if (o.shard_n) tag = "shard-" + std::to_string(o.shard_i) + "-of-" + std::to_string(o.shard_n);
  else tag = "all";
  if (nranks > 1) tag += "-rank-" + std::to_string(rank) + "-of-" + std::to_string(nranks);
  const fs::path work = dir / ".work" / (tag + "-" + std::to_string(::getpid()));

  // The probe: worker 0, which loads the diagrams the other workers share.
  std::unique_ptr<CaseRunner> probe;
  StudySpec spec;
  Identity id;
  try {
    fs::create_directories(dir);
    probe = std::make_unique<CaseRunner>(o.script, work / "w0", ModelMap{}, o.quiet);
    probe->set_case_time_limit(o.case_time_limit_s);
    probe->set_cancel(o.cancelled);
    spec = probe->read_spec();
    id = identity(o.script, spec, o.runs, o.seed);
    if (fs::exists(dir / "study.json")) {
      if (slurp(dir / "study.json") != id.json)
        throw StudyLoadError(dir.string() +
                                 ": error: this folder holds a different study (scenario, seed, runs or "
                                 "dispersions changed); use another --out",
                             3);
    }
  } catch (const StudyLoadError& e) {
    local_err = e.exit_code;
    local_msg = e.what();
  } catch (const std::exception& e) {
    local_err = 1;
    local_msg = e.what();
  }
  if (dist && dist->max(local_err)) {
    std::error_code ec;
    fs::remove_all(work, ec);
    return fail_all(local_err ? local_err : 1, local_msg.empty() ? "another rank failed to load the study" : local_msg);
  }
  if (local_err) {
    std::error_code ec;
    fs::remove_all(work, ec);
    return fail_all(local_err, local_msg);
  }
  if (rank == 0) {
    write_text(dir / "study.json", id.json);
    write_text(dir / "study.columns", columns_text(id));
  }
  const std::size_t ncols = id.cols.size();

  // What is left to do, and this rank's share.
  std::vector<std::uint64_t> selection;
  if (!o.only.empty()) {
    selection = o.only;
  } else {
    for (std::uint64_t k = 0; k < o.runs; ++k)
      if (!o.shard_n || k % o.shard_n == o.shard_i - 1) selection.push_back(k);
  }
  // Rows finished earlier: rank 0 reads the journals and tells the others, so
  // that every rank deals the remaining runs from the same list.
  std::map<std::uint64_t, Row> done;
  if (o.only.empty() && rank == 0) done = read_journals(dir, ncols, o.runs);
  if (o.only.empty() && dist && nranks > 1) {
    std::string text;
    for (const auto& [k, r] : done) text += row_to_line(r);
    text = dist->broadcast(text);
    if (rank != 0) {
      std::size_t a = 0;
      for (std::size_t b; (b = text.find('\n', a)) != std::string::npos; a = b + 1) {
        Row r;
        if (line_to_row(text.substr(a, b - a), ncols, o.runs, r)) done.emplace(r.run, std::move(r));
      }
    }
  }
  std::vector<std::uint64_t> pending;
  std::size_t pos = 0;
  for (std::uint64_t k : selection) {
    if (done.count(k)) {
      ++out.resumed;
      continue;
    }
    if (pos++ % static_cast<std::size_t>(nranks) == static_cast<std::size_t>(rank)) pending.push_back(k);
  }
  if (rank != 0) out.resumed = 0;

  auto P = std::make_shared<Pool>();
  P->script = o.script;
  P->work = work;
  P->dir = dir;
  P->seed = o.seed;
  P->keep_history = o.keep_history;
  P->case_time_limit_s = o.case_time_limit_s;
  P->progress = o.progress;
  P->cancelled = o.cancelled;
  P->wall0 = wall0;
  P->spec = spec;
  P->models = probe->models();
  P->probe = std::move(probe);
  P->pending = std::move(pending);
  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, P->pending.size())));
  std::vector<std::uint64_t> stuck;
  try {
    P->journal.open(dir / "journal" / (tag + ".tsv"));
    std::vector<std::thread> threads;
    std::unique_lock<std::mutex> lk(P->m);
    auto spawn = [&](unsigned w) {
      P->slots.push_back(std::make_unique<Slot>());
      ++P->live;
      threads.emplace_back(work_cases, P, w, P->slots.back().get());
    };
    for (unsigned w = 0; w < jobs; ++w) spawn(w);
    unsigned next_worker = jobs;
    // The watchdog: a case still running `grace` past its time limit is stuck in C code
    // that never returns to Lua (the hook and run:go end every other case at the limit).
    // Its row is written as a failure, its thread abandoned, and a new worker takes its
    // place; the process ends once the rest are done (StudyOutcome::stuck).
    const double limit = o.case_time_limit_s;
    const auto after = wall_seconds(limit + watchdog_grace_seconds(limit));
    while (P->live > 0) {
      if (limit <= 0.0) {
        P->cv.wait(lk);
        continue;
      }
      P->cv.wait_for(lk, std::chrono::milliseconds(100));
      const auto now = std::chrono::steady_clock::now();
      for (std::size_t s = 0; s < P->slots.size(); ++s) {
        Slot& sl = *P->slots[s];
        if (!sl.busy || sl.abandoned || now < sl.since + after) continue;
        sl.abandoned = true;
        --P->live;
        stuck.push_back(sl.k);
        Row row;
        row.run = sl.k;
        row.ok = false;
        row.reason = "error: " + time_limit_message(limit) + ": stuck in C code (string.find?) that does not return to Lua, " +
                     format_double(watchdog_grace_seconds(limit)) + " s past the limit; the case was abandoned";
        row.values = draw_inputs(P->spec.dispersions, P->seed, sl.k);
        row.values.resize(ncols, std::nan(""));
        lk.unlock();
        P->record(std::move(row));
        lk.lock();
        if (P->next < P->pending.size() && P->worker_error.empty()) spawn(next_worker++);
      }
    }
    lk.unlock();
    for (std::size_t s = 0; s < threads.size(); ++s) {
      if (P->slots[s]->abandoned) threads[s].detach();  // it keeps P alive
      else threads[s].join();
    }
    if (o.progress && !P->pending.empty()) std::fprintf(stderr, "\n");
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> g(P->m);
    P->worker_error = e.what();
  }
  std::string worker_error;
  std::map<std::uint64_t, Row> mine;
  std::size_t finished = 0;
  {
    std::lock_guard<std::mutex> g(P->m);
    worker_error = P->worker_error;
    finished = P->finished;
    mine = P->mine;
  }
  if (stuck.empty()) P->probe.reset();  // else the abandoned thread may be using it
  {
    std::error_code ec;
    fs::remove_all(work, ec);
    fs::remove(dir / ".work", ec);  // only when empty (other processes may be working)
  }
  std::sort(stuck.begin(), stuck.end());
  out.stuck = stuck;
  out.ran = finished;
  if (o.cancelled && o.cancelled()) return fail_all(130, "interrupted");
  local_err = worker_error.empty() ? 0 : 1;
  if (dist && dist->max(local_err)) return fail_all(1, worker_error.empty() ? "another rank failed" : worker_error);
  if (local_err) return fail_all(1, worker_error);

  // Rank 0 gathers every rank's rows (no shared file system needed) and adds
  // the rows finished earlier (the journal), then writes the result files.
  std::map<std::uint64_t, Row> all = o.only.empty() ? done : std::map<std::uint64_t, Row>{};
  if (dist && nranks > 1) {
    std::string text;
    for (const auto& [k, r] : mine) text += row_to_line(r);
    const auto parts = dist->gather(text);
    for (const auto& part : parts) {
      std::size_t a = 0;
      for (std::size_t b; (b = part.find('\n', a)) != std::string::npos; a = b + 1) {
        Row r;
        if (line_to_row(part.substr(a, b - a), ncols, o.runs, r)) all.emplace(r.run, std::move(r));
      }
    }
    std::uint64_t ran_total = 0;
    for (const auto& p : parts) ran_total += static_cast<std::uint64_t>(std::count(p.begin(), p.end(), '\n'));
    if (rank == 0) out.ran = ran_total;
  } else {
    for (auto& [k, r] : mine) all.emplace(k, std::move(r));
  }
  if (rank == 0) {
    // Shards of one study may share the folder: take their rows too.
    if (o.only.empty())
      for (auto& [k, r] : read_journals(dir, ncols, o.runs)) all.emplace(k, std::move(r));
    const auto rows = sorted_rows(all);
    try {
      write_results(dir, id.cols, rows, o.only.empty() ? o.runs : o.only.size(), o.seed);
    } catch (const std::exception& e) {
      return fail_all(1, e.what());
    }
    out.rows = rows.size();
    for (const auto& r : rows) out.failures += r.ok ? 0 : 1;
    out.complete = rows.size() == (o.only.empty() ? o.runs : o.only.size());
  }
  if (dist) dist->barrier();
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

StudyOutcome merge_studies(const std::vector<fs::path>& dirs, const fs::path& out_dir) {
  StudyOutcome out;
  Identity id;
  std::map<std::uint64_t, Row> all;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    Identity d;
    if (!read_columns(dirs[i], d)) {
      out.exit_code = 3;
      out.error = dirs[i].string() + ": error: not a Monte Carlo study folder (no study.json / study.columns)";
      return out;
    }
    if (i == 0) {
      id = d;
    } else if (d.json != id.json) {
      out.exit_code = 3;
      out.error = dirs[i].string() + ": error: holds a different study than " + dirs[0].string() +
                  " (study.json differs)";
      return out;
    }
    for (auto& [k, r] : read_journals(dirs[i], id.cols.size(), id.runs)) all.emplace(k, std::move(r));
  }
  try {
    if (!usable_dir(out_dir)) {
      out.exit_code = 3;
      out.error = out_dir.string() + ": error: folder exists and is not a Monte Carlo study; refusing to use it";
      return out;
    }
    fs::create_directories(out_dir / "journal");
    if (fs::exists(out_dir / "study.json") && slurp(out_dir / "study.json") != id.json) {
      out.exit_code = 3;
      out.error = out_dir.string() + ": error: holds a different study";
      return out;
    }
    write_text(out_dir / "study.json", id.json);
    write_text(out_dir / "study.columns", columns_text(id));
    const auto rows = sorted_rows(all);
    // The merged rows as a journal of their own, so the folder can be resumed or merged again.
    std::string j;
    for (const auto& r : rows) j += row_to_line(r);
    write_text(out_dir / "journal" / "merged.tsv", j);
    write_results(out_dir, id.cols, rows, id.runs, id.seed);
    out.rows = rows.size();
    for (const auto& r : rows) out.failures += r.ok ? 0 : 1;
    out.complete = rows.size() == id.runs;
  } catch (const std::exception& e) {
    out.exit_code = 1;
    out.error = e.what();
  }
  return out;
}

}  // namespace arfds::mc
