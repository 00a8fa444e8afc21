#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <frenetix/common/config.hpp>
#include <frenetix/scenario/scenario.hpp>

namespace frenetix::curvilinear {

/// Which continuation a route without a goal position follows at a fork.
enum class Continuation {
    /// The successor that turns least among those still long enough (a driver with no
    /// destination goes straight on).
    straightest,
    /// The successor with the longest chain behind it.
    longest,
    /// The successor that turns farthest right (clockwise) among those still long enough: the
    /// other branch of a fork, which straightest never takes (ESP_SantBoideLlobregat-4, where
    /// the straight branch is blocked by a turning truck and the traffic behind goes right).
    rightmost,
    /// Its mirror: the successor turning farthest left.
    leftmost,
};

[[nodiscard]] std::string_view to_string(Continuation c);

struct RouteConfig {
    /// Cost of one lane change, in metres of driving (a change is taken when it saves more).
    double lane_change_cost_m = 30.0;
    /// Lanelet types a car may not use for its route.
    std::vector<scenario::LaneletType> excluded_types = {scenario::LaneletType::sidewalk,
                                                         scenario::LaneletType::bicycle_lane,
                                                         scenario::LaneletType::crosswalk};
    /// When the goal has no position: how far ahead the longest continuation may reach.
    double max_continuation_m = 2000.0;
    /// The continuations `plan` tries in turn for such a goal (keeping the valid solution with the
    /// lowest TR1); a route that equals an earlier one is not planned again. Never empty.
    std::vector<Continuation> continuations = {Continuation::straightest, Continuation::longest,
                                               Continuation::rightmost, Continuation::leftmost};
    /// The one this route follows (the first of continuations unless a run chose another).
    Continuation continuation = Continuation::straightest;
    /// ... and no farther than the ego can drive by the goal's last time step, v0 T + a T²/2
    /// with this acceleration: a continuation that loops back past the start would make the
    /// start ambiguous in the frame (ESP_Monzon-6).
    double reach_accel_mps2 = 11.5;
    /// How far the reference continues along real lanes before the start lanelet and after the
    /// goal lanelet (lowest-ID drivable predecessor / successor), before the straight extension.
    double lead_in_out_m = 60.0;

    friend bool operator==(const RouteConfig&, const RouteConfig&) = default;
    /// Reads the `route` mapping (keys lane_change_cost_m, excluded_types,
    /// max_continuation_m, continuations, reach_accel_mps2, lead_in_out_m).
    [[nodiscard]] static RouteConfig from_config(ConfigNode node);
};

enum class Step { start, successor, change_left, change_right };

struct Route {
    bool found = false;
    /// Why no route exists (empty when found).
    std::string reason;
    std::vector<int> lanelets;  ///< in driving order
    std::vector<Step> steps;    ///< how each lanelet was entered (steps[0] == start)
    std::vector<int> start_lanelets;
    std::vector<int> goal_lanelets;  ///< empty for a goal without position
    std::vector<int> lead_in;        ///< predecessors before lanelets[0], in driving order
    std::vector<int> run_out;        ///< successors after lanelets.back(), in driving order
    [[nodiscard]] int lane_changes() const;
};

/// Searches the lanelet graph (successors; lane changes to same-direction neighbours at a cost;
/// never excluded lanelet types) from the drivable lanelets under the initial position to the
/// goal: any goal state's lanelets, else the lanelets its shapes touch; without any goal
/// position, a continuation ahead as config.continuation says. Dijkstra with ties broken by lanelet
/// ID, so the answer is deterministic.
[[nodiscard]] Route plan_route(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                               const RouteConfig& config);

}  // namespace frenetix::curvilinear
