#include "logging_binding.hpp"

#include <stdexcept>
#include <string>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace py = pybind11;

namespace frenetix::python {

namespace {

void set_log_level(const std::string& name) {
    const spdlog::level::level_enum level = spdlog::level::from_str(name);
    // from_str answers "off" for every name it does not know
    if (level == spdlog::level::off && name != "off")
        throw std::invalid_argument(
            "log level: expected trace, debug, info, warn, error, "
            "critical or off, got '" +
            name + "'");
    spdlog::set_level(level);
}

}  // namespace

void register_logging(py::module_& m) {
    // spdlog's own default logger writes to stdout, which belongs to the Python program.
    auto logger = spdlog::get("crfrenet");
    if (!logger)
        logger = spdlog::stderr_color_mt("crfrenet");
    spdlog::set_default_logger(logger);
    spdlog::set_level(spdlog::level::warn);
    m.def("set_log_level", &set_log_level, py::arg("level"),
          "The planner's log level (stderr): trace, debug, info, warn (the default), error, "
          "critical or off.");
}

}  // namespace frenetix::python
