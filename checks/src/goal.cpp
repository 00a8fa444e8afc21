#include <algorithm>
#include <cmath>
#include <optional>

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

namespace {

/// A goal state's tests but its lanelets, in is_goal_reached's order: the verdict, or nullopt
/// when only the lanelets are left to decide.
std::optional<bool> reached_but_lanelets(const GoalQuery& q, const scenario::GoalState& g) {
    // A NaN or infinite query is in no goal (a goal without an orientation or velocity interval
    // would otherwise ignore a NaN there).
    if (!is_finite(q.position) || !std::isfinite(q.orientation) || !std::isfinite(q.velocity))
        return false;
    if (!g.time.contains(q.time_step))
        return false;
    if (g.velocity && !(g.velocity->start <= q.velocity && q.velocity <= g.velocity->end))
        return false;
    if (g.orientation &&
        !angle_in_interval(q.orientation, g.orientation->start, g.orientation->end)) {
        return false;
    }
    if (!g.position)
        return true;
    for (const auto& shape : g.position->shapes) {
        if (curvilinear::shape_contains(shape, q.position))
            return true;
    }
    for (const Vec2 p : g.position->points) {
        if (distance(p, q.position) <= 1e-9)
            return true;
    }
    return std::nullopt;
}

}  // namespace

bool is_goal_reached(const GoalQuery& q, const scenario::GoalState& g,
                     const scenario::Scenario& s) {
    if (const auto r = reached_but_lanelets(q, g))
        return *r;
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

PreparedGoal::PreparedGoal(const scenario::PlanningProblem& problem,
                           const scenario::Scenario& scenario) {
    for (const auto& g : problem.goal_states) {
        Part part{&g, {}, !g.position, {}};
        bool any = false;
        auto grow = [&](const Aabb& b) {
            part.bounds = any ? Aabb{std::min(part.bounds.min_x, b.min_x),
                                     std::min(part.bounds.min_y, b.min_y),
                                     std::max(part.bounds.max_x, b.max_x),
                                     std::max(part.bounds.max_y, b.max_y)}
                              : b;
            any = true;
        };
        if (g.position) {
            for (const auto& shape : g.position->shapes)
                grow(scenario::bounds_in_frame(shape, 0.0));
            for (const Vec2 p : g.position->points)
                grow({p.x, p.y, p.x, p.y});
            for (int id : g.position->lanelets) {
                const auto* l = scenario.find_lanelet(id);
                part.lanelet_rings.push_back(l ? curvilinear::lanelet_polygon(*l)
                                               : std::vector<Vec2>{});
                for (const Vec2 p : part.lanelet_rings.back())
                    grow({p.x, p.y, p.x, p.y});
            }
        }
        // A position with nothing in it contains no point: such a goal is never reached.
        if (!part.anywhere && !any)
            continue;
        parts_.push_back(std::move(part));
    }
}

bool PreparedGoal::reached(const GoalQuery& q, const Part& part) {
    // is_goal_reached, with the lanelet polygons built once.
    if (const auto r = reached_but_lanelets(q, *part.goal))
        return *r;
    for (const auto& ring : part.lanelet_rings) {
        if (!ring.empty() && point_in_polygon(q.position, ring))
            return true;
    }
    return false;
}

bool PreparedGoal::reached(const GoalQuery& q) const {
    return std::any_of(parts_.begin(), parts_.end(), [&](const Part& p) { return reached(q, p); });
}

bool PreparedGoal::may_reach(int first, int last, Vec2 c, double radius) const {
    return std::any_of(parts_.begin(), parts_.end(), [&](const Part& p) {
        if (p.goal->time.end < first || p.goal->time.start > last)
            return false;
        if (p.anywhere)
            return true;
        // Distance from the centre to the box, against the radius (with room for rounding and
        // the boundary tolerances of the containment tests).
        const double dx = std::max({p.bounds.min_x - c.x, 0.0, c.x - p.bounds.max_x});
        const double dy = std::max({p.bounds.min_y - c.y, 0.0, c.y - p.bounds.max_y});
        return std::hypot(dx, dy) <= radius + 1e-6;
    });
}

}  // namespace frenetix::checks
