#pragma once

#include <vector>

#include <frenetix/scenario/scenario.hpp>

namespace frenetix::sim {

/// The traffic light a connection from lanelet `from` obeys for a turn 'l', 's' or 'r': of the
/// active lights its `trafficLightRef`s and its stop line's name, the first whose direction
/// covers the turn, else the first; -1: none.
[[nodiscard]] int light_for(const scenario::Scenario& s, const scenario::Lanelet& from, char turn);

/// The turn of a connection through interior lanelets `via`: where an intersection's incoming
/// lists the first of them ('l', 'r', 's'); 's' without any.
[[nodiscard]] char turn_of(const scenario::Scenario& s, const std::vector<int>& via);

}  // namespace frenetix::sim
