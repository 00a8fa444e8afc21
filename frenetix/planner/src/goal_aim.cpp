#include <algorithm>
#include <cmath>
#include <limits>

#include <checks/goal.hpp>
#include <planner/goal_aim.hpp>

namespace frenetix::planner {

namespace {

// The goal region alone: a state at the goal's first time step anywhere inside it.
bool in_region(const scenario::Scenario& s, const scenario::GoalState& g, Vec2 p) {
    scenario::GoalState only = g;
    only.orientation.reset();
    only.velocity.reset();
    return checks::is_goal_reached({p, 0.0, 0.0, g.time.start}, only, s);
}

void extend(double& lo, double& hi, double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
}

}  // namespace

GoalAim make_goal_aim(const scenario::Scenario& s, const scenario::PlanningProblem& p,
                      const curvilinear::CurvilinearFrame& frame) {
    GoalAim aim;
    if (p.goal_states.empty())
        return aim;
    const scenario::GoalState* g = &p.goal_states.front();
    for (const auto& candidate : p.goal_states) {
        if (candidate.position && !candidate.position->empty()) {
            g = &candidate;
            break;
        }
    }
    aim.t_lo = g->time.start;
    aim.t_hi = g->time.end;
    aim.velocity = g->velocity;
    if (!g->position || g->position->empty())
        return aim;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const auto sv = frame.s();
    for (std::size_t i = 0; i < frame.size(); ++i) {
        if (in_region(s, *g, {frame.x()[i], frame.y()[i]}))
            extend(lo, hi, sv[i]);
    }
    if (lo > hi) {
        // The reference never runs through the region: use the projections of its points.
        std::vector<Vec2> pts = g->position->points;
        for (const auto& shape : g->position->shapes) {
            if (const auto* r = std::get_if<scenario::Rectangle>(&shape)) {
                pts.push_back(r->center);
            } else if (const auto* c = std::get_if<scenario::Circle>(&shape)) {
                pts.push_back(c->center);
            } else if (const auto* poly = std::get_if<scenario::Polygon>(&shape)) {
                pts.insert(pts.end(), poly->vertices.begin(), poly->vertices.end());
            }
        }
        for (int id : g->position->lanelets) {
            if (const auto* l = s.find_lanelet(id))
                pts.insert(pts.end(), l->center.begin(), l->center.end());
        }
        for (Vec2 q : pts) {
            const auto f = frame.to_frenet(q);
            if (f.status == curvilinear::FrameStatus::ok)
                extend(lo, hi, f.s);
        }
    }
    if (lo <= hi) {
        aim.has_position = true;
        aim.s_lo = lo;
        aim.s_hi = hi;
    }
    return aim;
}

double desired_speed(const GoalAim& aim, double s, double v, int step, double dt, double v_cap,
                     double horizon_s, const LoopConfig& c) {
    double lo = 0.0, hi = v_cap;
    bool near_goal = true;
    if (aim.has_position) {
        const double margin = std::min(c.goal_position_margin_m, 0.25 * (aim.s_hi - aim.s_lo));
        const double enter = aim.s_lo + margin - s;  // distance to be covered by t_hi
        const double leave = aim.s_hi - margin - s;  // distance not to exceed before t_lo
        const double t_late = (aim.t_hi - step) * dt - c.goal_time_margin_s;
        const double t_early = (aim.t_lo - step) * dt + c.goal_time_margin_s;
        if (enter > 0.0)
            lo = t_late > 0.0 ? enter / t_late : v_cap;
        if (t_early > 0.0)
            hi = std::min(hi, std::max(0.0, leave) / t_early);
        near_goal = enter < std::max(v, 1.0) * horizon_s + 10.0;
    }
    double target = std::clamp(v, std::min(lo, hi), hi);
    if (lo > hi)
        target = 0.5 * (lo + hi);  // no speed satisfies both: split the difference
    target = std::min(target, std::max(v_cap, lo));  // timing before the speed limit
    if (aim.velocity && near_goal) {
        const double w = aim.velocity->end - aim.velocity->start;
        target = std::clamp(target, aim.velocity->start + 0.1 * w, aim.velocity->end - 0.1 * w);
    }
    return std::max(0.0, target);
}

}  // namespace frenetix::planner
