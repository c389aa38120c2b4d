// Small CSV reader for the reference tables (comment lines start with '#'; empty fields
// are NaN). Test helper only.
#pragma once

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace arfds::test {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<std::string>> text;  // the fields as printed
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    return -1;
  }
};

// One unit of the last printed digit of a number written as "12.34", "1.2163e-05"...
inline double last_digit_unit(const std::string& s) {
  const auto epos = s.find_first_of("eE");
  const std::string mant = s.substr(0, epos);
  const int exp10 = epos == std::string::npos ? 0 : std::stoi(s.substr(epos + 1));
  const auto dot = mant.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
  return std::pow(10.0, exp10 - decimals);
}

inline CsvTable read_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot open " + path);
  CsvTable t;
  std::string line;
  bool header = true;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    if (header) {
      t.columns = fields;
      header = false;
      continue;
    }
    std::vector<double> row;
    for (const auto& s : fields)
      row.push_back(s.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(s));
    row.resize(t.columns.size(), std::numeric_limits<double>::quiet_NaN());
    fields.resize(t.columns.size());
    t.rows.push_back(std::move(row));
    t.text.push_back(std::move(fields));
  }
  return t;
}

}  // namespace arfds::test
