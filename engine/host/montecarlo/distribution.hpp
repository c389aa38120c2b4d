// A dispersion: a named parameter and the distribution its value is drawn from.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/kernel/random.hpp"

namespace arfds::mc {

struct Distribution {
  enum class Kind { Normal, Uniform, TruncatedNormal, Choice, Constant };
  Kind kind = Kind::Constant;
  double mean = 0.0, sd = 0.0;  // normal, truncated normal
  double lo = 0.0, hi = 0.0;    // uniform [lo, hi); truncated normal bounds [lo, hi]
  std::vector<double> values, weights;  // choice (weights sum > 0; empty = equal)

  // Throws RunError with a message naming the problem (sd < 0, lo > hi, ...).
  void validate() const;
  double sample(Stream& s) const;
  std::string describe() const;  // e.g. "normal(mean=1, sd=0.1)", for study.json
};

struct Dispersion {
  std::string name;  // a model parameter (or free input), e.g. GCNB, atmos.density_scale
  Distribution dist;
};

// The dispersed inputs of run `run`, in the order of `ds`.
std::vector<double> draw_inputs(const std::vector<Dispersion>& ds, std::uint64_t seed, std::uint64_t run);

}  // namespace arfds::mc
