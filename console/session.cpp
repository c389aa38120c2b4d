#include "console/session.hpp"

#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "engine/host/scenario_host.hpp"
#include "engine/host/scenario_run.hpp"
#include "report/src/report.hpp"

namespace arfds::console {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// Thrown from a hook to abandon the take (RESET, Ctrl-C without a recording): the script
// fails, and run_scenario keeps none of its output.
struct TakeAbandoned : std::runtime_error {
  TakeAbandoned() : std::runtime_error("take abandoned by the console (RESET)") {}
};

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
// Exact (the replay script and the manifest): 17 significant digits read back bit for bit.
std::string exact(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string quote(const std::string& s) { return nlohmann::json(s).dump(); }

std::string change_json(const Change& c) {
  std::string s = "{\"t\":" + num(c.t_s) + ",\"step\":" + std::to_string(c.step) + ",\"run\":" + quote(c.run) +
                  ",\"kind\":" + quote(c.kind) + ",\"name\":" + quote(c.name);
  if (c.has_old) s += ",\"old\":" + num(c.old_value);
  if (c.has_new) s += ",\"new\":" + num(c.new_value);
  if (!c.text.empty()) s += ",\"text\":" + quote(c.text);
  return s + "}";
}

}  // namespace

Session::Session(SessionOptions o) : opt_(std::move(o)) {}

Session::~Session() { shutdown(); }

void Session::start() {
  fs::create_directories(opt_.out_dir);
  thread_ = std::thread([this] { thread_main(); });
  std::unique_lock<std::mutex> lk(mu_);
  cv_ready_.wait(lk, [&] { return ready_ || !start_error_.empty(); });
  if (!ready_) {
    const std::string e = start_error_;
    lk.unlock();
    shutdown();
    throw std::runtime_error(e);
  }
}

void Session::shutdown() {
  quit_ = true;
  cv_cmd_.notify_all();
  cv_frame_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::string Session::submit(const Command& c) {
  if (quit_) return "the console is shutting down";
  std::string why = check_mode(c, mode_.load());
  if (!why.empty()) return why;
  {
    std::lock_guard<std::mutex> lk(mu_);
    if (c.kind == Kind::Erase && recording_) return "stop RECORD before ERASE";
    if (c.kind == Kind::Erase && last_take_dir_.empty()) return "nothing recorded to erase";
    queue_.push_back(c);
    has_commands_ = true;
  }
  cv_cmd_.notify_all();
  return "";
}

// ---- the run thread -------------------------------------------------------------

void Session::thread_main() {
  while (!quit_) {
    run_take();
    if (quit_) break;
    if (abort_take_) continue;  // RESET or RECORD: the next take at once
    // The take ended: wait for RESET (ERASE, speed and watch are served meanwhile).
    mode_ = Mode::Ended;
    bool again = false;
    while (!quit_ && !again) {
      std::deque<Command> q;
      {
        std::unique_lock<std::mutex> lk(mu_);
        cv_cmd_.wait_for(lk, std::chrono::milliseconds(200), [&] { return !queue_.empty() || quit_.load(); });
        q.swap(queue_);
        has_commands_ = false;
      }
      for (const Command& c : q) {
        if (c.kind == Kind::Reset) again = true;
        else if (c.kind == Kind::Speed) speed_ = c.value;
        else if (c.kind == Kind::Watch) set_watch(c.names);
        else if (c.kind == Kind::Erase) {
          std::error_code ec;
          fs::remove_all(last_take_dir_, ec);
          add_log(Change{0, 0, "", "note", "", 0, 0, false, false, "erased " + last_take_dir_.filename().string()});
          std::lock_guard<std::mutex> lk(mu_);
          last_take_dir_.clear();
        }
      }
      // Keep the page's clock and lights alive: re-send the last frame's state.
      std::lock_guard<std::mutex> lk(mu_);
      ++seq_;
      cv_frame_.notify_all();
    }
  }
  std::lock_guard<std::mutex> lk(mu_);
  if (!ready_ && start_error_.empty()) start_error_ = "the console stopped before the scenario's first run";
  cv_ready_.notify_all();
}

void Session::run_take() {
  abort_take_ = false;
  stop_take_ = false;
  mode_ = Mode::Reset;
  steps_to_go_ = 0;
  anchored_ = false;
  overruns_ = 0;
  overrun_notes_.reset();
  late_ = 0;
  operate_s_ = 0;
  operate_cpu_s_ = 0;
  operating_ = false;
  take_changes_.clear();
  take_params_.clear();
  take_record_from_.clear();
  ended_ = false;
  fs::path out;
  take_in_scratch_ = !recording_;
  if (recording_) {
    char b[32];
    std::snprintf(b, sizeof b, "take-%03d", take_number_);
    take_dir_ = opt_.out_dir / b;
    out = take_dir_;
  } else {
    out = opt_.out_dir / (".scratch-" + std::to_string(::getpid()));
  }
  ScenarioOptions so;
  so.out_dir = out;
  so.quiet = true;
  so.limits.instructions = 0;  // the console session is open-ended (the operator stops it)
  so.hooks.before_reset = [this](ScenarioRun& r) { before_reset(r); };
  so.hooks.between_steps = [this](ScenarioRun& r) { between_steps(r); };
  so.hooks.after_stop = [this](const ScenarioRun& r) {
    operate_clock(false);
    publish(r, true);
  };
  ScenarioOutcome o = run_scenario(opt_.script, so);
  if (!recording_ || (take_in_scratch_ && abort_take_)) {
    std::error_code ec;
    fs::remove_all(out, ec);
  } else if (take_in_scratch_) {
    // RECORD began during the take: its files move from the scratch folder to take-NNN.
    std::error_code ec;
    fs::rename(out, take_dir_, ec);
    if (ec) {
      add_log(Change{0, 0, run_name_, "error", "", 0, 0, false, false,
                     "could not move the take to " + take_dir_.string() + ": " + ec.message()});
      fs::remove_all(out, ec);
      std::lock_guard<std::mutex> lk(mu_);
      recording_ = false;
    } else {
      o.out_dir = take_dir_;
    }
  }
  ended_ = true;
  if (abort_take_) return;
  if (o.exit_code != 0 && !o.partial_output) {
    {
      std::lock_guard<std::mutex> lk(mu_);
      status_ = o.error;
    }
    add_log(Change{0, 0, run_name_, "error", "", 0, 0, false, false, o.error});
    std::lock_guard<std::mutex> lk(mu_);
    if (!ready_) {
      start_error_ = o.error.empty() ? "the scenario failed" : o.error;
      cv_ready_.notify_all();
    }
    recording_ = false;
    return;
  }
  std::string end;
  for (const auto& r : o.runs) end += r.name + ": " + r.result.stop_reason + " at t = " + num(r.result.t_s) + " s; ";
  const std::string status =
      end.empty() ? "the scenario finished without a run" : "ended (" + end.substr(0, end.size() - 2) + ")";
  {
    std::lock_guard<std::mutex> lk(mu_);
    status_ = status;  // read by the stream threads
  }
  add_log(Change{0, 0, run_name_, "note", "", 0, 0, false, false, status});
  if (recording_) {
    finish_recorded_take(o.out_dir);
    std::lock_guard<std::mutex> lk(mu_);
    recording_ = false;
  }
  std::lock_guard<std::mutex> lk(mu_);
  if (!ready_) {
    start_error_ = "the scenario finished without a run";
    cv_ready_.notify_all();
  }
}

void Session::before_reset(ScenarioRun& run) {
  const Diagram& d = run.diagram();
  std::vector<std::pair<std::string, double>> applied;
  for (const auto& [name, v] : params_)
    if (d.find_param(name)) {
      run.set(name, v);
      applied.emplace_back(name, v);
    }
  take_params_.emplace_back(run.name(), applied);
  run_name_ = run.name();
  // Not recording: the run writes nothing until RECORD opens its recording.
  if (!recording_) run.record_after(std::numeric_limits<double>::infinity());
  std::lock_guard<std::mutex> lk(mu_);
  if (!ready_) {
    // The catalogue: the first run's model.
    for (const auto& p : d.params().all())
      cat_.add_param({p.name, p.unit, p.meaning, p.default_value, p.unit == "bool"});
    for (const auto& n : d.signal_names()) {
      const auto id = d.find_signal(n);
      cat_.add_signal({n, d.signals()[*id].unit, d.signals()[*id].producer < 0});
    }
  }
  watch_dirty_ = true;
}

void Session::set_watch(const std::vector<std::string>& names) {
  std::lock_guard<std::mutex> lk(mu_);
  for (const auto& n : names) {
    bool have = false;
    for (const auto& w : watch_names_) have = have || w == n;
    if (!have && watch_names_.size() < 4 * kMaxWatched) watch_names_.push_back(n);
  }
  ++watch_gen_;
  watch_dirty_ = true;
}

void Session::between_steps(ScenarioRun& run) {
  if (watch_dirty_) {
    std::lock_guard<std::mutex> lk(mu_);
    watch_ids_.clear();
    for (const auto& n : watch_names_) {
      auto id = run.diagram().find_signal(n);
      watch_ids_.push_back(id ? *id : UINT32_MAX);
    }
    values_.assign(watch_ids_.size(), 0.0);
    watch_dirty_ = false;
    if (!ready_) {
      ready_ = true;
      cv_ready_.notify_all();
    }
  }
  for (;;) {
    if (has_commands_.load(std::memory_order_relaxed)) {
      std::deque<Command> q;
      {
        std::lock_guard<std::mutex> lk(mu_);
        q.swap(queue_);
        has_commands_ = false;
      }
      for (const Command& c : q) apply(run, c);
      publish(run, true);
    }
    if (quit_) {
      if (!recording_) throw TakeAbandoned();
      stop_take_ = true;
    }
    if (abort_take_) throw TakeAbandoned();
    if (stop_take_) {
      stop_take_ = false;
      Change c{run.time(), run.sim().steps_taken(), run.name(), "stop", "operator", 0, 0, false, false, ""};
      take_changes_.push_back(c);
      add_log(c);
      run.stop("operator");
      return;
    }
    const Mode m = mode_.load();
    if (m == Mode::Operate) {
      publish(run, false);
      if (speed_ > 0.0) {
        const auto now = Clock::now();
        if (!anchored_) {
          anchor_wall_ = now;
          anchor_t_ = run.time();
          anchored_ = true;
        }
        const auto deadline = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                                 std::chrono::duration<double>((run.time() - anchor_t_) / speed_));
        const auto frame = std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(run.sim().context().h / speed_));
        if (now > deadline + frame) {
          ++overruns_;
          note_overrun(run, std::chrono::duration<double, std::milli>(now - deadline).count());
        }
        if (now > deadline + std::chrono::milliseconds(1))
          ++late_;
        else
          std::this_thread::sleep_until(deadline);
      }
      return;
    }
    if (steps_to_go_ > 0) {  // single step (from RESET or HOLD): then HOLD
      --steps_to_go_;
      publish(run, true);
      return;
    }
    publish(run, false);
    std::unique_lock<std::mutex> lk(mu_);
    cv_cmd_.wait_for(lk, std::chrono::milliseconds(40), [&] { return !queue_.empty() || quit_.load(); });
  }
}

