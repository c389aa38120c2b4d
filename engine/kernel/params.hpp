// The run's named parameter table: every TABLE/INTEG/LOGIC item of a model and
// every block parameter, each with a default value, a unit and a meaning. A
// loaded diagram holds the defaults; a run copies them into its Context and a
// scenario may change any of them before the run starts.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/kernel/error.hpp"

namespace arfds {

struct ParamInfo {
  std::string name;
  double default_value = 0.0;
  std::string unit;
  std::string meaning;
  SourceLocation where;  // where it was declared
};

class ParamTable {
 public:
  // Declare a parameter; declaring the same name twice returns the first id
  // (diagrams may share run parameters such as GUIDDT).
  std::uint32_t declare(ParamInfo info) {
    if (auto it = index_.find(info.name); it != index_.end()) return it->second;
    const auto id = static_cast<std::uint32_t>(infos_.size());
    index_.emplace(info.name, id);
    infos_.push_back(std::move(info));
    return id;
  }
  std::optional<std::uint32_t> find(const std::string& name) const {
    auto it = index_.find(name);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }
  const ParamInfo& info(std::uint32_t id) const { return infos_[id]; }
  ParamInfo& info(std::uint32_t id) { return infos_[id]; }
  std::size_t size() const { return infos_.size(); }
  std::vector<double> defaults() const {
    std::vector<double> v;
    v.reserve(infos_.size());
    for (const auto& p : infos_) v.push_back(p.default_value);
    return v;
  }
  const std::vector<ParamInfo>& all() const { return infos_; }

 private:
  std::vector<ParamInfo> infos_;
  std::unordered_map<std::string, std::uint32_t> index_;
};

}  // namespace arfds
