#include "simulate_binding.hpp"

#include <string>
#include <tuple>

#include <pybind11/stl.h>

#include "simulate_report.hpp"

namespace py = pybind11;

namespace frenetix::python {

namespace {

/// (simulate's JSON line, the error or "", the solution, the simulated scenario's file).
using SimulateOutput = std::tuple<std::string, std::string, scenario::Solution, std::string>;

SimulateOutput simulate(const std::string& folder, const std::string& out,
                        const std::string& config, int threads, int port, bool gui) {
    py::gil_scoped_release release;
    const planner::PlanConfig cfg = planner::load_plan_config(config, threads);
    cli::SimulateOutcome o = cli::simulate_folder(folder, out, cfg, port, gui);
    return {std::move(o.json), std::move(o.error), std::move(o.solution), o.simulated.string()};
}

}  // namespace

void register_simulate(py::module_& m) {
    m.def("simulate", &simulate, py::arg("folder"), py::arg("out"), py::arg("config"),
          py::arg("threads"), py::arg("port"), py::arg("gui"),
          "Co-simulates an interactive folder with SUMO as `frenetix simulate` does; (JSON line, "
          "error, Solution, simulated scenario file).");
}

}  // namespace frenetix::python