void Session::apply(ScenarioRun& run, const Command& c) {
  const std::string why = check_mode(c, mode_.load());
  if (!why.empty()) {
    add_log(Change{run.time(), run.sim().steps_taken(), run.name(), "error", c.name, 0, 0, false, false, why});
    return;
  }
  const double t = run.time();
  const std::int64_t n = run.sim().steps_taken();
  try {
    switch (c.kind) {
      case Kind::Reset:
        abort_take_ = true;
        break;
      case Kind::Hold:
        mode_ = Mode::Hold;
        anchored_ = false;
        operate_clock(false);
        break;
      case Kind::Operate:
        mode_ = Mode::Operate;
        operate_clock(true);
        anchored_ = false;
        steps_to_go_ = 0;
        break;
      case Kind::Step:
        mode_ = Mode::Hold;
        operate_clock(false);
        steps_to_go_ = c.count;
        break;
      case Kind::Speed:
        speed_ = c.value;
        anchored_ = false;
        break;
      case Kind::Record:
        if (c.on && !recording_ && mode_.load() == Mode::Reset) {
          std::lock_guard<std::mutex> lk(mu_);
          recording_ = true;
          ++take_number_;
          abort_take_ = true;  // the take restarts from its initial conditions, into a run folder
        } else if (c.on && !recording_) {
          // HOLD or OPERATE: the run records from here on (rows after t_n), into take-NNN.
          run.record_after(t);
          {
            std::lock_guard<std::mutex> lk(mu_);
            recording_ = true;
            ++take_number_;
            char b[32];
            std::snprintf(b, sizeof b, "take-%03d", take_number_);
            take_dir_ = opt_.out_dir / b;
          }
          take_record_from_.push_back(RecordFrom{run.name(), t, n});
          add_log(Change{t, n, run.name(), "note", "", 0, 0, false, false,
                         "RECORD from t = " + num(t) + " s (step " + std::to_string(n) + ")"});
        } else if (!c.on && recording_) {
          if (n == 0 && mode_.load() == Mode::Reset) {
            std::lock_guard<std::mutex> lk(mu_);
            recording_ = false;
            abort_take_ = true;
          } else {
            stop_take_ = true;
          }
        }
        break;
      case Kind::Erase: {
        std::error_code ec;
        fs::path d;
        {
          std::lock_guard<std::mutex> lk(mu_);
          d = last_take_dir_;
          last_take_dir_.clear();
        }
        if (!d.empty()) {
          fs::remove_all(d, ec);
          add_log(Change{t, n, run.name(), "note", "", 0, 0, false, false, "erased " + d.filename().string()});
        }
        break;
      }
      case Kind::Set: {
        if (mode_.load() != Mode::Reset) {
          // HOLD or OPERATE: a live change from this step on, or the engine's refusal.
          const double old = run.sim().param(*run.diagram().find_param(c.name));
          run.set(c.name, c.value);
          bool found = false;
          for (auto& [name, v] : params_)
            if (name == c.name) v = c.value, found = true;
          if (!found) params_.emplace_back(c.name, c.value);
          Change ch{t, n, run.name(), "set", c.name, old, c.value, true, true, ""};
          take_changes_.push_back(ch);
          add_log(ch);
          break;
        }
        double old = 0;
        bool found = false;
        for (auto& [name, v] : params_)
          if (name == c.name) {
            old = v;
            v = c.value;
            found = true;
          }
        if (!found) {
          old = cat_.param(c.name)->default_value;
          params_.emplace_back(c.name, c.value);
        }
        add_log(Change{t, n, run.name(), "set", c.name, old, c.value, true, true, ""});
        abort_take_ = true;  // RESET with the new value
        break;
      }
      case Kind::Input: {
        const double old = run.get(c.name);
        run.set(c.name, c.value);
        Change ch{t, n, run.name(), "input", c.name, old, c.value, true, true, ""};
        take_changes_.push_back(ch);
        add_log(ch);
        break;
      }
      case Kind::Override: {
        const double old = run.get(c.name);
        run.override_signal(c.name, c.value);
        Change ch{t, n, run.name(), "override", c.name, old, c.value, true, true, ""};
        take_changes_.push_back(ch);
        add_log(ch);
        break;
      }
      case Kind::Release: {
        run.release_signal(c.name);
        Change ch{t, n, run.name(), "release", c.name, 0, 0, false, false, ""};
        take_changes_.push_back(ch);
        add_log(ch);
        break;
      }
      case Kind::Watch:
        set_watch(c.names);
        break;
      case Kind::Claim:
        break;
    }
  } catch (const std::exception& e) {
    add_log(Change{t, n, run.name(), "error", c.name, 0, 0, false, false, e.what()});
  }
  if (watch_dirty_) {
    std::lock_guard<std::mutex> lk(mu_);
    watch_ids_.clear();
    for (const auto& nm : watch_names_) {
      auto id = run.diagram().find_signal(nm);
      watch_ids_.push_back(id ? *id : UINT32_MAX);
    }
    values_.assign(watch_ids_.size(), 0.0);
    watch_dirty_ = false;
  }
}

