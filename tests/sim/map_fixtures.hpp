#pragma once

#include <vector>

#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::sim::test_maps {

/// A lanelet of width 3.5 m along `centre`.
[[nodiscard]] scenario::Lanelet strip(int id, const std::vector<Vec2>& centre);

/// `n` + 1 points from a to b.
[[nodiscard]] std::vector<Vec2> line(Vec2 a, Vec2 b, int n = 10);

/// Makes `left` the same-direction left neighbour of `right`.
void neighbours(scenario::Lanelet& right, scenario::Lanelet& left);

/// A 4.5 x 1.8 m car driving at constant `velocity` from `start` over steps first..last.
[[nodiscard]] scenario::Obstacle car(int id, Vec2 start, Vec2 velocity, int first, int last);

/// A T junction: two eastbound lanes (1 right, 2 left) into intersection 20 (straight 3 and 4,
/// a left turn 5 of radius 10 m from lane 2), out on two eastbound lanes (6, 7) or north (8).
/// Car 50 drives lane 1 straight through at 8 m/s from step 0; car 52 enters lane 2 at step 20,
/// car 53 lane 1 at step 160 (after the goal's last step); pedestrian 60 stands beside the road.
/// The ego starts on lane 2 at x = 10 m at 8 m/s; its goal is on lane 8.
[[nodiscard]] scenario::Scenario t_junction();

}  // namespace frenetix::sim::test_maps
