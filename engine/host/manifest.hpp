// The run manifest (manifest.json): what a run was made from, to reproduce it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace arfds {

// What a run was made from, to reproduce it.
struct Manifest {
  std::string scenario_file;
  std::uint64_t scenario_fnv1a = 0;  // FNV-1a 64 of the scenario file's bytes (0 = none)
  std::string diagram_file;
  std::string diagram_name;
  std::string run_name;
  struct Param {
    std::string name;
    double value;
    std::string unit, meaning;
    bool changed;  // differs from the diagram's default
  };
  std::vector<Param> params;
  std::vector<std::pair<std::string, std::string>> options;  // run options, as JSON values
  // The pass plan the run flew (Simulation::PlanStats), as JSON values; empty = not written.
  std::vector<std::pair<std::string, std::string>> plan;
  std::vector<std::string> recorded_signals;
  std::vector<std::string> recorded_columns;  // record{columns=}: CSV headers ("" = none given)
  std::string recorded_time_column;           // record{time_column=} ("" = none given)
  std::string result_json;  // the run's result, a JSON object ("" = none)
  std::string fault;        // the NumericalFault that stopped the run ("" = none)
  std::string table_clamps_json;  // a JSON array of Findings ("" = none found)
  // More top-level members, each "key": JSON value (e.g. "step_record", "report").
  std::vector<std::pair<std::string, std::string>> extra;
};
// Writes `manifest.json` atomically; adds engine version, UTC date, platform.
void write_manifest(const std::filesystem::path& file, const Manifest& m);
std::string platform_string();
std::string utc_date_string();
std::uint64_t fnv1a_file(const std::filesystem::path& file);

}  // namespace arfds
