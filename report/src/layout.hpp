// What the run report shows: the strip-chart channels and the cross-plots, as a
// scenario chooses them with run:report{strip = ..., xy = ...} (the manifest's
// "report"; scenarios/nominal_entry.lua chooses the listing's 16 DAC channels).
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
  bool has_point = false;  // a marked point (the runway on the ground track)
  double point_x = 0.0, point_y = 0.0;
  std::string point_label;
};

struct Layout {
  std::vector<StripChannel> strip;
  std::vector<Panel> panels;
  std::vector<std::string> signals() const;            // every signal used, once
};

}  // namespace arfds::report
