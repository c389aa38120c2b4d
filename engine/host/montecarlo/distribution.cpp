#include "engine/host/montecarlo/distribution.hpp"

#include <cmath>

#include "engine/kernel/error.hpp"
#include "engine/host/recorder.hpp"

namespace arfds::mc {

namespace {
// Standard normal CDF, for the acceptance probability of a truncation window.
double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }
// mean + sd z stays finite for every draw: no standard normal draw of doubles reaches 40.
bool draws_fit(double mean, double sd) { return std::isfinite(mean + 40.0 * sd) && std::isfinite(mean - 40.0 * sd); }
}  // namespace

void Distribution::validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  switch (kind) {
    case Kind::Constant:
      if (!finite(mean)) throw RunError("the value must be finite");
      break;
    case Kind::Normal:
      if (!finite(mean) || !finite(sd) || sd < 0.0) throw RunError("normal: mean finite and sd >= 0 required");
      if (!draws_fit(mean, sd)) throw RunError("normal: mean +- 40 sd must be a finite number (draws would overflow to inf)");
      break;
    case Kind::Uniform:
      if (!finite(lo) || !finite(hi) || !(lo <= hi)) throw RunError("uniform: finite lo <= hi required");
      // lo + (hi - lo) u: -1e308 .. 1e308 drew inf every time.
      if (!finite(hi - lo)) throw RunError("uniform: hi - lo must be a finite number (draws would overflow to inf)");
      break;
    case Kind::TruncatedNormal: {
      if (!finite(mean) || !finite(sd) || sd < 0.0) throw RunError("truncated normal: mean finite and sd >= 0 required");
      if (std::isnan(lo) || std::isnan(hi) || !(lo <= hi)) throw RunError("truncated normal: lo <= hi required");
      if (!draws_fit(mean, sd))
        throw RunError("truncated normal: mean +- 40 sd must be a finite number (draws would overflow to inf)");
      if (sd == 0.0) {
        if (mean < lo || mean > hi) throw RunError("truncated normal: sd = 0 and the mean is outside [lo, hi]");
        break;
      }
      // Rejection sampling: refuse windows that would take more than ~1000 tries a draw.
      const double p = phi((hi - mean) / sd) - phi((lo - mean) / sd);
      if (!(p >= 1e-3))
        throw RunError("truncated normal: the window [lo, hi] holds less than 0.1 % of the normal (" +
                       format_double(p) + ")");
      break;
    }
    case Kind::Choice:
      if (values.empty()) throw RunError("choice: at least one value required");
      for (double v : values)
        if (!finite(v)) throw RunError("choice: values must be finite");
      if (!weights.empty()) {
        if (weights.size() != values.size()) throw RunError("choice: one weight per value required");
        double sum = 0.0;
        for (double w : weights) {
          if (!finite(w) || w < 0.0) throw RunError("choice: weights must be finite and >= 0");
          sum += w;
        }
        if (!(sum > 0.0)) throw RunError("choice: the weights add up to 0");
        // An infinite total picked the last value every time.
        if (!finite(sum)) throw RunError("choice: the weights add up to more than a double holds");
      }
      break;
  }
}

double Distribution::sample(Stream& s) const {
  switch (kind) {
    case Kind::Constant: return mean;
    case Kind::Normal: return mean + sd * s.normal();
    case Kind::Uniform: return lo + (hi - lo) * s.uniform01();
    case Kind::TruncatedNormal: {
      if (sd == 0.0) return mean;
      for (int i = 0; i < 1000000; ++i) {
        const double x = mean + sd * s.normal();
        if (x >= lo && x <= hi) return x;
      }
      throw RunError("truncated normal: no draw inside [lo, hi] after 10^6 tries");
    }
    case Kind::Choice: {
      const double u = s.uniform01();
      if (weights.empty()) {
        auto i = static_cast<std::size_t>(u * static_cast<double>(values.size()));
        return values[i < values.size() ? i : values.size() - 1];
      }
      double total = 0.0;
      for (double w : weights) total += w;
      double acc = 0.0;
      for (std::size_t i = 0; i < values.size(); ++i) {
        acc += weights[i];
        if (u * total < acc) return values[i];
      }
      return values.back();
    }
  }
  return mean;
}

std::string Distribution::describe() const {
  auto f = [](double v) { return format_double(v); };
  switch (kind) {
    case Kind::Constant: return "constant(" + f(mean) + ")";
    case Kind::Normal: return "normal(mean=" + f(mean) + ", sd=" + f(sd) + ")";
    case Kind::Uniform: return "uniform(lo=" + f(lo) + ", hi=" + f(hi) + ")";
    case Kind::TruncatedNormal:
      return "truncated_normal(mean=" + f(mean) + ", sd=" + f(sd) + ", lo=" + f(lo) + ", hi=" + f(hi) + ")";
    case Kind::Choice: {
      std::string s = "choice(values={";
      for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + f(values[i]);
      s += "}";
      if (!weights.empty()) {
        s += ", weights={";
        for (std::size_t i = 0; i < weights.size(); ++i) s += (i ? ", " : "") + f(weights[i]);
        s += "}";
      }
      return s + ")";
    }
  }
  return "?";
}

std::vector<double> draw_inputs(const std::vector<Dispersion>& ds, std::uint64_t seed, std::uint64_t run) {
  std::vector<double> v;
  v.reserve(ds.size());
  for (const auto& d : ds) {
    Stream s(seed, run, d.name);
    v.push_back(d.dist.sample(s));
  }
  return v;
}

}  // namespace arfds::mc
