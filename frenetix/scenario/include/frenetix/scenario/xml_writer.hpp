#pragma once

#include <filesystem>
#include <string>

#include <frenetix/scenario/scenario.hpp>

namespace frenetix::scenario {

/// Serialises a scenario as CommonRoad 2020a XML, whatever version it was read from (2018b speed
/// limits become max-speed traffic signs with fresh IDs, as the Python tools do; 2018b lanelets get
/// laneletType "unknown"). Numbers are written in the shortest form that reads back to the same
/// double, so read -> write -> read reproduces the model exactly.
[[nodiscard]] std::string to_xml_string(const Scenario& scenario);

/// Writes to_xml_string(scenario) atomically.
void write_scenario(const Scenario& scenario, const std::filesystem::path& file);

/// Shortest round-trip decimal form of a double.
[[nodiscard]] std::string format_real(double v);

}  // namespace frenetix::scenario
