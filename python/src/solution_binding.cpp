#include "solution_binding.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace py = pybind11;

namespace frenetix::python {

namespace {

template <typename T, typename F>
py::array_t<T> column(const std::vector<scenario::SolutionState>& states, F field) {
    py::array_t<T> out(static_cast<py::ssize_t>(states.size()));
    auto view = out.template mutable_unchecked<1>();
    for (std::size_t i = 0; i < states.size(); ++i)
        view(static_cast<py::ssize_t>(i)) = static_cast<T>(field(states[i]));
    return out;
}

/// Writes into `path`, or into `path`/solution_<benchmark_id>.xml when it is a folder; the file.
std::filesystem::path write(const scenario::Solution& s, const std::filesystem::path& path) {
    std::filesystem::path file = path;
    if (std::filesystem::is_directory(path))
        file /= s.file_name();
    scenario::write_solution(s, file);
    return file;
}

}  // namespace

py::dict trajectory_arrays(const scenario::PlanningProblemSolution& p) {
    using S = scenario::SolutionState;
    py::dict d;
    d["time_step"] = column<std::int64_t>(p.states, [](const S& s) { return s.time; });
    d["x"] = column<double>(p.states, [](const S& s) { return s.x; });
    d["y"] = column<double>(p.states, [](const S& s) { return s.y; });
    d["steering_angle"] = column<double>(p.states, [](const S& s) { return s.steering_angle; });
    d["velocity"] = column<double>(p.states, [](const S& s) { return s.velocity; });
    d["orientation"] = column<double>(p.states, [](const S& s) { return s.orientation; });
    return d;
}

void register_solution(py::module_& m) {
    py::class_<scenario::Solution>(m, "Solution", "A CommonRoad solution (one or more problems).")
        .def_property_readonly("benchmark_id", &scenario::Solution::benchmark_id)
        .def_property_readonly("file_name", &scenario::Solution::file_name)
        .def("xml", &scenario::solution_to_xml_string, "The solution as CommonRoad XML.")
        .def("write", &write, py::arg("path"),
             "Writes the XML to path (a folder: solution_<benchmark_id>.xml in it); the file.")
        .def(
            "trajectories",
            [](const scenario::Solution& s) {
                py::dict out;
                for (const auto& p : s.problems)
                    out[py::int_(p.planning_problem_id)] = trajectory_arrays(p);
                return out;
            },
            "Per planning problem ID, the states as NumPy arrays.");
}

}  // namespace frenetix::python
