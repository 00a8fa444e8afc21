#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <frenetix/scenario/scenario.hpp>

namespace frenetix::scenario {

/// Reads a CommonRoad scenario (format 2018b or 2020a) from a file. Throws frenetix::ScenarioError
/// naming the file, line and element on any problem (unreadable or truncated file, bad numbers,
/// NaN/inf, missing required elements, unknown versions, dangling references, duplicate IDs).
[[nodiscard]] Scenario read_scenario(const std::filesystem::path& file);

/// The same for XML text in memory; `origin` names it in error messages.
[[nodiscard]] Scenario read_scenario_from_string(std::string_view xml,
                                                 const std::string& origin = "<string>");

}  // namespace frenetix::scenario
