// The constructed maps of the real-map tests.
#include "map_fixtures.hpp"

#include <cmath>

#include <frenetix/common/angle.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/sim/net_lanelets.hpp>

namespace frenetix::sim::test_maps {

scenario::Lanelet strip(int id, const std::vector<Vec2>& centre) {
    scenario::Lanelet l;
    l.id = id;
    l.left.points = offset_polyline(centre, 1.75);
    l.right.points = offset_polyline(centre, -1.75);
    l.types = {scenario::LaneletType::urban};
    return l;
}

std::vector<Vec2> line(Vec2 a, Vec2 b, int n) {
    std::vector<Vec2> out;
    for (int i = 0; i <= n; ++i)
        out.push_back(a + (static_cast<double>(i) / n) * (b - a));
    return out;
}

void neighbours(scenario::Lanelet& right, scenario::Lanelet& left) {
    right.adjacent_left = scenario::Adjacent{left.id, scenario::DrivingDirection::same};
    left.adjacent_right = scenario::Adjacent{right.id, scenario::DrivingDirection::same};
}

scenario::Obstacle car(int id, Vec2 start, Vec2 velocity, int first, int last) {
    std::vector<scenario::State> states;
    for (int k = first; k <= last; ++k) {
        const double t = (k - first) * 0.1;
        states.push_back(scenario::exact_state(start + t * velocity,
                                               std::atan2(velocity.y, velocity.x),
                                               std::hypot(velocity.x, velocity.y), k));
    }
    return scenario::rectangle_obstacle(id, scenario::ObstacleRole::dynamic_obstacle,
                                        scenario::ObstacleType::car, 4.5, 1.8, std::move(states));
}

scenario::Scenario t_junction() {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_RealMapTest-1_1_T-1";
    d.meta.format_version = scenario::FormatVersion::v2020a;
    std::vector<Vec2> turn;
    for (int i = 0; i <= 18; ++i) {
        const double phi = i * 5.0 * kPi / 180.0;
        turn.push_back({90.0 + 10.0 * std::sin(phi), 13.5 - 10.0 * std::cos(phi)});
    }
    d.lanelets = {strip(1, line({0, 0}, {90, 0})),
                  strip(2, line({0, 3.5}, {90, 3.5})),
                  strip(3, line({90, 0}, {110, 0}, 4)),
                  strip(4, line({90, 3.5}, {110, 3.5}, 4)),
                  strip(5, turn),
                  strip(6, line({110, 0}, {200, 0})),
                  strip(7, line({110, 3.5}, {200, 3.5})),
                  strip(8, line({100, 13.5}, {100, 100}))};
    auto& l = d.lanelets;
    neighbours(l[0], l[1]);
    neighbours(l[2], l[3]);
    neighbours(l[5], l[6]);
    auto link = [&](int a, int b) {
        l[static_cast<std::size_t>(a - 1)].successors.push_back(b);
        l[static_cast<std::size_t>(b - 1)].predecessors.push_back(a);
    };
    link(1, 3), link(2, 4), link(2, 5), link(3, 6), link(4, 7), link(5, 8);
    scenario::Intersection x;
    x.id = 20;
    x.incomings.push_back({21, {1, 2}, {}, {3, 4}, {5}, std::nullopt});
    d.intersections.push_back(x);
    d.obstacles.push_back(car(50, {40, 0}, {8, 0}, 0, 100));
    d.obstacles.push_back(car(52, {5, 3.5}, {10, 0}, 20, 100));
    d.obstacles.push_back(car(53, {5, 0}, {10, 0}, 160, 170));  // after the goal's last step
    auto walker = car(60, {50, -4}, {0, 0}, 0, 100);
    walker.type = scenario::ObstacleType::pedestrian;
    d.obstacles.push_back(walker);
    scenario::PlanningProblem p;
    p.id = 30;
    p.initial_state = scenario::exact_state({10, 3.5}, 0.0, 8.0, 0);
    scenario::GoalState g;
    g.time = scenario::StepRange::between(0, 150);
    g.position = scenario::GoalRegion{{}, {scenario::Rectangle{20, 7, {100, 60}, kPi / 2}}, {}};
    p.goal_states.push_back(g);
    d.planning_problems.push_back(p);
    return scenario::Scenario::create(std::move(d), "t_junction");
}

}  // namespace frenetix::sim::test_maps
