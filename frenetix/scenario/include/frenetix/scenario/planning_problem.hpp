#pragma once

#include <vector>

#include <frenetix/scenario/state.hpp>

namespace frenetix::scenario {

/// `<planningProblem>`: where the ego starts and the goal states, any one of which suffices.
/// A problem may have no goal state at all (the corpus has one such hand-made file).
struct PlanningProblem {
    int id = 0;
    State initial_state;
    std::vector<GoalState> goal_states;
    friend bool operator==(const PlanningProblem&, const PlanningProblem&) = default;
};

}  // namespace frenetix::scenario
