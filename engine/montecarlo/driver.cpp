#include "engine/montecarlo/driver.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "engine/diagram.hpp"
#include "engine/montecarlo/case_runner.hpp"
#include "engine/recorder.hpp"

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
  if (o.only.empty() && rank == 0) done = read_journals(dir, ncols);
  if (o.only.empty() && dist && nranks > 1) {
    std::string text;
    for (const auto& [k, r] : done) text += row_to_line(r);
    text = dist->broadcast(text);
    if (rank != 0) {
      std::size_t a = 0;
      for (std::size_t b; (b = text.find('\n', a)) != std::string::npos; a = b + 1) {
        Row r;
        if (line_to_row(text.substr(a, b - a), ncols, r)) done.emplace(r.run, std::move(r));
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

  Journal journal;
  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, pending.size())));
  std::map<std::uint64_t, Row> mine;
  std::mutex mine_m;
  std::atomic<std::size_t> next{0}, finished{0}, failures{0};
  std::string worker_error;
  try {
    journal.open(dir / "journal" / (tag + ".tsv"));
    auto worker = [&](unsigned w) {
      try {
        std::unique_ptr<CaseRunner> own;
        CaseRunner* r = probe.get();
        if (w > 0) {
          own = std::make_unique<CaseRunner>(o.script, work / ("w" + std::to_string(w)), probe->models(), true);
          own->set_case_time_limit(o.case_time_limit_s);
          own->set_cancel(o.cancelled);
          r = own.get();
        }
        for (;;) {
          const std::size_t i = next++;
          if (i >= pending.size() || (o.cancelled && o.cancelled())) break;
          const std::uint64_t k = pending[i];
          const fs::path hist = o.keep_history.count(k) ? dir / "history" / run_name(k) : fs::path();
          Row row = r->run(spec, o.seed, k, hist);
          if (o.cancelled && o.cancelled()) break;  // a case cut short is no result
          journal.append(row);
          if (!row.ok) ++failures;
          {
            std::lock_guard<std::mutex> lock(mine_m);
            mine.emplace(k, std::move(row));
          }
          const std::size_t n = ++finished;
          if (o.progress && (n % 10 == 0 || n == pending.size())) {
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            // Remaining: the mean time per run so far times the runs left.
            const double left = s / static_cast<double>(n) * static_cast<double>(pending.size() - n);
            std::fprintf(stderr, "\rmontecarlo: %zu/%zu runs, %zu failed, %.1f s elapsed, %.1f s remaining  ", n,
                         pending.size(), failures.load(), s, left);
          }
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mine_m);
        if (worker_error.empty()) worker_error = e.what();
        next = pending.size();  // stop the others at their next case
      }
    };
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < jobs; ++w) pool.emplace_back(worker, w);
    worker(0);
    for (auto& t : pool) t.join();
    if (o.progress && !pending.empty()) std::fprintf(stderr, "\n");
  } catch (const std::exception& e) {
    worker_error = e.what();
  }
  probe.reset();
  {
    std::error_code ec;
    fs::remove_all(work, ec);
    fs::remove(dir / ".work", ec);  // only when empty (other processes may be working)
  }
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
        if (line_to_row(part.substr(a, b - a), ncols, r)) all.emplace(r.run, std::move(r));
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
      for (auto& [k, r] : read_journals(dir, ncols)) all.emplace(k, std::move(r));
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
    for (auto& [k, r] : read_journals(dirs[i], id.cols.size())) all.emplace(k, std::move(r));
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
