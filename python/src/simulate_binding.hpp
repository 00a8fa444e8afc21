#pragma once

#include <pybind11/pybind11.h>

namespace frenetix::python {

/// `_core.simulate`: an interactive folder co-simulated with SUMO, as `frenetix simulate` does.
void register_simulate(pybind11::module_& m);

}  // namespace frenetix::python
