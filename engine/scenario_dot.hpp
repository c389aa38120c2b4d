// `arfds diagram`: a loaded Diagram as Graphviz DOT text, one node per block
// (path and type), one edge per producer -> consumer signal (dashed when the
// consumer does not feed it straight through), subsystems as nested clusters.
#pragma once

#include <string>

#include "engine/diagram.hpp"

namespace arfds {

std::string diagram_to_dot(const Diagram& d);

}  // namespace arfds
