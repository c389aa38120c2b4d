// A dispersion study as its scenario script declares it (docs/montecarlo.md):
// the script returns a table
//   { dispersions = {NAME = dist, ...},          -- montecarlo.normal(...) etc.
//     metrics = {final = {...}, peak = {...}, peak_abs = {...},
//                time_outside = {label = {signal = S, min = a, max = b}}},
//     success = {"interface", ...},              -- stop reasons that are not failures, or
//     success = {stop = {"interface"}, limits = {range_nmi = {max = 30}, ...}},
//     case = function(c) ... return run:go(t_max) end }
// and this is what the engine takes from it. Knows nothing about any vehicle.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/host/montecarlo/distribution.hpp"

struct lua_State;

namespace arfds::mc {

struct OutsideMetric {
  std::string label, signal;
  double min = 0.0, max = 0.0;  // "saturated" while signal <= min or >= max
};

// A pass/fail criterion on a metric column: a run whose value is below min or above
// max (or NaN) fails with the reason "limit: <metric> > <max>" (or "< <min>").
struct MetricLimit {
  std::string metric;  // a metric column (metric_columns())
  double min = -HUGE_VAL, max = HUGE_VAL;
};

struct StudySpec {
  std::vector<Dispersion> dispersions;  // sorted by name (the column order)
  std::vector<std::string> final_signals;  // values at the stop (the run's result)
  std::vector<std::string> peak, peak_abs;
  std::vector<OutsideMetric> outside;
  std::vector<std::string> success;  // stop reasons counted as success
  std::vector<MetricLimit> limits;   // success.limits, by metric name
  // Per column, the unit of the parameter or signal behind it ("" for none),
  // filled in by CaseRunner::read_spec from the loaded models.
  std::vector<std::string> input_units, metric_units;

  // Metric columns after the inputs, in a fixed order.
  std::vector<std::string> metric_columns() const;
  std::vector<std::string> input_columns() const;
  std::string to_json() const;  // the declaration, for study.json
};

// Read the study table at `idx` (throws RunError naming the field at fault).
// Leaves the stack as it found it.
StudySpec read_study(lua_State* L, int idx);

// Install the global `montecarlo` table (normal, uniform, truncated_normal,
// choice, constant), each returning a plain table {dist = ..., ...}.
void open_montecarlo_api(lua_State* L);

}  // namespace arfds::mc
