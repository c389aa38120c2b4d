// Files built into arfds by cmake/report.cmake: the dygraphs library (Debian
// libjs-dygraphs) and the page template, script and style sheet in report/.
#pragma once

#include <string_view>

namespace arfds::report {

// The file's bytes; empty when it was not found at build time.
std::string_view asset(std::string_view name);

}  // namespace arfds::report
