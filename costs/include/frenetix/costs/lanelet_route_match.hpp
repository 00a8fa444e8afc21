#pragma once

#include <span>
#include <vector>

#include <frenetix/scenario/scenario.hpp>
#include <frenetix/scenario/solution.hpp>

namespace frenetix::costs {

/// The lanelet sequence TR1's route matcher finds for a trajectory (commonroad_dc
/// costs/route_matcher.py, LaneletRouteMatcher.find_lanelets_by_trajectory), reproduced step by
/// step: the lanelets touching a disc of `radius` around each state; candidate paths, all
/// touching lanelets at the start, each kept while the trajectory stays on it, extended by
/// successor paths within one step's travel (max speed x dt) or a same-direction neighbour, and
/// committed once a single candidate is left; a trajectory leaving every candidate is continued
/// in the last lanelet's frame while it projects there, else along the successor path (within
/// 10 m) whose frame it stays in; among several candidates the one whose centre line is best
/// aligned with the states on it (least mean squared heading difference) wins. A state touching
/// no lanelet drops the open candidates. The result may repeat a lanelet, as the checker's does.
[[nodiscard]] std::vector<int> match_lanelet_route(const scenario::Scenario& s,
                                                   std::span<const scenario::SolutionState> states,
                                                   double radius, double dt);

}  // namespace frenetix::costs
