// A small strict JSON reader for the run files the report reads (events.jsonl,
// manifest.json). Errors name the line and column, so a bad file gives one
// clear `file:line:col: message`.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace arfds::report {

struct JsonError : std::runtime_error {
  JsonError(int line, int col, const std::string& msg)
      : std::runtime_error(msg), line(line), col(col) {}
  int line, col;
};

struct Json {
  enum Kind { Null, Bool, Number, String, Array, Object } kind = Null;
  bool b = false;
  double num = 0.0;
  std::string str;
  std::vector<Json> arr;
  std::vector<std::pair<std::string, Json>> obj;  // in file order

  const Json* find(const std::string& key) const;  // nullptr if absent or not an object
  // The member's string / number, or `fallback` when absent or of another kind.
  std::string get_string(const std::string& key, const std::string& fallback = "") const;
  double get_number(const std::string& key, double fallback) const;
};

// Parses one JSON value (the whole text). Throws JsonError.
Json parse_json(const std::string& text);

}  // namespace arfds::report
