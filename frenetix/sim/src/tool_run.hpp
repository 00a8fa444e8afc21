#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace frenetix::sim {

/// Runs a tool (netconvert, sumo) to its end with stdout and stderr into `log`; its exit status
/// (-1: ended by a signal). Throws std::runtime_error when the log cannot be written or the tool
/// not started.
int run_tool(const std::vector<std::string>& argv, const std::filesystem::path& log);

/// A file's whole text ("" when it cannot be read).
[[nodiscard]] std::string read_text(const std::filesystem::path& p);

}  // namespace frenetix::sim
