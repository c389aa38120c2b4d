// The console session on the nominal entry (console/session.hpp): commands take effect
// between steps at the step they were applied, a refused command changes nothing, and a
// recorded take's replay.lua, run as an ordinary scenario, gives its record.csv bit for bit.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <algorithm>
#include <functional>

#include "console/session.hpp"
#include "engine/host/scenario_host.hpp"

using namespace arfds::console;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Command cmd(const Session& s, const std::string& body) {
  const Parsed p = parse_command(body, s.catalogue());
  INFO(body << ": " << p.error);
  REQUIRE(p.command);
  return *p.command;
}

void submit(Session& s, const std::string& body) {
  const std::string why = s.submit(cmd(s, body));
  INFO(body);
  REQUIRE(why.empty());
}

// Frames until pred(frame) holds (30 s at most); returns the frame and the log so far.
nlohmann::json wait_for(Session& s, std::function<bool(const nlohmann::json&)> pred, nlohmann::json& log) {
  std::uint64_t seq = 0;
  std::size_t from = log.size();
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < end) {
    Session::Frame f = s.wait_frame(seq, from, std::chrono::milliseconds(200));
    seq = f.seq;
    from = f.log_next;
    nlohmann::json j = nlohmann::json::parse(f.json);
    for (auto& e : j["log"]) log.push_back(e);
    if (pred(j)) return j;
  }
  FAIL("timed out waiting for the console");
  return {};
}

