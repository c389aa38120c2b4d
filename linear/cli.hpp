// The linear-analysis commands of `arfds` (registered in apps/cmd_linear.cpp).
#pragma once

namespace arfds::linear {
int cmd_linearize(int argc, char** argv);
int cmd_margins(int argc, char** argv);
int cmd_trim(int argc, char** argv);
}  // namespace arfds::linear
