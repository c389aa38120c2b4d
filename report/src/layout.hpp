// What the run report shows: the orbiter's 16 strip-chart channels (the
// listing's DAC channels, 006017-006056) and the cross-plots engineers read an
// entry by. Signal names are those scenarios/nominal_entry.lua records.
#pragma once

#include <string>
#include <vector>

namespace arfds::report {

struct StripChannel {
  std::string signal;  // recorded signal (CSV column name)
  std::string label;   // what the chart is called
};

// A chart of one or more signals against another (x = "t" for time).
struct Panel {
  std::string id, title;
  std::string x, x_label;
  std::vector<std::string> ys;
  std::string y_label;
};

struct Layout {
  std::vector<StripChannel> strip;
  std::vector<Panel> panels;
  double runway_lat_deg = 0.0, runway_lon_deg = 0.0;  // ground-track marker
  std::vector<std::string> signals() const;            // every signal used, once
};

// The entry report's layout.
const Layout& entry_layout();

}  // namespace arfds::report
