#include "engine/kernel/param_doc.hpp"

#include <cstdio>

namespace arfds {
namespace {
std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  // The shortest text that reads back the same (0.1, not 0.10000000000000001).
  for (int prec = 1; prec <= 17; ++prec) {
    char s[32];
    std::snprintf(s, sizeof s, "%.*g", prec, v);
    if (std::strtod(s, nullptr) == v) return s;
  }
  return buf;
}

ParamDoc make(std::string name, std::string unit, std::string meaning, ParamType type, bool run) {
  ParamDoc p;
  p.name = std::move(name);
  p.unit = std::move(unit);
  p.meaning = std::move(meaning);
  p.type = type;
  p.run_parameter = run;
  return p;
}
ParamDoc with_default(ParamDoc p, ParamValue v) {
  p.default_value = std::move(v);
  return p;
}
}  // namespace

std::string ParamDoc::default_text() const {
  if (!default_from.empty()) return default_from;
  if (!default_value) return "required";
  struct Print {
    std::string operator()(double v) const { return number_text(v); }
    std::string operator()(long long v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return v.empty() ? "\"\"" : v; }
    std::string operator()(const std::vector<double>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number_text(v[i]);
      return s + "]";
    }
  };
  return std::visit(Print{}, *default_value);
}

std::string ParamDoc::type_text() const {
  std::string t;
  switch (type) {
    case ParamType::Real: t = "real"; break;
    case ParamType::Integer: t = "integer"; break;
    case ParamType::Boolean: t = "boolean"; break;
    case ParamType::Text: t = "text"; break;
    case ParamType::RealList: t = "list of reals"; break;
    case ParamType::Structured: t = "structured"; break;
  }
  return run_parameter ? t + ", run parameter" : t;
}

namespace pd {
ParamDoc run(std::string n, std::string u, std::string m) { return make(std::move(n), std::move(u), std::move(m), ParamType::Real, true); }
ParamDoc run(std::string n, std::string u, std::string m, double d) { return with_default(run(std::move(n), std::move(u), std::move(m)), d); }
ParamDoc run_from(std::string n, std::string u, std::string m, std::string source) {
  ParamDoc p = run(std::move(n), std::move(u), std::move(m));
  p.default_from = std::move(source);
  return p;
}
ParamDoc real(std::string n, std::string u, std::string m) { return make(std::move(n), std::move(u), std::move(m), ParamType::Real, false); }
ParamDoc real(std::string n, std::string u, std::string m, double d) { return with_default(real(std::move(n), std::move(u), std::move(m)), d); }
ParamDoc integer(std::string n, std::string u, std::string m) { return make(std::move(n), std::move(u), std::move(m), ParamType::Integer, false); }
ParamDoc integer(std::string n, std::string u, std::string m, long long d) { return with_default(integer(std::move(n), std::move(u), std::move(m)), d); }
ParamDoc boolean(std::string n, std::string m) { return make(std::move(n), "-", std::move(m), ParamType::Boolean, false); }
ParamDoc boolean(std::string n, std::string m, bool d) { return with_default(boolean(std::move(n), std::move(m)), d); }
ParamDoc text(std::string n, std::string m) { return make(std::move(n), "-", std::move(m), ParamType::Text, false); }
ParamDoc text(std::string n, std::string m, std::string d) { return with_default(text(std::move(n), std::move(m)), std::move(d)); }
ParamDoc path(std::string n, std::string m) { return make(std::move(n), "path", std::move(m), ParamType::Text, false); }
ParamDoc path(std::string n, std::string m, std::string d) { return with_default(path(std::move(n), std::move(m)), std::move(d)); }
ParamDoc reals(std::string n, std::string u, std::string m) { return make(std::move(n), std::move(u), std::move(m), ParamType::RealList, false); }
ParamDoc reals(std::string n, std::string u, std::string m, std::vector<double> d) {
  return with_default(reals(std::move(n), std::move(u), std::move(m)), std::move(d));
}
ParamDoc structured(std::string n, std::string m) { return make(std::move(n), "-", std::move(m), ParamType::Structured, false); }
}  // namespace pd

}  // namespace arfds
