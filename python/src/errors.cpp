#include "errors.hpp"

#include <exception>
#include <stdexcept>

#include <frenetix/common/config.hpp>
#include <frenetix/common/internal_error.hpp>
#include <frenetix/scenario/scenario_error.hpp>
#ifdef FRENETIX_PYTHON_WITH_SUMO
#include <frenetix/sim/traffic_simulator.hpp>
#endif

namespace py = pybind11;

namespace frenetix::python {

namespace {

// The exception types live as long as the interpreter (a module is never unloaded), so they
// are held without a destructor that could run after Python has shut down.
struct Types {
    PyObject* error = nullptr;
    PyObject* scenario = nullptr;
    PyObject* config = nullptr;
    PyObject* input = nullptr;
    PyObject* simulation = nullptr;
    PyObject* internal = nullptr;
};
Types& types() {
    static Types t;
    return t;
}

/// A new exception class `crfrenet.<name>` deriving from `bases` (a tuple), added to `m`.
PyObject* new_type(py::module_& m, const char* name, const char* doc, py::tuple bases) {
    const std::string qualified = std::string("crfrenet.") + name;
    PyObject* t = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
    if (t == nullptr)
        throw py::error_already_set();
    m.add_object(name, py::reinterpret_borrow<py::object>(t));
    return t;
}

void raise_scenario_error(const ScenarioError& e) {
    py::object exc = py::reinterpret_borrow<py::object>(types().scenario)(e.what());
    exc.attr("file") = e.file();
    exc.attr("line") = e.line();
    exc.attr("element") = e.element();
    exc.attr("message") = e.message();
    PyErr_SetObject(types().scenario, exc.ptr());
}

void translate(std::exception_ptr p) {
    try {
        if (p)
            std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
        raise_scenario_error(e);
    } catch (const ConfigError& e) {
        PyErr_SetString(types().config, e.what());
#ifdef FRENETIX_PYTHON_WITH_SUMO
    } catch (const sim::SimulationError& e) {
        PyErr_SetString(types().simulation, e.what());
#endif
    } catch (const InternalError& e) {
        PyErr_SetString(types().internal, e.what());
    } catch (const std::invalid_argument& e) {
        PyErr_SetString(types().input, e.what());
    }
}

}  // namespace

void register_errors(py::module_& m) {
    Types& t = types();
    t.error = new_type(m, "Error", "Every error crfrenet raises.",
                       py::make_tuple(py::handle(PyExc_Exception)));
    const py::handle base(t.error), value(PyExc_ValueError), runtime(PyExc_RuntimeError);
    t.scenario = new_type(m, "ScenarioError",
                          "Malformed scenario or solution input; names the file, the line (0: "
                          "unknown) and the element (attributes file, line, element, message).",
                          py::make_tuple(base, value));
    t.config = new_type(m, "ConfigError",
                        "A configuration file or key that is missing, unknown or out of range.",
                        py::make_tuple(base, value));
    t.input = new_type(m, "InputError",
                       "Another bad argument, e.g. a scenario without a planning problem.",
                       py::make_tuple(base, value));
    t.simulation = new_type(m, "SimulationError",
                            "SUMO missing, dying or refusing the scenario (the files written so "
                            "far are kept; attribute result where there is one).",
                            py::make_tuple(base, runtime));
    t.internal = new_type(m, "InternalError", "A bug in frenetix: an invariant failed.",
                          py::make_tuple(base, runtime));
    py::register_exception_translator(&translate);
}

}  // namespace frenetix::python
