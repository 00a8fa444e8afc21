#pragma once

#include <pybind11/pybind11.h>

namespace frenetix::python {

/// `_core.plan`, `_core.check`, `_core.default_scenario_xml`: the planner and the checker as the
/// command line runs them, their reports as the command line's JSON text.
void register_plan(pybind11::module_& m);

}  // namespace frenetix::python
