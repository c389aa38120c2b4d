// rocket_engine: a data-driven rocket engine. Thrust T (lbf) and specific impulse Isp (s),
// each a constant or a table (blocks/table_nd.hpp long CSV) whose axes are named from
// time_s (since ignition), throttle, altitude_ft, mach; the propellant flow
// mdot = T / (Isp g0), g0 = 9.80665 m/s^2 = 32.17404856 ft/s^2. Without a throttle axis the
// throttle input scales the thrust (T = throttle * T_table; Isp unchanged). The thrust acts
// along body +x at the point (x, y, z)_ft from the CG, so its moment about the CG is
// r x F = (0, z T, -y T). Off (T = 0, mdot = 0) before ignition_s, when `enable` is 0 (a
// staging event), or when the connected propellant_slug is used up.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include "blocks/table_nd.hpp"
#include "engine/kernel/block.hpp"
#include "engine/kernel/block_setup.hpp"
#include "engine/kernel/error.hpp"
#include "engine/kernel/registry.hpp"
namespace arfds {
namespace {
constexpr double kG0FtS2 = 9.80665 / 0.3048;

enum class Axis : std::uint8_t { Time, Throttle, Altitude, Mach };

struct Data {  // a constant or a table, with the signal each axis reads
  std::shared_ptr<const TableND> table;
  std::uint32_t value_param = 0;
  Axis axis[TableND::kMaxDims];
  bool uses_throttle = false;
};

class RocketEngine final : public Block {
 public:
  explicit RocketEngine(BlockSetup& s) {
    throttle_ = s.optional_input("throttle");
    altitude_ = s.optional_input("altitude_ft");
    mach_ = s.optional_input("mach");
    enable_ = s.optional_input("enable");
    propellant_ = s.optional_input("propellant_slug");
    read(s, thrust_, "thrust_lbf", "thrust_file", "lbf", "thrust at full throttle");
    read(s, isp_, "isp_s", "isp_file", "s", "specific impulse");
    ignition_ = s.param("ignition_s");
    rx_ = s.param("x_ft");
    ry_ = s.param("y_ft");
    rz_ = s.param("z_ft");
    t_ = s.output("thrust_lbf", SigType::Real, "lbf");
    mdot_ = s.output("mdot_slug_s", SigType::Real, "slug/s");
    fx_ = s.output("Fx_lbf", SigType::Real, "lbf");
    fy_ = s.output("Fy_lbf", SigType::Real, "lbf");
    fz_ = s.output("Fz_lbf", SigType::Real, "lbf");
    l_ = s.output("L_ftlbf", SigType::Real, "ft-lbf");
    m_ = s.output("M_ftlbf", SigType::Real, "ft-lbf");
    n_ = s.output("N_ftlbf", SigType::Real, "ft-lbf");
  }
  void output(Context& c) const override {
    const double since = c.t - param(c, ignition_);
    bool on = since >= 0.0;
    if (enable_ && in(c, *enable_) == 0.0) on = false;
    if (propellant_ && !(in(c, *propellant_) > 0.0)) on = false;
    double thrust = 0.0, mdot = 0.0;
    if (on) {
      thrust = eval(c, thrust_, since);
      if (throttle_ && !thrust_.uses_throttle) thrust *= in(c, *throttle_);
      const double isp = eval(c, isp_, since);
      if (!(isp > 0.0)) throw RunError("block '" + path() + "': specific impulse " + std::to_string(isp) + " s is not positive");
      mdot = thrust / (isp * kG0FtS2);
    }
    out(c, t_, thrust);
    out(c, mdot_, mdot);
    out(c, fx_, thrust);
    out(c, fy_, 0.0);
    out(c, fz_, 0.0);
    out(c, l_, 0.0);
    out(c, m_, param(c, rz_) * thrust);
    out(c, n_, -param(c, ry_) * thrust);
  }