fs::path temp_dir(const char* what) {
  const fs::path d = fs::temp_directory_path() / ("arfds_console_" + std::string(what) + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("console session: a recorded take replays bit for bit as a Lua scenario") {
  const fs::path dir = temp_dir("replay");
  SessionOptions o;
  o.script = fs::path(ARFDS_SOURCE_DIR) / "scenarios/nominal_entry.lua";
  o.out_dir = dir / "takes";
  o.write_report = true;
  Session s(o);
  s.start();
  nlohmann::json log = nlohmann::json::array();
  submit(s, R"({"cmd":"watch","names":["h_ft","guidance.bank_cmd_deg","phase"]})");
  submit(s, R"({"cmd":"set","name":"GCNB","value":1.1})");
  submit(s, R"({"cmd":"record","on":true})");
  wait_for(s, [](const nlohmann::json& f) { return f["rec"] == true && f["mode"] == "RESET"; }, log);

  submit(s, R"({"cmd":"step","count":2500})");
  auto f = wait_for(s, [](const nlohmann::json& f) { return f["step"] == 2500; }, log);
  CHECK(f["mode"] == "HOLD");
  // A parameter changed live in HOLD, at step 2500; one that cannot change live (the initial
  // altitude: an initial condition of the body) is refused with the engine's reason.
  submit(s, R"({"cmd":"set","name":"GCNB","value":1.3})");
  submit(s, R"({"cmd":"set","name":"HAIC","value":300000})");
  wait_for(s, [&log](const nlohmann::json&) {
    for (const auto& e : log)
      if (e["kind"] == "error") return true;
    return false;
  }, log);
  std::string refused;
  for (const auto& e : log)
    if (e["kind"] == "error") refused = e["text"];
  CHECK_THAT(refused, Catch::Matchers::Contains("HAIC") && Catch::Matchers::Contains("change it in RESET"));
  const auto params = nlohmann::json::parse(s.params_json());
  CHECK(params["GCNB"] == 1.3);
  CHECK_FALSE(params.contains("HAIC"));

  // Override the commanded bank at step 2500 (held): the frame shows it at once.
  submit(s, R"({"cmd":"override","name":"guidance.bank_cmd_deg","value":40})");
  f = wait_for(s, [](const nlohmann::json& f) { return f["v"][1] == 40.0; }, log);
  CHECK(f["step"] == 2500);
  submit(s, R"({"cmd":"step","count":1500})");
  wait_for(s, [](const nlohmann::json& f) { return f["step"] == 4000; }, log);
  submit(s, R"({"cmd":"release","name":"guidance.bank_cmd_deg"})");
  submit(s, R"({"cmd":"speed","value":"max"})");
  submit(s, R"({"cmd":"operate"})");
  f = wait_for(s, [](const nlohmann::json& f) { return f["step"] > 20000; }, log);
  submit(s, R"({"cmd":"record","on":false})");  // the run stops as "operator", its files kept
  f = wait_for(s, [](const nlohmann::json& f) { return f["mode"] == "ENDED"; }, log);

  // The log: the set at t0, the override at step 2500, the release at 4000, the stop.
  std::vector<std::string> kinds;
  std::int64_t ovr_step = -1, rel_step = -1;
  for (const auto& e : log) {
    kinds.push_back(e["kind"]);
    if (e["kind"] == "override") ovr_step = e["step"];
    if (e["kind"] == "release") rel_step = e["step"];
  }
  CHECK(ovr_step == 2500);
  CHECK(rel_step == 4000);
  CHECK(std::count(kinds.begin(), kinds.end(), "set") == 2);  // in RESET, and live at step 2500
  CHECK(std::count(kinds.begin(), kinds.end(), "stop") == 1);
  s.shutdown();

  const fs::path take = o.out_dir / "take-001";
  for (const char* f : {"record.csv", "events.jsonl", "manifest.json", "report.html"})
    CHECK(fs::exists(take / "nominal" / f));
  const auto m = nlohmann::json::parse(slurp(take / "nominal/manifest.json"));
  CHECK(m["console"]["params"][0]["name"] == "GCNB");
  CHECK(m["console"]["changes"].size() == 4);
  CHECK(m["console"]["changes"][0]["kind"] == "set");
  CHECK(m["console"]["changes"][0]["step"] == 2500);
  CHECK(m["console"]["changes"][1]["kind"] == "override");
  CHECK(m["console"]["record_from"] == "reset");
  CHECK(m["result"]["stop_reason"] == "operator");

  arfds::ScenarioOptions ro;
  ro.out_dir = dir / "replay";
  ro.quiet = true;
  const auto out = arfds::run_scenario(take / "replay.lua", ro);
  INFO(out.error);
  REQUIRE(out.exit_code == 0);
  const std::string a = slurp(take / "nominal/record.csv"), b = slurp(dir / "replay/nominal/record.csv");
  CHECK(a.size() > 10000);
  CHECK(a == b);
  // The override changed the flight: the take differs from the nominal without it.
  arfds::ScenarioOptions no;
  no.out_dir = dir / "plain";
  no.quiet = true;
  REQUIRE(arfds::run_scenario(o.script, no).exit_code == 0);
  CHECK(slurp(dir / "plain/nominal/record.csv").substr(0, a.size()) != a);
  fs::remove_all(dir);
}

TEST_CASE("console session: RESET returns to the initial conditions; ERASE removes a take") {
  const fs::path dir = temp_dir("reset");
  SessionOptions o;
  o.script = fs::path(ARFDS_SOURCE_DIR) / "scenarios/nominal_entry.lua";
  o.out_dir = dir / "takes";
  o.write_report = false;
  Session s(o);
  s.start();
  nlohmann::json log = nlohmann::json::array();
  submit(s, R"({"cmd":"watch","names":["h_ft"]})");
  auto f0 = wait_for(s, [](const nlohmann::json& f) { return f["v"].size() == 1; }, log);
  const double h0 = f0["v"][0];
  CHECK(h0 == 400000.0);  // the listing's initial altitude
  submit(s, R"({"cmd":"step","count":100})");
  auto f = wait_for(s, [](const nlohmann::json& f) { return f["step"] == 100; }, log);
  CHECK(f["v"][0] < h0);
  submit(s, R"({"cmd":"reset"})");
  f = wait_for(s, [](const nlohmann::json& f) { return f["step"] == 0 && f["mode"] == "RESET"; }, log);
  CHECK(f["v"][0] == h0);
  // Record a short take (stopped by RECORD off), then erase it.
  submit(s, R"({"cmd":"record","on":true})");
  wait_for(s, [](const nlohmann::json& f) { return f["rec"] == true && f["mode"] == "RESET"; }, log);
  submit(s, R"({"cmd":"step","count":50})");
  wait_for(s, [](const nlohmann::json& f) { return f["step"] == 50; }, log);
  submit(s, R"({"cmd":"record","on":false})");
  wait_for(s, [](const nlohmann::json& f) { return f["mode"] == "ENDED"; }, log);
  CHECK(fs::exists(o.out_dir / "take-001/nominal/record.csv"));
  CHECK(s.submit(cmd(s, R"({"cmd":"operate"})")) == "the run has ended: press RESET for a new one");
  submit(s, R"({"cmd":"erase"})");
  for (int i = 0; i < 50 && fs::exists(o.out_dir / "take-001"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK_FALSE(fs::exists(o.out_dir / "take-001"));
  s.shutdown();
  // No scratch folder is left behind.
  for (const auto& e : fs::directory_iterator(o.out_dir)) CHECK(e.path().filename().string().rfind(".scratch", 0) != 0);
  fs::remove_all(dir);
}

TEST_CASE("console session: RECORD in HOLD records from that step, and the replay gives it bit for bit") {
  const fs::path dir = temp_dir("midrec");
  SessionOptions o;
  o.script = fs::path(ARFDS_SOURCE_DIR) / "scenarios/nominal_entry.lua";
  o.out_dir = dir / "takes";
  o.write_report = false;
  Session s(o);
  s.start();
  nlohmann::json log = nlohmann::json::array();
  submit(s, R"({"cmd":"watch","names":["h_ft"]})");
  // A live change before the recording starts, RECORD at step 1000, a live change after it.
  submit(s, R"({"cmd":"step","count":600})");
  wait_for(s, [](const nlohmann::json& f) { return f["step"] == 600; }, log);
  submit(s, R"({"cmd":"set","name":"GCNB","value":1.2})");
  submit(s, R"({"cmd":"step","count":400})");
  wait_for(s, [](const nlohmann::json& f) { return f["step"] == 1000; }, log);
  submit(s, R"({"cmd":"record","on":true})");
  wait_for(s, [](const nlohmann::json& f) { return f["rec"] == true; }, log);
  submit(s, R"({"cmd":"step","count":500})");
  wait_for(s, [](const nlohmann::json& f) { return f["step"] == 1500; }, log);
  submit(s, R"({"cmd":"set","name":"GCNB","value":0.9})");
  submit(s, R"({"cmd":"speed","value":"max"})");
  submit(s, R"({"cmd":"operate"})");
  wait_for(s, [](const nlohmann::json& f) { return f["step"] > 12000; }, log);
  submit(s, R"({"cmd":"record","on":false})");
  wait_for(s, [](const nlohmann::json& f) { return f["mode"] == "ENDED"; }, log);
  s.shutdown();

  const fs::path take = o.out_dir / "take-001";
  const auto m = nlohmann::json::parse(slurp(take / "nominal/manifest.json"));
  CHECK(m["console"]["record_from"]["step"] == 1000);
  CHECK(m["console"]["record_from"]["t_s"] == 40.0);  // 1000 steps of 1/25 s
  CHECK(m["console"]["changes"].size() == 3);  // set at 600, set at 1500, stop
  const std::string a = slurp(take / "nominal/record.csv");
  // The first row is after t = 40 s.
  const auto nl = a.find('\n');
  REQUIRE(nl != std::string::npos);
  CHECK(std::stod(a.substr(nl + 1, a.find(',', nl) - nl - 1)) > 40.0);
  CHECK(a.size() > 5000);

  arfds::ScenarioOptions ro;
  ro.out_dir = dir / "replay";
  ro.quiet = true;
  const auto out = arfds::run_scenario(take / "replay.lua", ro);
  INFO(out.error);
  REQUIRE(out.exit_code == 0);
  CHECK(a == slurp(dir / "replay/nominal/record.csv"));
  // The live changes changed the flight: without the one at step 1500 the record differs.
  {
    std::string lua = slurp(take / "replay.lua");
    const auto p = lua.find("-- step 1500");
    REQUIRE(p != std::string::npos);
    const auto b = lua.rfind('\n', p);
    lua.erase(b, lua.find('\n', p) - b);
    std::ofstream(take / "replay_without.lua") << lua;
  }
  ro.out_dir = dir / "without";
  REQUIRE(arfds::run_scenario(take / "replay_without.lua", ro).exit_code == 0);
  const std::string w = slurp(dir / "without/nominal/record.csv");
  const auto upto = [](const std::string& csv, double t_max) {  // the rows at t <= t_max
    std::istringstream in(csv);
    std::string line, rows;
    std::getline(in, line);
    while (std::getline(in, line) && std::stod(line.substr(0, line.find(','))) <= t_max) rows += line + "\n";
    return rows;
  };
  CHECK_FALSE(upto(a, 60.0).empty());
  CHECK(upto(w, 60.0) == upto(a, 60.0));  // the same to step 1500 (t = 60 s)
  CHECK(w.substr(0, a.size()) != a);
  fs::remove_all(dir);
}
