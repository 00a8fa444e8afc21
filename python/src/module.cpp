// crfrenet._core: frenetix's planner, checker, co-simulation and evaluator for Python. The
// Python package crfrenet (python/crfrenet/__init__.py) wraps it in typed classes.
#include <pybind11/pybind11.h>

#include "errors.hpp"
#include "evaluator_binding.hpp"
#include "logging_binding.hpp"
#include "plan_binding.hpp"
#include "solution_binding.hpp"
#ifdef FRENETIX_PYTHON_WITH_SUMO
#include "simulate_binding.hpp"
#endif

PYBIND11_MODULE(_core, m) {
    m.doc() = "frenetix's C++ core: plan, check, simulate, evaluate (use the crfrenet package)";
    frenetix::python::register_errors(m);
    frenetix::python::register_logging(m);
    frenetix::python::register_solution(m);
    frenetix::python::register_plan(m);
    frenetix::python::register_evaluator(m);
#ifdef FRENETIX_PYTHON_WITH_SUMO
    frenetix::python::register_simulate(m);
    m.attr("with_sumo") = true;
#else
    m.attr("with_sumo") = false;
#endif
}