 private:
  void read(BlockSetup& s, Data& d, const char* key, const char* file_key, const char* unit, const char* meaning) {
    if (s.has(file_key)) {
      const auto file = s.resolve_path(s.text(file_key));
      d.table = s.shared<TableND>(file.string(), [&] { return TableND::load_csv(file.string()); });
      for (std::size_t k = 0; k < d.table->dims(); ++k) {
        const std::string& a = d.table->axis_names()[k];
        if (a == "time_s") d.axis[k] = Axis::Time;
        else if (a == "throttle") d.axis[k] = Axis::Throttle, d.uses_throttle = true;
        else if (a == "altitude_ft") d.axis[k] = Axis::Altitude;
        else if (a == "mach") d.axis[k] = Axis::Mach;
        else s.fail(std::string(file_key) + ": axis '" + a + "' (time_s, throttle, altitude_ft, mach are)");
        if ((d.axis[k] == Axis::Throttle && !throttle_) || (d.axis[k] == Axis::Altitude && !altitude_) ||
            (d.axis[k] == Axis::Mach && !mach_))
          s.fail(std::string(file_key) + ": the table's axis '" + a + "' needs that input connected");
      }
    } else {
      // Declared pd::run_from: required unless the table is given.
      if (!s.has(key)) s.fail(std::string("missing parameter '") + key + "' (" + meaning + ", " + unit + ") or '" + file_key + "'");
      d.value_param = s.param(key, 0.0);
    }
  }
  double eval(const Context& c, const Data& d, double since) const {
    if (!d.table) return param(c, d.value_param);
    double x[TableND::kMaxDims];
    for (std::size_t k = 0; k < d.table->dims(); ++k) {
      switch (d.axis[k]) {
        case Axis::Time: x[k] = since; break;
        case Axis::Throttle: x[k] = in(c, *throttle_); break;
        case Axis::Altitude: x[k] = in(c, *altitude_); break;
        case Axis::Mach: x[k] = in(c, *mach_); break;
      }
    }
    return d.table->eval(x);
  }
  std::optional<std::uint32_t> throttle_, altitude_, mach_, enable_, propellant_;
  Data thrust_, isp_;
  std::uint32_t ignition_ = 0, rx_ = 0, ry_ = 0, rz_ = 0;
  std::uint32_t t_ = 0, mdot_ = 0, fx_ = 0, fy_ = 0, fz_ = 0, l_ = 0, m_ = 0, n_ = 0;
};
}  // namespace
ARFDS_REGISTER_BLOCK(RocketEngine, "rocket_engine",
    "rocket engine from data: thrust and Isp (constants or tables in time_s, throttle, altitude_ft, mach), "
    "mdot = T/(Isp g0), force along body +x at (x, y, z) from the CG and its moment about the CG",
    (std::vector<ParamDoc>{pd::run_from("thrust_lbf", "lbf", "thrust (full throttle), constant", "thrust_file when given"),
                           pd::path("thrust_file", "CSV table of thrust_lbf in time_s, throttle, altitude_ft, mach (instead of thrust_lbf)", ""),
                           pd::run_from("isp_s", "s", "specific impulse, constant", "isp_file when given"),
                           pd::path("isp_file", "CSV table of isp_s in time_s, throttle, altitude_ft, mach (instead of isp_s)", ""),
                           pd::run("ignition_s", "s", "ignition time (time_s axis counts from it)", 0.0),
                           pd::run("x_ft", "ft", "thrust point ahead of the CG (body x)", 0.0),
                           pd::run("y_ft", "ft", "thrust point right of the CG (body y)", 0.0),
                           pd::run("z_ft", "ft", "thrust point below the CG (body z)", 0.0)}),
    (std::vector<std::string>{"throttle (optional, -)", "altitude_ft (optional)", "mach (optional)",
                              "enable (optional; 0 = off)", "propellant_slug (optional; <= 0: off)"}),
    (std::vector<std::string>{"thrust_lbf", "mdot_slug_s", "Fx_lbf", "Fy_lbf", "Fz_lbf", "L_ftlbf", "M_ftlbf", "N_ftlbf"}))
}  // namespace arfds
