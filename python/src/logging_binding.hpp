#pragma once

#include <pybind11/pybind11.h>

namespace frenetix::python {

/// The planner's log (spdlog's default logger): to stderr at level warn, as the command line
/// without --verbose, so that planning from Python prints nothing unless something is wrong;
/// `_core.set_log_level(name)` changes it (trace, debug, info, warn, error, critical, off).
void register_logging(pybind11::module_& m);

}  // namespace frenetix::python