namespace {
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

void Session::operate_clock(bool on) {
  const auto now = Clock::now();
  const double cpu = thread_cpu_s();
  if (operating_) {
    operate_s_ += std::chrono::duration<double>(now - operate_since_).count();
    operate_cpu_s_ += cpu - operate_cpu_since_;
  }
  operating_ = on;
  operate_since_ = now;
  operate_cpu_since_ = cpu;
}

// An overrun is typed out (stderr, with the UTC time, to set beside the machine's own
// record) and logged on the page, as the listing's operator would want to know of it; at
// most one note a second (OverrunNotes).
void Session::note_overrun(const ScenarioRun& run, double late_ms) {
  const auto n = overrun_notes_.overrun(Clock::now(), late_ms);
  if (!n) return;
  auto ms = [](double v) { return num(std::round(v * 10) / 10); };
  std::string what = "overrun: step " + std::to_string(run.sim().steps_taken()) + " began " + ms(n->late_ms) +
                     " ms after its deadline";
  if (n->count > 1)
    what += " (" + std::to_string(n->count) + " overruns since the last note, the worst " + ms(n->worst_ms) + " ms late)";
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  tm utc{};
  gmtime_r(&ts.tv_sec, &utc);
  std::fprintf(stderr, "arfds console: %02d:%02d:%02d.%03ldZ t = %.3f s: %s\n", utc.tm_hour, utc.tm_min, utc.tm_sec,
               ts.tv_nsec / 1000000L, run.time(), what.c_str());
  add_log(Change{run.time(), run.sim().steps_taken(), run.name(), "note", "", 0, 0, false, false, what});
}

void Session::add_log(Change c) {
  std::lock_guard<std::mutex> lk(mu_);
  log_.push_back(std::move(c));
}

void Session::publish(const ScenarioRun& run, bool force) {
  const auto now = Clock::now();
  // Frames on a fixed wall-clock grid (next_publish_ += period), each sent when the clock is
  // within half a period of its slot: at x1 and a refresh equal to the step rate every step
  // is sent, however its wake-up jitters (spacing them a full period apart from the last one
  // sent skipped the steps that woke a little early, a third of them). Behind by more than a
  // period (a hold, a slow step): the grid starts again from now.
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / opt_.publish_hz));
  if (!force) {  // forced frames (commands, single steps) leave the grid alone
    if (now < next_publish_ - period / 2) return;
    next_publish_ = now - next_publish_ > period ? now + period : next_publish_ + period;
  }
  for (std::size_t i = 0; i < watch_ids_.size(); ++i)
    values_[i] = watch_ids_[i] == UINT32_MAX ? NAN : run.sim().signal(watch_ids_[i]);
  std::string s;
  s.reserve(64 + 16 * values_.size());
  s += "{\"mode\":\"";
  s += mode_name(mode_.load());
  s += "\",\"t\":" + num(run.time()) + ",\"step\":" + std::to_string(run.sim().steps_taken()) +
       ",\"overruns\":" + std::to_string(overruns_) + ",\"late\":" + std::to_string(late_) +
       ",\"speed\":" + num(speed_) +
       ",\"operate_s\":" + num(operate_s_ + (operating_ ? std::chrono::duration<double>(now - operate_since_).count() : 0.0)) +
       ",\"operate_cpu_s\":" + num(operate_cpu_s_ + (operating_ ? thread_cpu_s() - operate_cpu_since_ : 0.0)) +
       ",\"rec\":" + (recording_ ? "true" : "false") + ",\"take\":" + std::to_string(take_number_) +
       ",\"run\":" + quote(run.name());
  std::lock_guard<std::mutex> lk(mu_);
  s += ",\"w\":" + std::to_string(watch_gen_) + ",\"v\":[";
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (i) s += ',';
    s += num(values_[i]);
  }
  s += "]";
  frame_json_ = std::move(s);
  ++seq_;
  cv_frame_.notify_all();
}

