#pragma once

#include <pybind11/pybind11.h>

#include <frenetix/scenario/solution.hpp>

namespace frenetix::python {

/// `_core.Solution`: a CommonRoad solution kept in C++ (its XML, its file, its trajectories as
/// NumPy arrays).
void register_solution(pybind11::module_& m);

/// One planning problem's states as a dict of NumPy arrays: time_step (int64), x, y,
/// steering_angle, velocity, orientation (float64).
[[nodiscard]] pybind11::dict trajectory_arrays(const scenario::PlanningProblemSolution& p);

}  // namespace frenetix::python
