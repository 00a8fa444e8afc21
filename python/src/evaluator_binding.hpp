#pragma once

#include <pybind11/pybind11.h>

namespace frenetix::python {

/// `_core.Evaluator`: the planner's parallel candidate evaluator on a reference path given as an
/// (N, 2) array, its results as NumPy arrays (for Python planners and throughput work).
void register_evaluator(pybind11::module_& m);

}  // namespace frenetix::python