Session::Frame Session::wait_frame(std::uint64_t seq, std::size_t log_from, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lk(mu_);
  cv_frame_.wait_for(lk, timeout, [&] { return seq_.load() > seq || quit_.load(); });
  Frame f;
  f.seq = seq_.load();
  f.ended = quit_.load();
  std::string s = frame_json_.empty() ? std::string("{\"mode\":\"RESET\"") : frame_json_;
  if (mode_.load() == Mode::Ended) {
    // The last frame of the take, with the mode and the end status.
    const auto p = s.find("\"mode\":\"");
    if (p != std::string::npos) s.replace(p, s.find('"', p + 8) + 1 - p, "\"mode\":\"ENDED\"");
  }
  s += ",\"status\":" + quote(status_) + ",\"log\":[";
  for (std::size_t i = log_from; i < log_.size(); ++i) s += (i > log_from ? "," : "") + change_json(log_[i]);
  s += "]}";
  f.json = std::move(s);
  f.log_next = log_.size();
  return f;
}

std::string Session::watch_json() const {
  std::lock_guard<std::mutex> lk(mu_);
  nlohmann::json j;
  j["w"] = watch_gen_;
  j["names"] = watch_names_;
  return j.dump();
}

std::string Session::params_json() const {
  std::lock_guard<std::mutex> lk(mu_);
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [n, v] : params_) j[n] = v;
  return j.dump();
}

