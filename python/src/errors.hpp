// The module's exceptions (arfds.DiagramError, ScenarioError, RunFault, defined in
// python/arfds/_errors.py) and the translation of engine errors into them.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace arfds::py {

namespace pyb = pybind11;

// Registers the translator of engine exceptions (LoadError(s) -> DiagramError, NumericalFault
// -> RunFault, other RunErrors -> ScenarioError). Call once at module import.
void register_errors();

// The Python exception objects (for raising with attributes).
// An engine message as Python text: bytes that are not UTF-8 (a path's) shown as \xff.
pyb::str text(const std::string& s);
pyb::object diagram_error(const std::string& what);
pyb::object run_fault(const std::string& what, pyb::object result);
pyb::object scenario_error(const std::string& what);

// Raise `exc` (an exception instance) as the current Python error: throws error_already_set.
[[noreturn]] void raise(const pyb::object& exc);

}  // namespace arfds::py
