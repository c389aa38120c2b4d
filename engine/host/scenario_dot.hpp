// `arfds diagram`: a loaded Diagram as Graphviz DOT text drawn like a control block
// diagram: the diagram's inputs as ports on the left and its exported outputs on the
// right; sums as circles with their signs, gains as triangles with their value,
// limiters / dead bands / hysteresis / lookups with an icon and their limits,
// switches with their condition, constants by value, other blocks with their numeric
// parameters by name and value; one edge per producer -> consumer signal (dashed when
// the consumer does not feed it straight through); subsystems as nested clusters.
// Every node, edge and cluster has an SVG id: block:PATH, input:NAME, output:NAME,
// edge:SIGNAL:CONSUMER, subsystem:PATH.
#pragma once

#include <cstdint>
#include <string>

#include "engine/kernel/diagram.hpp"

namespace arfds {

std::string diagram_to_dot(const Diagram& d);
// A signal's short name for labels ("erralp" for "autopilot.elevator.erralp.y").
std::string leaf_signal(const Diagram& d, std::uint32_t signal);

}  // namespace arfds
