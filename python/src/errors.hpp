#pragma once

#include <pybind11/pybind11.h>

namespace frenetix::python {

/// Adds crfrenet's exception types to the module and translates frenetix's C++ exceptions into
/// them, so that bad input raises a Python exception and never ends the interpreter:
///   Error(Exception): every error of the module
///   ScenarioError(Error, ValueError): malformed scenario or solution input, with `file`, `line`
///     (0: unknown) and `element` attributes
///   ConfigError(Error, ValueError): a bad or missing configuration file or key
///   InputError(Error, ValueError): other bad arguments (e.g. a scenario without a planning
///   problem) SimulationError(Error, RuntimeError): SUMO missing, dying or refusing the scenario
///   InternalError(Error, RuntimeError): a bug in frenetix (a failed invariant)
void register_errors(pybind11::module_& m);

}  // namespace frenetix::python
