// The console's command protocol (console/protocol.hpp): what parses, what is refused and
// why, and which modes allow what. The catalogue here is made by hand, so each refusal is
// checked against a known name, unit and kind.
#include <catch2/catch.hpp>

#include "console/protocol.hpp"

using namespace arfds::console;

namespace {

Catalogue cat() {
  Catalogue c;
  c.add_param({"GCNB", "-", "gain on Cn_beta", 1.0, false});
  c.add_param({"FS1", "bool", "function switch 1", 0.0, true});
  c.add_signal({"guidance.bank_cmd_deg", "deg", false});
  c.add_signal({"wind_fps", "ft/s", true});
  return c;
}

Command ok(const std::string& body) {
  const Parsed p = parse_command(body, cat());
  INFO(body << " -> " << p.error);
  REQUIRE(p.command);
  REQUIRE(p.error.empty());
  return *p.command;
}

std::string refused(const std::string& body) {
  const Parsed p = parse_command(body, cat());
  INFO(body);
  REQUIRE_FALSE(p.command);
  REQUIRE_FALSE(p.error.empty());
  return p.error;
}

}  // namespace

TEST_CASE("console protocol: every command parses with its fields") {
  CHECK(ok(R"({"cmd":"reset"})").kind == Kind::Reset);
  CHECK(ok(R"({"cmd":"hold"})").kind == Kind::Hold);
  CHECK(ok(R"({"cmd":"operate"})").kind == Kind::Operate);
  CHECK(ok(R"({"cmd":"step"})").count == 1);
  CHECK(ok(R"({"cmd":"step","count":25})").count == 25);
  CHECK(ok(R"({"cmd":"speed","value":200})").value == 200.0);
  CHECK(ok(R"({"cmd":"speed","value":"max"})").value == 0.0);
  CHECK(ok(R"({"cmd":"record","on":true})").on);
  CHECK_FALSE(ok(R"({"cmd":"record","on":false})").on);
  CHECK(ok(R"({"cmd":"erase"})").kind == Kind::Erase);
  const Command s = ok(R"({"cmd":"set","name":"GCNB","value":1.25})");
  CHECK((s.kind == Kind::Set && s.name == "GCNB" && s.value == 1.25));
  CHECK(ok(R"({"cmd":"set","name":"FS1","value":1})").value == 1.0);
  const Command o = ok(R"({"cmd":"override","name":"guidance.bank_cmd_deg","value":-30.5})");
  CHECK((o.kind == Kind::Override && o.value == -30.5));
  CHECK(ok(R"({"cmd":"release","name":"guidance.bank_cmd_deg"})").kind == Kind::Release);
  CHECK(ok(R"({"cmd":"input","name":"wind_fps","value":20})").kind == Kind::Input);
  CHECK(ok(R"({"cmd":"watch","names":["wind_fps","guidance.bank_cmd_deg"]})").names.size() == 2);
  CHECK(ok(R"({"cmd":"claim"})").kind == Kind::Claim);
}

TEST_CASE("console protocol: malformed requests are refused with a reason") {
  CHECK(refused("") == "the command is not valid JSON");
  CHECK(refused("{\"cmd\":") == "the command is not valid JSON");
  CHECK(refused("[1,2]") == "the command must be a JSON object");
  CHECK(refused(R"({"name":"GCNB"})") == "missing \"cmd\" (a string)");
  CHECK(refused(R"x({"cmd":"lua","code":"os.exit()"})x") == "unknown command \"lua\"");
  CHECK(refused(R"({"cmd":"reset","file":"/etc/passwd"})") == "\"reset\" takes no field \"file\"");
  CHECK(refused(std::string(5000, ' ')) == "command too long");
}

