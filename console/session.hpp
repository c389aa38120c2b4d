// A console session: one scenario flown again and again ("takes") on the run thread,
// steered by commands from the page. The scenario's Lua file runs as under `arfds run`;
// the console joins each of its runs through two generic run hooks (engine/host/scenario_run.hpp):
// before_reset sets the console's parameters, between_steps drains the command queue,
// paces the run, holds it, and publishes telemetry. So a command takes effect between two
// steps only, at a step's time t_n, exactly as a scenario's at(t_n) command would -- which
// is what the take's replay.lua does (docs/console.md, "Reproducing a take").
//
// RESET (or a parameter change in RESET) abandons the take in progress and starts the
// script again: its runs reset with the current parameters and wait, nothing integrated.
// In HOLD and OPERATE a parameter changes live (Simulation::set_param_live), or is refused
// with the engine's reason. RECORD in RESET restarts the take with its output in
// <session>/take-NNN; in HOLD or OPERATE it opens the run's recording from that step
// (ScenarioRun::record_after; an unrecorded take writes its files, headers only, to a
// scratch folder, which becomes take-NNN). The take ends at the scenario's own stop, at
// RECORD off, or at Ctrl-C (the run stopped as "operator", its files committed as
// `arfds run` commits them).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "console/overrun_notes.hpp"
#include "console/protocol.hpp"

namespace arfds {
class ScenarioRun;
}

namespace arfds::console {

// One entry of the change log (the listing typed its changes out the same way).
struct Change {
  double t_s = 0;
  std::int64_t step = 0;
  std::string run;   // run name
  std::string kind;  // set | input | override | release | stop | note | error
  std::string name;
  double old_value = 0, new_value = 0;
  bool has_old = false, has_new = false;
  std::string text;  // note / error text
};

struct SessionOptions {
  std::filesystem::path script;     // the scenario (absolute)
  std::filesystem::path out_dir;    // takes go to out_dir/take-NNN
  double publish_hz = 25.0;         // telemetry snapshots per wall-clock second
  bool write_report = true;         // report.html per recorded run
};

class Session {
 public:
  explicit Session(SessionOptions o);
  ~Session();

  // Starts the run thread and waits until the first take has reset (the catalogue is
  // known). Throws std::runtime_error with the script's error when it fails before that.
  void start();
  // Ctrl-C: a recording is committed (its run stopped as "operator"), then the thread ends.
  void shutdown();

  const Catalogue& catalogue() const { return cat_; }
  Mode mode() const { return mode_.load(); }

  // Validate and queue a command; "" = accepted, else why not (the run is unchanged).
  std::string submit(const Command& c);

  // Telemetry: wait until a snapshot newer than `seq` exists (or the timeout passes, or
  // the session ends), then return it as JSON with the log entries from `log_from` on.
  struct Frame {
    std::uint64_t seq = 0;
    std::string json;
    std::size_t log_next = 0;
    bool ended = false;
  };
  Frame wait_frame(std::uint64_t seq, std::size_t log_from, std::chrono::milliseconds timeout);
  // Names of the streamed values, in the order of a frame's "v" array, and its generation.
  std::string watch_json() const;
  // Current parameter values (console changes applied) as JSON {name: value}.
  std::string params_json() const;

  // For tests and the benchmark.
  std::uint64_t frames_published() const { return seq_.load(); }

 private:
  struct Take;
  void thread_main();
  void run_take();
  void before_reset(ScenarioRun& run);
  void between_steps(ScenarioRun& run);
  void apply(ScenarioRun& run, const Command& c);
  void publish(const ScenarioRun& run, bool force);
  void add_log(Change c);
  void note_overrun(const ScenarioRun& run, double late_ms);
  void set_watch(const std::vector<std::string>& names);
  void finish_recorded_take(const std::filesystem::path& dir);
  std::string replay_lua() const;

  SessionOptions opt_;
  Catalogue cat_;
  std::thread thread_;

  mutable std::mutex mu_;
  std::condition_variable cv_cmd_;    // commands for the run thread
  std::condition_variable cv_frame_;  // new snapshot
  std::condition_variable cv_ready_;
  std::deque<Command> queue_;
  std::atomic<bool> has_commands_{false};
  std::atomic<bool> quit_{false};
  bool ready_ = false;
  std::string start_error_;

  std::atomic<Mode> mode_{Mode::Reset};
  double speed_ = 1.0;  // times real time; 0 = as fast as possible
  std::int64_t steps_to_go_ = 0;  // single step: steps left before HOLD
  bool recording_ = false;
  bool abort_take_ = false;      // RESET: abandon the take in progress
  bool stop_take_ = false;       // RECORD off / Ctrl-C: stop the run, keep its files
  int take_number_ = 0;
  std::filesystem::path take_dir_;       // recording: where this take goes
  std::filesystem::path last_take_dir_;  // ERASE removes it

  // Parameters the console set (applied at every reset), in the order set.
  std::vector<std::pair<std::string, double>> params_;
  // This take's changes (replay.lua), and the session's log (the page).
  std::vector<Change> take_changes_;
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> take_params_;
  // RECORD in HOLD or OPERATE: the run (by name) recorded only after this time and step.
  struct RecordFrom {
    std::string run;
    double t_s = 0;
    std::int64_t step = 0;
  };
  std::vector<RecordFrom> take_record_from_;
  bool take_in_scratch_ = false;  // this take's files are in the scratch folder
  std::vector<Change> log_;

  // Streamed signals (ids in the current run's diagram) and their names.
  std::vector<std::string> watch_names_;
  std::vector<std::uint32_t> watch_ids_;
  std::uint64_t watch_gen_ = 1;
  bool watch_dirty_ = true;
  std::vector<double> values_;

  // Pacing (operate at speed_): the wall clock and sim time at the last anchor.
  std::chrono::steady_clock::time_point anchor_wall_;
  double anchor_t_ = 0;
  bool anchored_ = false;
  // Overruns: steps finished after the next step's clock pulse (a frame missed, as the RTSS
  // clock would call for I/O again); late: steps finished more than 1 ms after their own.
  std::int64_t overruns_ = 0, late_ = 0;
  OverrunNotes overrun_notes_;
  // Wall-clock seconds spent in OPERATE this take (the page's achieved rate, the benchmark).
  double operate_s_ = 0;
  double operate_cpu_s_ = 0, operate_cpu_since_ = 0;  // the run thread's CPU time in OPERATE
  std::chrono::steady_clock::time_point operate_since_;
  bool operating_ = false;
  void operate_clock(bool on);
  std::chrono::steady_clock::time_point next_publish_;  // the next frame's slot (publish)
  std::atomic<std::uint64_t> seq_{0};
  std::string frame_json_;
  std::string run_name_;
  std::string status_;  // the take's end, or the script's error
  bool ended_ = false;
};

}  // namespace arfds::console