// ---- a recorded take --------------------------------------------------------------

void Session::finish_recorded_take(const fs::path& dir) {
  // The change log into each run's manifest ("console"), written whole then renamed.
  for (const auto& e : fs::directory_iterator(dir)) {
    const fs::path m = e.path() / "manifest.json";
    if (!e.is_directory() || !fs::exists(m)) continue;
    const std::string run = e.path().filename().string();
    std::ifstream in(m);
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(in, nullptr, false);
    in.close();
    if (j.is_discarded() || !j.is_object()) continue;
    nlohmann::ordered_json con;
    con["scenario"] = opt_.script.string();
    con["replay"] = "../replay.lua";
    nlohmann::ordered_json ps = nlohmann::ordered_json::array();
    for (const auto& [r, list] : take_params_)
      if (r == run)
        for (const auto& [n, v] : list) ps.push_back({{"name", n}, {"value", v}});
    con["params"] = ps;
    con["record_from"] = "reset";
    for (const auto& r : take_record_from_)
      if (r.run == run) con["record_from"] = {{"t_s", r.t_s}, {"step", r.step}};
    nlohmann::ordered_json cs = nlohmann::ordered_json::array();
    for (const auto& c : take_changes_) {
      if (c.run != run) continue;
      nlohmann::ordered_json x = {{"t_s", c.t_s}, {"step", c.step}, {"kind", c.kind}, {"name", c.name}};
      if (c.has_old) x["old"] = c.old_value;
      if (c.has_new) x["new"] = c.new_value;
      cs.push_back(x);
    }
    con["changes"] = cs;
    j["console"] = con;
    const fs::path tmp = m.string() + ".tmp";
    {
      std::ofstream out(tmp);
      out << j.dump(2) << "\n";
    }
    fs::rename(tmp, m);
    if (opt_.write_report) report::write_run_report(e.path(), true);
  }
  {
    const fs::path tmp = dir / "replay.lua.tmp";
    {
      std::ofstream out(tmp);
      out << replay_lua();
    }
    fs::rename(tmp, dir / "replay.lua");
  }
  {
    std::lock_guard<std::mutex> lk(mu_);
    last_take_dir_ = dir;
  }
  add_log(Change{0, 0, run_name_, "note", "", 0, 0, false, false, "recorded " + dir.string()});
}