TEST_CASE("console protocol: values must be numbers, finite and in range") {
  CHECK(refused(R"({"cmd":"set","name":"GCNB","value":"1.1"})") == "GCNB: \"value\" must be a number, not string");
  CHECK(refused(R"({"cmd":"set","name":"GCNB","value":null})") == "GCNB: \"value\" must be a number, not null");
  CHECK(refused(R"({"cmd":"set","name":"GCNB","value":true})") == "GCNB: \"value\" must be a number, not boolean");
  CHECK(refused(R"({"cmd":"set","name":"GCNB"})") == "GCNB: missing \"value\"");
  // JSON has no NaN; the literal is a syntax error, as is Infinity.
  CHECK(refused(R"({"cmd":"set","name":"GCNB","value":NaN})") == "the command is not valid JSON");
  CHECK(refused(R"({"cmd":"set","name":"GCNB","value":Infinity})") == "the command is not valid JSON");
  // 1e400 overflows a double: refused, never +inf.
  CHECK_FALSE(parse_command(R"({"cmd":"set","name":"GCNB","value":1e400})", cat()).command);
  CHECK(refused(R"({"cmd":"set","name":"GCNB","value":1e20})").find("out of range") != std::string::npos);
  CHECK(ok(R"({"cmd":"set","name":"GCNB","value":1e9})").value == 1e9);
  CHECK(ok(R"({"cmd":"set","name":"GCNB","value":-1e-300})").value == -1e-300);
  CHECK(refused(R"({"cmd":"set","name":"FS1","value":0.5})") == "FS1 is a switch: 0 or 1");
  CHECK(refused(R"({"cmd":"set","name":"NOPE","value":1})") == "unknown parameter \"NOPE\"");
  CHECK(refused(R"({"cmd":"override","name":"nope","value":1})") == "unknown signal \"nope\"");
  CHECK(refused(R"({"cmd":"override","name":"wind_fps","value":1})") == "\"wind_fps\" is a free input: set it with input");
  CHECK(refused(R"({"cmd":"input","name":"guidance.bank_cmd_deg","value":1})") ==
        "\"guidance.bank_cmd_deg\" is computed by a block: override it instead");
  CHECK(refused(R"({"cmd":"speed","value":0})").find("at least 0.01") != std::string::npos);
  CHECK(refused(R"({"cmd":"speed","value":1e6})").find("out of range") != std::string::npos);
  CHECK(refused(R"({"cmd":"speed","value":"fast"})").find("\"max\"") != std::string::npos);
  CHECK(refused(R"({"cmd":"step","count":0})") == "\"count\" must be 1 to 1000000");
  CHECK(refused(R"({"cmd":"step","count":1.5})") == "\"count\" must be a whole number");
  CHECK(refused(R"({"cmd":"record"})") == "record: \"on\" must be true or false");
  CHECK(refused(R"({"cmd":"set","name":7,"value":1})") == "set: \"name\" must be a string");
  CHECK(refused(R"({"cmd":"watch","names":["nope"]})") == "unknown signal \"nope\"");
  std::string many = R"({"cmd":"watch","names":[)";
  for (int i = 0; i < 65; ++i) many += std::string(i ? "," : "") + "\"wind_fps\"";
  CHECK(refused(many + "]}") == "watch: at most 64 signals");
}

TEST_CASE("console protocol: what each mode allows") {
  auto cmd = [](const std::string& b) { return *parse_command(b, cat()).command; };
  const Command set = cmd(R"({"cmd":"set","name":"GCNB","value":2})");
  CHECK(check_mode(set, Mode::Reset).empty());
  CHECK(check_mode(set, Mode::Hold).empty());  // a live change (the run may refuse it)
  CHECK(check_mode(set, Mode::Operate).empty());
  CHECK_FALSE(check_mode(set, Mode::Ended).empty());
  const Command ovr = cmd(R"({"cmd":"override","name":"guidance.bank_cmd_deg","value":2})");
  for (Mode m : {Mode::Reset, Mode::Hold, Mode::Operate}) CHECK(check_mode(ovr, m).empty());
  CHECK_FALSE(check_mode(ovr, Mode::Ended).empty());
  const Command rec = cmd(R"({"cmd":"record","on":true})");
  for (Mode m : {Mode::Reset, Mode::Hold, Mode::Operate}) CHECK(check_mode(rec, m).empty());
  CHECK_FALSE(check_mode(rec, Mode::Ended).empty());
  CHECK(check_mode(cmd(R"({"cmd":"record","on":false})"), Mode::Operate).empty());
  CHECK_FALSE(check_mode(cmd(R"({"cmd":"operate"})"), Mode::Ended).empty());
  CHECK(check_mode(cmd(R"({"cmd":"reset"})"), Mode::Ended).empty());
  CHECK_FALSE(check_mode(cmd(R"({"cmd":"erase"})"), Mode::Operate).empty());
}
