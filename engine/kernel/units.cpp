#include "engine/kernel/units.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace arfds {

namespace {

struct Unit {
  const char* name;
  const char* dim;
  double to_si;
};

constexpr double kPi = 3.14159265358979323846;
// Exact definitions: 1 ft = 0.3048 m, 1 lb (mass) = 0.45359237 kg, g0 = 9.80665 m/s^2,
// 1 nmi = 1852 m.
const Unit kUnits[] = {
    {"m", "L", 1.0},          {"km", "L", 1000.0},         {"ft", "L", 0.3048},
    {"in", "L", 0.0254},      {"nmi", "L", 1852.0},        {"mi", "L", 1609.344},
    {"rad", "A", 1.0},        {"deg", "A", kPi / 180.0},
    {"s", "T", 1.0},          {"min", "T", 60.0},          {"h", "T", 3600.0},
    {"kg", "M", 1.0},         {"slug", "M", 14.593902937206364},
    {"lbm", "M", 0.45359237},
    {"N", "F", 1.0},          {"lb", "F", 4.4482216152605},  {"lbf", "F", 4.4482216152605},
    {"m/s", "V", 1.0},        {"ft/s", "V", 0.3048},       {"fps", "V", 0.3048},
    {"kt", "V", 1852.0 / 3600.0},
    {"deg/s", "W", kPi / 180.0}, {"rad/s", "W", 1.0},
    {"ft/s^2", "Acc", 0.3048}, {"m/s^2", "Acc", 1.0},      {"g", "Acc", 9.80665},
    {"Pa", "P", 1.0},         {"psf", "P", 47.88025898033584}, {"psi", "P", 6894.757293168361},
    {"ft^2", "Ar", 0.09290304}, {"m^2", "Ar", 1.0},
    {"slug-ft^2", "I", 1.3558179483314004}, {"kg-m^2", "I", 1.0},
};

const Unit* find(const std::string& n) {
  for (const auto& u : kUnits)
    if (n == u.name) return &u;
  return nullptr;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

}  // namespace

bool parse_value_with_unit(const std::string& text, double& value, std::string& unit) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  value = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || !std::isfinite(value)) return false;
  // strtod takes "inf", "nan", hex floats: accept only a decimal number.
  for (const char* c = t.c_str(); c != end; ++c)
    if (!(std::isdigit(static_cast<unsigned char>(*c)) || *c == '.' || *c == '-' || *c == '+' || *c == 'e' || *c == 'E'))
      return false;
  unit = trim(std::string(end));
  return true;
}

std::optional<double> convert_unit(double value, const std::string& from, const std::string& to) {
  if (from.empty() || from == to) return value;
  const Unit* f = find(from);
  const Unit* t = find(to);
  if (!f || !t || std::string(f->dim) != t->dim) return std::nullopt;
  return value * (f->to_si / t->to_si);
}

}  // namespace arfds
