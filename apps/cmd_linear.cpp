// `arfds linearize`, `arfds margins`, `arfds trim`: the linear-analysis commands of
// linear/ (docs/linear.md).
#include "apps/commands.hpp"
#include "linear/cli.hpp"

namespace {
const arfds::app::CommandRegistrar linearize_reg{"linearize", "A, B, C, D and modes about a point of a run",
                                                 &arfds::linear::cmd_linearize};
const arfds::app::CommandRegistrar margins_reg{"margins", "gain and phase margins of loops broken at signals",
                                               &arfds::linear::cmd_margins};
const arfds::app::CommandRegistrar trim_reg{"trim", "controls that zero chosen outputs (Levenberg-Marquardt)",
                                            &arfds::linear::cmd_trim};
}  // namespace
