// Why a trajectory misses its goal: per criterion how far its nearest state is from a goal
// state, so that a report can say "too late by 12 steps" or "3.2 m short" instead of "missed".
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <variant>

#include <frenetix/checks/goal_miss.hpp>
#include <frenetix/common/angle.hpp>
#include <frenetix/common/polygon.hpp>
#include <frenetix/curvilinear/lanelet_geometry.hpp>

namespace frenetix::checks {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// 0 inside the ring (boundary included), else the distance to its nearest edge.
double distance_to_ring(Vec2 p, std::span<const Vec2> ring) {
    if (ring.empty())
        return kInf;
    if (point_in_polygon(p, ring))
        return 0.0;
    double d = kInf;
    for (std::size_t i = 0; i < ring.size(); ++i)
        d = std::min(d, distance_to_segment(p, ring[i], ring[(i + 1) % ring.size()]));
    return d;
}

double distance_to_shape(Vec2 p, const scenario::Shape& shape) {
    if (const auto* r = std::get_if<scenario::Rectangle>(&shape)) {
        const auto cs = rectangle_corners(r->center, r->length, r->width, r->orientation);
        return distance_to_ring(p, cs);
    }
    if (const auto* c = std::get_if<scenario::Circle>(&shape))
        return std::max(0.0, distance(p, c->center) - c->radius);
    return distance_to_ring(p, std::get<scenario::Polygon>(shape).vertices);
}

/// The smallest turn that brings `angle` into [start, end] (0 inside).
double orientation_gap(double angle, double start, double end) {
    if (angle_in_interval(angle, start, end))
        return 0.0;
    const double past = wrap_to_two_pi(angle - start) - (end - start);
    return std::min(past, kTwoPi - wrap_to_two_pi(angle - start));
}

}  // namespace

int GoalGap::unmet() const {
    return (time_steps != 0) + (position_m > 0.0) + (orientation_rad > 0.0) + (velocity_mps != 0.0);
}

std::string GoalGap::names() const {
    std::string out;
    auto add = [&](bool unmet, const char* name) {
        if (unmet)
            out += (out.empty() ? "" : ",") + std::string(name);
    };
    add(time_steps != 0, "time");
    add(position_m > 0.0, "position");
    add(orientation_rad > 0.0, "orientation");
    add(velocity_mps != 0.0, "velocity");
    return out;
}

GoalGap goal_gap(const GoalQuery& q, const scenario::GoalState& g, const scenario::Scenario& s) {
    GoalGap gap;
    if (q.time_step < g.time.start)
        gap.time_steps = q.time_step - g.time.start;
    else if (q.time_step > g.time.end)
        gap.time_steps = q.time_step - g.time.end;
    if (g.velocity) {
        if (!std::isfinite(q.velocity))
            gap.velocity_mps = kInf;
        else if (q.velocity < g.velocity->start)
            gap.velocity_mps = q.velocity - g.velocity->start;
        else if (q.velocity > g.velocity->end)
            gap.velocity_mps = q.velocity - g.velocity->end;
    }
    if (g.orientation) {
        gap.orientation_rad =
            std::isfinite(q.orientation)
                ? orientation_gap(q.orientation, g.orientation->start, g.orientation->end)
                : kInf;
    }
    if (g.position) {
        double d = kInf;  // and so for a position that is not finite
        if (is_finite(q.position)) {
            for (const auto& shape : g.position->shapes)
                d = std::min(d, distance_to_shape(q.position, shape));
            for (const Vec2 p : g.position->points)
                d = std::min(d, distance(p, q.position));
            for (const int id : g.position->lanelets) {
                if (const auto* l = s.find_lanelet(id))
                    d = std::min(d, distance_to_ring(q.position, curvilinear::lanelet_polygon(*l)));
            }
        }
        gap.position_m = d;
    }
    return gap;
}

std::optional<GoalMiss> nearest_goal_miss(std::span<const GoalQuery> states,
                                          const scenario::PlanningProblem& problem,
                                          const scenario::Scenario& s) {
    std::optional<GoalMiss> best;
    auto rank = [](const GoalGap& g) {
        return std::make_tuple(g.unmet(), g.position_m, std::abs(g.time_steps), g.orientation_rad,
                               std::abs(g.velocity_mps));
    };
    for (std::size_t k = 0; k < problem.goal_states.size(); ++k) {
        for (const auto& q : states) {
            const GoalGap gap = goal_gap(q, problem.goal_states[k], s);
            if (!best || rank(gap) < rank(best->gap))
                best = GoalMiss{static_cast<int>(k), q.time_step, gap};
        }
    }
    return best;
}

}  // namespace frenetix::checks
