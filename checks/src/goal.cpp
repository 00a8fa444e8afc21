#include <cmath>

#include <frenetix/checks/goal.hpp>
#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>

namespace frenetix::checks {

bool angle_in_interval(double angle, double start, double end) {
    if (end - start >= kTwoPi) {
        return true;
    }
    // Shift the angle into [start, start + 2 pi) and compare with the interval's end. A small
    // tolerance keeps angles that equal a boundary up to rounding inside (boundary counts).
    constexpr double kTol = 1e-12;
    const double offset = wrap_to_two_pi(angle - start);
    return offset <= end - start + kTol || offset >= kTwoPi - kTol;
}

bool is_goal_reached(const GoalQuery& q, const scenario::GoalState& g,
                     const scenario::Scenario& s) {
    if (!g.time.contains(q.time_step)) {
        return false;
    }
    if (g.velocity && !(g.velocity->start <= q.velocity && q.velocity <= g.velocity->end)) {
        return false;
    }
    if (g.orientation &&
        !angle_in_interval(q.orientation, g.orientation->start, g.orientation->end)) {
        return false;
    }
    if (!g.position) {
        return true;
    }
    for (const auto& shape : g.position->shapes) {
        if (curvilinear::shape_contains(shape, q.position))
            return true;
    }
    for (const Vec2 p : g.position->points) {
        if (distance(p, q.position) <= 1e-9)
            return true;
    }
    for (int id : g.position->lanelets) {
        const auto* l = s.find_lanelet(id);
        if (l && point_in_polygon(q.position, curvilinear::lanelet_polygon(*l)))
            return true;
    }
    return false;
}

bool is_goal_reached(const GoalQuery& q, const scenario::PlanningProblem& p,
                     const scenario::Scenario& s) {
    for (const auto& g : p.goal_states) {
        if (is_goal_reached(q, g, s))
            return true;
    }
    return false;
}

}  // namespace frenetix::checks
