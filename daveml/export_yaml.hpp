// `arfds import daveml`: a DAVE-ML model written as an editable arfds diagram (YAML) and
// long-format CSV tables (blocks/table_nd.hpp's format): each gridded-table function a
// `lookup` block (with a `limiter` where the file's min/max lie inside the breakpoints),
// each calculation an `expression` block (muparser syntax), each constant a `constant`
// block, the file's inputs the diagram's inputs. Block names are the varIDs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "daveml/model.hpp"

namespace arfds::daveml {

struct ExportedFile {
  std::filesystem::path path;
  std::string text;
};

// The files, in memory. Throws LoadError (naming the variable's line) for what a
// diagram cannot say: table extrapolation, interpolation other than linear, ungridded
// tables, floor/ceiling/xor/infinity, a varID that is not an identifier. minValue /
// maxValue become limiters (or min/max around an expression).
std::vector<ExportedFile> to_yaml(const Model& m, const std::filesystem::path& out_dir);

// Writes them: each to a temporary name first, renamed only once all are written, so a
// failure leaves no half-written file. Returns the diagram's path.
std::filesystem::path write_yaml(const Model& m, const std::filesystem::path& out_dir);

}  // namespace arfds::daveml
