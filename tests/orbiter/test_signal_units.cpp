// The orbiter's signal names carry their units (`alpha_deg`, `q_deg_s`, `h_ft`: the
// project's naming rule), and every signal also has a unit label that record headers and
// plots show. The two are written separately (a name in YAML or C++, a label from the
// block or the diagram's `units:`), so each checks the other: a signal or export named
// with a unit suffix must be labelled with that unit.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "entry_fixture.hpp"

using namespace arfds;

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
// The unit a name's suffix promises, or "" when it promises none.
std::string unit_of_suffix(const std::string& name) {
  const std::string last = name.substr(name.rfind('.') + 1);
  // A derivative per degree (CHR_per_deg, 1/deg) or a compound unit (mu_slug_ft_s) is
  // not the unit its tail reads as.
  if (last.find("_per_") != std::string::npos || last.find("_slug_") != std::string::npos) return "";
  if (ends_with(last, "_deg_x_s")) return "deg*s";
  if (ends_with(last, "_deg_s2")) return "deg/s^2";
  if (ends_with(last, "_ft_s2")) return "ft/s^2";
  if (ends_with(last, "_lbf_ft") || ends_with(last, "_ft_lbf")) return "ft-lbf";
  if (ends_with(last, "_deg_s")) return "deg/s";
  if (ends_with(last, "_deg")) return "deg";
  if (ends_with(last, "_ft_s")) return "ft/s";
  if (ends_with(last, "_fps")) return "ft/s";
  if (ends_with(last, "_ft")) return "ft";
  if (ends_with(last, "_psf") || ends_with(last, "_lbf_ft2")) return "lbf/ft^2";
  if (ends_with(last, "_fps2")) return "ft/s^2";
  if (ends_with(last, "_lbf")) return "lbf";
  return "";
}
}  // namespace

TEST_CASE("orbiter signals named with a unit are labelled with it", "[orbiter][units]") {
  const auto d = arfds::test::orbiter();
  std::vector<std::string> wrong;
  std::size_t checked = 0;
  for (const auto& name : d->signal_names()) {
    const std::string want = unit_of_suffix(name);
    if (want.empty()) continue;
    ++checked;
    const std::string& got = d->signals()[*d->find_signal(name)].unit;
    if (got != want)
      wrong.push_back(name + " [" + got + "], named for " + want + " (signal " +
                      d->signals()[*d->find_signal(name)].name + ")");
  }
  INFO("checked " << checked << " names");
  CHECK(checked > 40);
  for (const auto& w : wrong) UNSCOPED_INFO(w);
  CHECK(wrong.empty());
}