// The take as a Lua scenario: the original script, with the console's parameters set at
// each run's reset and its live changes as at(t) commands at the same steps.
std::string Session::replay_lua() const {
  std::ostringstream s;
  s << "-- Replay of a console take (written by `arfds console`): the scenario below with the\n"
       "-- console's parameter changes at reset and its live changes as at(t) commands.\n"
       "--   arfds run replay.lua --out DIR      gives the take's record.csv bit for bit\n"
       "local scenario = " << quote(opt_.script.string()) << "\n"
       "local scenario_dir = " << quote(opt_.script.parent_path().string() + "/") << "\n"
       "local params = {\n";
  for (const auto& [run, list] : take_params_) {
    s << "  [" << quote(run) << "] = {";
    for (const auto& [n, v] : list) s << "{" << quote(n) << ", " << exact(v) << "}, ";
    s << "},\n";
  }
  s << "}\n-- RECORD during the take: the run recorded only after this time.\nlocal record_after = {\n";
  for (const auto& r : take_record_from_)
    s << "  [" << quote(r.run) << "] = " << exact(r.t_s) << ",  -- step " << r.step << "\n";
  s << "}\nlocal changes = {\n";
  for (const auto& c : take_changes_)
    s << "  {run = " << quote(c.run) << ", t = " << exact(c.t_s) << ", kind = " << quote(c.kind)
      << ", name = " << quote(c.name) << ", value = " << exact(c.new_value) << "},  -- step " << c.step << "\n";
  s << "}\n"
       "-- The scenario's modules (require) are found under its own folder, as when it runs.\n"
       "table.insert(package.searchers, 2, function(name)\n"
       "  local file = scenario_dir .. name:gsub(\"%.\", \"/\") .. \".lua\"\n"
       "  local chunk = loadfile(file)\n"
       "  if not chunk then return \"\\n\\tno file '\" .. file .. \"'\" end\n"
       "  return chunk, file\n"
       "end)\n"
       "-- The scenario's relative model paths are relative to its own folder.\n"
       "local load = arfds.load\n"
       "arfds.load = function(file, ...)\n"
       "  if file:sub(1, 1) ~= \"/\" then file = scenario_dir .. file end\n"
       "  return load(file, ...)\n"
       "end\n"
       "local prepared = {}\n"
       "local function prepare(r)\n"
       "  if prepared[r] then return end\n"
       "  prepared[r] = true\n"
       "  for _, p in ipairs(params[r:name()] or {}) do r:set(p[1], p[2]) end\n"
       "  if record_after[r:name()] then r:record_after(record_after[r:name()]) end\n"
       "  for _, c in ipairs(changes) do\n"
       "    if c.run == r:name() then\n"
       "      r:at(c.t, function(run)\n"
       "        if c.kind == \"override\" then run:override(c.name, c.value)\n"
       "        elseif c.kind == \"release\" then run:release(c.name)\n"
       "        elseif c.kind == \"input\" or c.kind == \"set\" then run:set(c.name, c.value)\n"
       "        elseif c.kind == \"stop\" then run:stop(c.name) end\n"
       "      end)\n"
       "    end\n"
       "  end\n"
       "end\n"
       "local patched = false\n"
       "local run_method = nil\n"
       "local model_load = arfds.load\n"
       "arfds.load = function(...)\n"
       "  local m = model_load(...)\n"
       "  local mi = getmetatable(m).__index\n"
       "  if not patched then\n"
       "    patched = true\n"
       "    run_method = mi.run\n"
       "    mi.run = function(model, spec)\n"
       "      local r = run_method(model, spec)\n"
       "      local ri = getmetatable(r).__index\n"
       "      if not ri.console_wrapped then\n"
       "        ri.console_wrapped = true\n"
       "        for _, k in ipairs({\"reset\", \"hold\", \"go\"}) do\n"
       "          local f = ri[k]\n"
       "          ri[k] = function(self, ...) prepare(self) return f(self, ...) end\n"
       "        end\n"
       "      end\n"
       "      return r\n"
       "    end\n"
       "  end\n"
       "  return m\n"
       "end\n"
       "return dofile(scenario)\n";
  return s.str();
}

}  // namespace arfds::console
