// Loads one autopilot figure (models/orbiter/autopilot/*.yaml) alone and drives it through
// engine Simulation: free inputs set by name, evaluate() = the major pass (the listing's
// INT = 1 pass), step() = one integration step followed by the CONVOL/MODLAG-style updates.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <utility>

#include "engine/kernel/diagram.hpp"
#include "engine/kernel/simulation.hpp"

namespace arfds::autopilot_test {

inline std::string figure_path(const std::string& file) {
  return std::string(ARFDS_SOURCE_DIR) + "/models/orbiter/autopilot/" + file;
}

class Figure {
 public:
  explicit Figure(const std::string& file, const std::map<std::string, double>& params = {})
      : d_(Diagram::load(figure_path(file))), sim_(d_) {
    for (const auto& [k, v] : params) sim_.set_param(k, v);
    sim_.options().steps_per_second = 25.0;  // IDELT = 25 (listing 000231): h = 0.04 s
  }
  void set(const std::string& name, double v) {
    // The figures read SINALP, COSALP, TANALP (001572-001576) as inputs beside ALPDG (or
    // instead of it): "alpha_deg" sets those a figure has from the same angle.
    auto id = d_->find_signal(name);
    if (name == "alpha_deg") {
      const double a = v * (std::numbers::pi / 180.0);
      bool any = id.has_value();
      for (const auto& [port, value] : {std::pair{"sin_alpha", std::sin(a)},
                                        std::pair{"cos_alpha", std::cos(a)},
                                        std::pair{"tan_alpha", std::tan(a)}})
        if (auto trig = d_->find_signal(port)) {
          sim_.set_input(*trig, value);
          any = true;
        }
      INFO("input alpha_deg (or sin_alpha, cos_alpha, tan_alpha)");
      REQUIRE(any);
      if (!id) return;
    }
    INFO("input " << name);
    REQUIRE(id.has_value());
    sim_.set_input(*id, v);
  }
  void set(const std::map<std::string, double>& values) {
    for (const auto& [k, v] : values) set(k, v);
  }
  double get(const std::string& name) const { return sim_.signal(name); }
  void evaluate() { sim_.evaluate(); }
  void step() { sim_.step(); }
  double h() const { return sim_.context().h; }
  Simulation& sim() { return sim_; }

 private:
  std::shared_ptr<const Diagram> d_;
  Simulation sim_;
};

// FORTRAN helpers written out independently of the diagrams.
inline double fsign(double a, double b) { return b >= 0.0 ? std::fabs(a) : -std::fabs(a); }
inline double flimit(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
constexpr double kPi = 3.1415926535;  // listing 000241
constexpr double kDtr = kPi / 180.0;

}  // namespace arfds::autopilot_test
