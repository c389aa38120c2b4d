// `arfds schema`: a JSON Schema (draft-07) for diagram files, generated from the block registry
// (every type's parameters, ports and outputs as the type declares them), so that an editor
// with a YAML language server validates and completes diagrams (docs/diagrams.md, "Editor
// support"). The shipped copy, schemas/diagram.schema.json, is this command's output
// (tests/editing/test_schema.cpp).
#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdio>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

#include "apps/commands.hpp"
#include "engine/kernel/diagram.hpp"
#include "engine/kernel/registry.hpp"

namespace {

using arfds::BlockTypeInfo;
using arfds::ParamDoc;
using arfds::ParamType;
using Json = nlohmann::ordered_json;

constexpr const char* kHelp =
    "usage: arfds schema\n"
    "  Print a JSON Schema (draft-07) for diagram YAML files, generated from the block types\n"
    "  linked into this program: each type's parameters (type, unit, meaning, default,\n"
    "  required), input ports and outputs. schemas/diagram.schema.json is this output.\n";

constexpr const char* kIdentifier = "^[A-Za-z_][A-Za-z0-9_]*$";

// The top-level `run_options:` section: each run option (engine/kernel/diagram.hpp kRunOptionKeys)
// names the run parameter it is taken from.
Json run_options_schema() {
  Json props = Json::object();
  for (const auto& k : arfds::kRunOptionKeys)
    props[k.key] = Json{{"type", "string"}, {"pattern", kIdentifier},
                        {"description", std::string("a run parameter; its value is the ") + k.meaning}};
  return Json{{"type", "object"},
              {"description", "run options taken from run parameters (top-level diagram only): OPTION: PARAMETER"},
              {"additionalProperties", false},
              {"properties", props}};
}

// block.port, an input name, sub.export; a leading / names a top-level signal.
constexpr const char* kSignal = "^/?[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)*$";

Json def_ref(const std::string& def) { return Json{{"$ref", "#/definitions/" + def}}; }

// The port name a port's documentation starts with ("udot (optional)" -> "udot"); "" when it
// does not start with one (a free-form description).
std::string port_name(const std::string& doc) {
  std::size_t n = 0;
  while (n < doc.size() && (std::isalnum(static_cast<unsigned char>(doc[n])) || doc[n] == '_')) ++n;
  if (n == 0 || std::isdigit(static_cast<unsigned char>(doc[0]))) return "";
  if (n < doc.size() && doc[n] != ' ' && doc[n] != '(' && doc[n] != '[') return "";
  return doc.substr(0, n);
}

// Named ports, or nullopt-like empty result when the type documents a variable list.
bool named_ports(const std::vector<std::string>& docs, std::vector<std::string>& names) {
  for (const auto& d : docs) {
    if (d.find("..") != std::string::npos) return false;
    const std::string n = port_name(d);
    if (n.empty()) return false;
    names.push_back(n);
  }
  return true;
}

Json default_json(const ParamDoc& p) {
  struct ToJson {
    Json operator()(double v) const { return v; }
    Json operator()(long long v) const { return v; }
    Json operator()(bool v) const { return v; }
    Json operator()(const std::string& v) const { return v; }
    Json operator()(const std::vector<double>& v) const { return v; }
  };
  return std::visit(ToJson{}, *p.default_value);
}

Json param_schema(const ParamDoc& p) {
  Json s;
  std::string desc = p.meaning + " [" + p.unit + "] (" + p.type_text() + "; " +
                     (p.required() ? std::string("required") : "default: " + p.default_text()) + ")";
  if (p.run_parameter) {
    s = def_ref("run_value");
  } else {
    switch (p.type) {
      case ParamType::Real: s = Json{{"type", "number"}}; break;
      case ParamType::Integer: s = Json{{"type", "integer"}}; break;
      case ParamType::Boolean: s = def_ref("flag"); break;
      case ParamType::Text:
        s = Json{{"type", "string"}};
        if (!p.choices.empty()) s["enum"] = p.choices;
        break;
      case ParamType::RealList: s = Json{{"type", "array"}, {"items", {{"type", "number"}}}}; break;
      case ParamType::Structured:
        s = p.value_schema.empty() ? Json::object() : Json::parse(p.value_schema);
        break;
    }
  }
  // $ref siblings are ignored in draft-07: wrap it.
  if (s.contains("$ref")) s = Json{{"allOf", Json::array({s})}};
  s["description"] = desc;
  if (p.default_value) s["default"] = default_json(p);
  return s;
}

Json block_type_schema(const BlockTypeInfo& info) {
  Json props = Json::object();
  props["type"] = Json{{"const", info.type}, {"description", info.summary}};
  // params
  Json pp = Json::object();
  Json required = Json::array();
  for (const ParamDoc& p : info.params) {
    pp[p.name] = param_schema(p);
    if (p.required()) required.push_back(p.name);
  }
  Json params{{"type", "object"}, {"properties", pp}, {"additionalProperties", false}};
  if (!required.empty()) params["required"] = required;
  if (info.params.empty()) params["description"] = "a " + info.type + " block takes no parameters";
  props["params"] = params;
  // inputs
  std::string in_doc;
  for (const auto& d : info.inputs) in_doc += (in_doc.empty() ? "" : ", ") + d;
  std::vector<std::string> ports;
  if (info.inputs.empty()) {
    props["inputs"] = Json{{"description", "a " + info.type + " block has no inputs"},
                           {"anyOf", Json::array({Json{{"type", "object"}, {"maxProperties", 0}},
                                                  Json{{"type", "array"}, {"maxItems", 0}}})}};
  } else if (named_ports(info.inputs, ports)) {
    Json names = ports;
    names.push_back("*");
    props["inputs"] = Json{
        {"description", "ports: " + in_doc},
        {"anyOf", Json::array({Json{{"type", "object"},
                                    {"propertyNames", {{"enum", names}}},
                                    {"additionalProperties", def_ref("signal")}},
                               Json{{"type", "array"}, {"items", def_ref("signal")}, {"maxItems", ports.size()}}})}};
  } else {
    props["inputs"] = Json{{"description", "ports: " + in_doc}, {"allOf", Json::array({def_ref("block_inputs")})}};
  }
  // units: outputs the block has
  std::vector<std::string> outs;
  std::string out_doc;
  for (const auto& d : info.outputs) out_doc += (out_doc.empty() ? "" : ", ") + d;
  if (named_ports(info.outputs, outs) && !outs.empty())
    props["units"] = Json{{"description", "units of outputs: " + out_doc},
                          {"type", "object"},
                          {"propertyNames", {{"enum", outs}}},
                          {"additionalProperties", {{"type", "string"}}}};
  Json s{{"description", info.type + ": " + info.summary}, {"properties", props}};
  if (!required.empty()) s["required"] = Json::array({"params"});
  return s;
}

Json diagram_schema() {
  const auto& all = arfds::BlockRegistry::instance().all();
  Json defs = Json::object();
  defs["identifier"] = Json{{"type", "string"}, {"pattern", kIdentifier}};
  defs["signal"] = Json{{"type", "string"}, {"pattern", kSignal},
                        {"description", "block.port, block (its first output), an input name, sub.export; /x from the top level"}};
  defs["block_inputs"] = Json{
      {"description", "{port: signal} or [signal, ...] in the block's port order"},
      {"anyOf", Json::array({Json{{"type", "object"}, {"additionalProperties", def_ref("signal")}},
                             Json{{"type", "array"}, {"items", def_ref("signal")}}})}};
  defs["run_value"] = Json{
      {"description", "a number, the name of a run parameter, or {value, unit} in the block's unit"},
      {"anyOf", Json::array({Json{{"type", "number"}}, def_ref("identifier"),
                             Json{{"type", "object"},
                                  {"required", Json::array({"value", "unit"})},
                                  {"additionalProperties", false},
                                  {"properties", {{"value", {{"anyOf", Json::array({Json{{"type", "number"}}, def_ref("identifier")})}}},
                                                  {"unit", {{"type", "string"}}}}}}})}};
  defs["flag"] = Json{{"description", "true or false (or 1 or 0)"},
                      {"anyOf", Json::array({Json{{"type", "boolean"}}, Json{{"enum", Json::array({0, 1})}}})}};
  const Json period{{"anyOf", Json::array({Json{{"type", "number"}, {"exclusiveMinimum", 0}}, def_ref("identifier")})}};
  defs["rate"] = Json{
      {"description", "continuous (default), step, or {sampled: T, when: SWITCH}: T in s or a run parameter"},
      {"anyOf", Json::array({Json{{"enum", Json::array({"continuous", "step"})}},
                             Json{{"type", "object"},
                                  {"additionalProperties", false},
                                  {"properties", {{"sampled", period}, {"step", Json::object()}, {"when", def_ref("signal")}}}}})}};
  defs["run_parameter"] = Json{
      {"type", "object"},
      {"required", Json::array({"value", "unit"})},
      {"additionalProperties", false},
      {"properties", {{"value", {{"type", "number"}}},
                      {"unit", {{"type", "string"}, {"description", "\"-\" for none"}}},
                      {"doc", {{"type", "string"}}}}}};
  defs["subsystem"] = Json{
      {"type", "object"},
      {"description", "an included diagram: its inputs bound to signals of this file"},
      {"required", Json::array({"name", "file"})},
      {"additionalProperties", false},
      {"properties", {{"name", def_ref("identifier")},
                      {"file", {{"type", "string"}, {"description", "diagram file, relative to this one"}}},
                      {"inputs", {{"type", "object"}, {"additionalProperties", def_ref("signal")}}},
                      {"rate", def_ref("rate")},
                      {"doc", {{"type", "string"}}}}}};
  Json types = Json::array();
  Json by_type = Json::array();
  for (const auto& [type, info] : all) {
    types.push_back(type);
    defs["block_" + type] = block_type_schema(info);
    by_type.push_back(Json{{"if", {{"properties", {{"type", {{"const", type}}}}}, {"required", Json::array({"type"})}}},
                           {"then", def_ref("block_" + type)}});
  }
  defs["block"] = Json{
      {"type", "object"},
      {"required", Json::array({"name", "type"})},
      {"additionalProperties", false},
      {"properties", {{"name", def_ref("identifier")},
                      {"type", {{"enum", types}, {"description", "a block type (arfds blocks)"}}},
                      {"inputs", def_ref("block_inputs")},
                      {"params", {{"type", "object"}}},
                      {"rate", def_ref("rate")},
                      {"units", {{"type", "object"}, {"additionalProperties", {{"type", "string"}}}}},
                      {"doc", {{"type", "string"}}}}},
      {"allOf", by_type}};
  Json s;
  s["$schema"] = "http://json-schema.org/draft-07/schema#";
  s["$id"] = "https://arfds.invalid/schemas/diagram.schema.json";
  s["title"] = "arfds block diagram";
  s["description"] = "A diagram file (docs/diagrams.md). Generated by `arfds schema` from the block registry.";
  s["type"] = "object";
  s["required"] = Json::array({"diagram"});
  s["additionalProperties"] = false;
  s["properties"] = Json{
      {"diagram", {{"type", "string"}, {"description", "the diagram's name"}}},
      {"doc", {{"type", "string"}}},
      {"parameters", {{"type", "object"},
                      {"description", "run parameters NAME: {value, unit, doc}"},
                      {"propertyNames", {{"pattern", kIdentifier}}},
                      {"additionalProperties", def_ref("run_parameter")}}},
      {"parameters_from", {{"type", "array"},
                           {"description", "run parameters kept in data files: sections of NAME: {value, unit, doc}"},
                           {"items", {{"type", "object"},
                                      {"required", Json::array({"file", "sections"})},
                                      {"additionalProperties", false},
                                      {"properties", {{"file", {{"type", "string"}}},
                                                      {"sections", {{"type", "array"}, {"items", {{"type", "string"}}}}}}}}}}},
      {"inputs", {{"type", "array"}, {"items", def_ref("identifier")},
                  {"description", "names the includer binds; at the top level, free signals a run sets"}}},
      {"blocks", {{"type", "array"}, {"items", def_ref("block")}}},
      {"outputs", {{"type", "object"}, {"description", "export: signal"},
                   {"propertyNames", {{"pattern", kIdentifier}}}, {"additionalProperties", def_ref("signal")}}},
      {"subsystems", {{"type", "array"}, {"items", def_ref("subsystem")}}},
      {"rate", def_ref("rate")},
      {"run_options", run_options_schema()}};
  s["definitions"] = defs;
  return s;
}

int cmd_schema(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::cout << kHelp;
    return 0;
  }
  if (argc > 1) {
    std::cerr << "arfds: schema: takes no arguments\n" << kHelp;
    return 2;
  }
  std::cout << diagram_schema().dump(2) << "\n";
  return 0;
}

const arfds::app::CommandRegistrar reg{"schema", "print the JSON Schema of diagram files (from the block registry)",
                                       &cmd_schema};

}  // namespace
