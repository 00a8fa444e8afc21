#include "plan_binding.hpp"

#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <pybind11/stl.h>

#include <frenetix/planner/solve.hpp>
#include <frenetix/scenario/default_scenario.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_reader.hpp>
#include <frenetix/scenario/xml_writer.hpp>

#include "check_report.hpp"
#include "plan_report.hpp"

namespace py = pybind11;

namespace frenetix::python {

namespace {

/// A scenario given as a file path or as XML text (`origin` names it in errors).
scenario::Scenario read_scenario_input(const std::string& input, bool is_xml) {
    return is_xml ? scenario::read_scenario_from_string(input, "<scenario XML>")
                  : scenario::read_scenario(input);
}

scenario::Solution read_solution_input(const std::string& input, bool is_xml) {
    return is_xml ? scenario::read_solution_from_string(input, "<solution XML>")
                  : scenario::read_solution(input);
}

/// What _core.plan returns: plan's JSON line, the solution, the reader's warnings.
using PlanOutput = std::tuple<std::string, scenario::Solution, std::vector<std::string>>;

PlanOutput plan(const std::string& input, bool is_xml, const std::string& config, int threads,
                std::optional<double> time_limit) {
    // Everything below is C++ alone: other Python threads run meanwhile.
    py::gil_scoped_release release;
    const planner::PlanConfig cfg = planner::load_plan_config(config, threads);
    const scenario::Scenario s = read_scenario_input(input, is_xml);
    const planner::Solved best = planner::solve(s, cfg, time_limit);
    return {cli::plan_json(s, best), best.run.solution, s.warnings()};
}

std::string check(const std::string& scenario_input, bool scenario_is_xml,
                  const std::string& solution_input, bool solution_is_xml,
                  const std::string& config) {
    py::gil_scoped_release release;
    const cli::CheckerConfig cfg = cli::load_checker_config(config);
    const scenario::Scenario s = read_scenario_input(scenario_input, scenario_is_xml);
    const scenario::Solution sol = read_solution_input(solution_input, solution_is_xml);
    return cli::check_json(planner::judge(s, sol, cfg.vehicles, cfg.road, cfg.weights));
}

}  // namespace

void register_plan(py::module_& m) {
    m.def("plan", &plan, py::arg("scenario"), py::arg("is_xml"), py::arg("config"),
          py::arg("threads"), py::arg("time_limit"),
          "Plans every planning problem as `frenetix plan` does; (JSON line, Solution, warnings).");
    m.def("check", &check, py::arg("scenario"), py::arg("scenario_is_xml"), py::arg("solution"),
          py::arg("solution_is_xml"), py::arg("config"),
          "Judges a solution as `frenetix check` does; its JSON object.");
    m.def(
        "default_scenario_xml",
        [] { return scenario::to_xml_string(scenario::make_default_scenario()); },
        "The embedded default scenario as CommonRoad 2020a XML.");
    m.attr("source_config_dir") = FRENETIX_SOURCE_CONFIG_DIR;
    m.attr("__version__") = FRENETIX_VERSION;
}

}  // namespace frenetix::python
