#include "console/protocol.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace arfds::console {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::Reset: return "RESET";
    case Mode::Hold: return "HOLD";
    case Mode::Operate: return "OPERATE";
    case Mode::Ended: return "ENDED";
  }
  return "?";
}

void Catalogue::add_param(Param p) {
  param_index.emplace(p.name, params.size());
  params.push_back(std::move(p));
}
void Catalogue::add_signal(Signal s) {
  signal_index.emplace(s.name, signals.size());
  signals.push_back(std::move(s));
}
const Catalogue::Param* Catalogue::param(const std::string& n) const {
  auto it = param_index.find(n);
  return it == param_index.end() ? nullptr : &params[it->second];
}
const Catalogue::Signal* Catalogue::signal(const std::string& n) const {
  auto it = signal_index.find(n);
  return it == signal_index.end() ? nullptr : &signals[it->second];
}

namespace {

using nlohmann::json;

Parsed fail(std::string why) { return Parsed{std::nullopt, std::move(why)}; }

// A number field: present, a JSON number (not a string, not null), finite, |v| <= limit.
std::optional<std::string> number(const json& j, const char* key, double limit, double& out) {
  auto it = j.find(key);
  if (it == j.end()) return std::string("missing \"") + key + "\"";
  if (!it->is_number()) return std::string("\"") + key + "\" must be a number, not " + it->type_name();
  const double v = it->get<double>();
  if (!std::isfinite(v)) return std::string("\"") + key + "\" must be finite";
  if (std::abs(v) > limit) {
    char b[96];
    std::snprintf(b, sizeof b, "\"%s\" = %.6g is out of range (|value| <= %.6g)", key, v, limit);
    return std::string(b);
  }
  out = v;
  return std::nullopt;
}

std::optional<std::string> name_field(const json& j, std::string& out) {
  auto it = j.find("name");
  if (it == j.end()) return std::string("missing \"name\"");
  if (!it->is_string()) return std::string("\"name\" must be a string");
  out = it->get<std::string>();
  if (out.empty() || out.size() > 200) return std::string("\"name\" must be 1-200 characters");
  return std::nullopt;
}

}  // namespace

Parsed parse_command(const std::string& body, const Catalogue& cat) {
  if (body.size() > 4096) return fail("command too long");
  json j = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return fail("the command is not valid JSON");
  if (!j.is_object()) return fail("the command must be a JSON object");
  auto c = j.find("cmd");
  if (c == j.end() || !c->is_string()) return fail("missing \"cmd\" (a string)");
  const std::string cmd = c->get<std::string>();
  static const std::unordered_map<std::string, std::vector<std::string>> allowed = {
      {"reset", {}}, {"hold", {}}, {"operate", {}}, {"step", {"count"}}, {"speed", {"value"}},
      {"record", {"on"}}, {"erase", {}}, {"set", {"name", "value"}}, {"input", {"name", "value"}},
      {"override", {"name", "value"}}, {"release", {"name"}}, {"claim", {}}, {"watch", {"names"}}};
  auto a = allowed.find(cmd);
  if (a == allowed.end()) return fail("unknown command \"" + cmd + "\"");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "cmd") continue;
    bool ok = false;
    for (const auto& k : a->second) ok = ok || k == it.key();
    if (!ok) return fail("\"" + cmd + "\" takes no field \"" + it.key() + "\"");
  }
  Command out;
  if (cmd == "reset") out.kind = Kind::Reset;
  else if (cmd == "hold") out.kind = Kind::Hold;
  else if (cmd == "operate") out.kind = Kind::Operate;
  else if (cmd == "erase") out.kind = Kind::Erase;
  else if (cmd == "claim") out.kind = Kind::Claim;
  else if (cmd == "watch") {
    out.kind = Kind::Watch;
    if (!j.contains("names") || !j["names"].is_array()) return fail("watch: \"names\" must be a list of signal names");
    if (j["names"].size() > kMaxWatched) return fail("watch: at most " + std::to_string(kMaxWatched) + " signals");
    for (const auto& n : j["names"]) {
      if (!n.is_string()) return fail("watch: every name must be a string");
      const std::string s = n.get<std::string>();
      if (!cat.signal(s)) return fail("unknown signal \"" + s + "\"");
      out.names.push_back(s);
    }
  }
  else if (cmd == "step") {
    out.kind = Kind::Step;
    if (j.contains("count")) {
      const json& n = j["count"];
      if (!n.is_number_integer()) return fail("\"count\" must be a whole number");
      const auto v = n.get<std::int64_t>();
      if (v < 1 || v > kMaxStepCount) return fail("\"count\" must be 1 to " + std::to_string(kMaxStepCount));
      out.count = v;
    }
  } else if (cmd == "speed") {
    out.kind = Kind::Speed;
    if (j.contains("value") && j["value"].is_string() && j["value"].get<std::string>() == "max") {
      out.value = 0.0;
    } else {
      if (auto e = number(j, "value", kMaxSpeed, out.value)) return fail("speed: " + *e + " or \"max\"");
      if (out.value < kMinSpeed) return fail("speed must be at least 0.01 times real time, or \"max\"");
    }
  } else if (cmd == "record") {
    out.kind = Kind::Record;
    if (!j.contains("on") || !j["on"].is_boolean()) return fail("record: \"on\" must be true or false");
    out.on = j["on"].get<bool>();
  } else {
    if (auto e = name_field(j, out.name)) return fail(cmd + ": " + *e);
    if (cmd == "set") {
      out.kind = Kind::Set;
      const auto* p = cat.param(out.name);
      if (!p) return fail("unknown parameter \"" + out.name + "\"");
      if (auto e = number(j, "value", kMaxMagnitude, out.value)) return fail(out.name + ": " + *e);
      if (p->is_switch && out.value != 0.0 && out.value != 1.0)
        return fail(out.name + " is a switch: 0 or 1");
    } else {
      const auto* s = cat.signal(out.name);
      if (!s) return fail("unknown signal \"" + out.name + "\"");
      if (cmd == "input") {
        out.kind = Kind::Input;
        if (!s->free_input) return fail("\"" + out.name + "\" is computed by a block: override it instead");
      } else if (cmd == "override") {
        out.kind = Kind::Override;
        if (s->free_input) return fail("\"" + out.name + "\" is a free input: set it with input");
      } else {
        out.kind = Kind::Release;
        if (s->free_input) return fail("\"" + out.name + "\" is a free input: nothing to release");
      }
      if (out.kind != Kind::Release)
        if (auto e = number(j, "value", kMaxMagnitude, out.value)) return fail(out.name + ": " + *e);
    }
  }
  return Parsed{out, ""};
}

std::string check_mode(const Command& c, Mode m) {
  switch (c.kind) {
    case Kind::Set:  // in HOLD and OPERATE a live change, which the run may still refuse
      if (m == Mode::Ended) return "the run has ended: press RESET for a new one";
      return "";
    case Kind::Operate:
    case Kind::Step:
      if (m == Mode::Ended) return "the run has ended: press RESET for a new one";
      return "";
    case Kind::Hold:
      if (m == Mode::Ended) return "the run has ended: press RESET for a new one";
      return "";
    case Kind::Input:
    case Kind::Override:
    case Kind::Release:
      if (m == Mode::Ended) return "the run has ended: press RESET for a new one";
      return "";
    case Kind::Record:
      if (c.on && m == Mode::Ended) return "the run has ended: press RESET, then RECORD";
      return "";
    case Kind::Erase:
      if (m == Mode::Operate) return "ERASE in RESET, HOLD or after the run, not during OPERATE";
      return "";
    default:
      return "";
  }
}

}  // namespace arfds::console
